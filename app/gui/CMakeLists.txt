# SPDX-License-Identifier: GPL-3.0-or-later
qt_add_executable(furrow
    main.cpp
)
target_link_libraries(furrow PRIVATE furrow_workbench Qt6::Widgets)
set_target_properties(furrow PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE ON)
install(TARGETS furrow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
