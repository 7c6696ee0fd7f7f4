# SPDX-License-Identifier: GPL-3.0-or-later
qt_add_executable(furrow-cli
    main.cpp
    cli_common.h cli_common.cpp
    validate_command.cpp
    turns_command.cpp
    plan_command.cpp
    import_command.cpp
    batch_command.cpp
)
target_link_libraries(furrow-cli PRIVATE furrow_core furrow_text Qt6::Core)
set_target_properties(furrow-cli PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
install(TARGETS furrow-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
