# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_workbench: the main window (wiring only) over furrow_ui and the workbench's parts.
qt_add_library(furrow_workbench STATIC
    main_window.h main_window.cpp
    recovery.h recovery.cpp
    exporter.h exporter.cpp
)
target_include_directories(furrow_workbench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_workbench PUBLIC furrow_ui ${FURROW_UI_PART_LIBRARIES} Qt6::Widgets Qt6::Concurrent)
