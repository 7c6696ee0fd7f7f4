# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the desktop application's widgets; they run offscreen and set their own
# application name, so they never touch the user's settings.
furrow_add_test(view_transform_test SOURCES view_transform_test.cpp LIBRARIES furrow_ui)
furrow_add_test(project_document_test SOURCES project_document_test.cpp LIBRARIES furrow_ui)
furrow_add_test(field_view_test SOURCES field_view_test.cpp LIBRARIES furrow_ui)
furrow_add_test(statistics_boundary_test SOURCES statistics_boundary_test.cpp LIBRARIES furrow_ui)
furrow_add_test(main_window_test SOURCES main_window_test.cpp LIBRARIES furrow_workbench)
# The process main_window_test starts and kills to test crash recovery.
add_executable(recovery_child recovery_child.cpp)
target_link_libraries(recovery_child PRIVATE furrow_workbench)
add_dependencies(main_window_test recovery_child)
furrow_test_file(recovery_child_file recovery_child)
target_compile_definitions(main_window_test PRIVATE FURROW_RECOVERY_CHILD="${recovery_child_file}")
furrow_add_test(plan_runner_test SOURCES plan_runner_test.cpp LIBRARIES furrow_ui)
furrow_add_test(plan_drawing_test SOURCES plan_drawing_test.cpp LIBRARIES furrow_ui)
furrow_add_test(path_view_test SOURCES path_view_test.cpp LIBRARIES furrow_ui)
furrow_add_test(playback_bar_test SOURCES playback_bar_test.cpp LIBRARIES furrow_ui)
furrow_add_test(statistics_panel_test SOURCES statistics_panel_test.cpp LIBRARIES furrow_workbench)
furrow_add_test(translations_test SOURCES translations_test.cpp LIBRARIES furrow_workbench)
furrow_test_paths(translations_test FURROW_QM_DIR ${FURROW_QM_DIR} FURROW_TS_DIR ${PROJECT_SOURCE_DIR}/translations)
furrow_add_test(translation_fonts_test SOURCES translation_fonts_test.cpp LIBRARIES Qt6::Widgets)
furrow_test_paths(translation_fonts_test FURROW_TRANSLATIONS_DIR ${PROJECT_SOURCE_DIR}/translations)
# The tests of the workbench's parts, one folder each (as ui/).
foreach(part IN LISTS FURROW_UI_PARTS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
add_dependencies(translations_test furrow_lrelease)

# What the package installs. desktop-file-validate comes from the Debian package
# desktop-file-utils (.ci/install-deps installs it).
find_program(FURROW_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(NOT FURROW_DESKTOP_FILE_VALIDATE)
    message(WARNING "desktop-file-validate not found (Debian package desktop-file-utils): packaging_test will fail")
    set(FURROW_DESKTOP_FILE_VALIDATE "")
endif()
furrow_add_test(packaging_test SOURCES packaging_test.cpp LIBRARIES Qt6::Gui Qt6::Svg)
furrow_test_paths(packaging_test FURROW_SOURCE_DIR ${PROJECT_SOURCE_DIR} FURROW_BINARY_DIR ${PROJECT_BINARY_DIR})
target_compile_definitions(packaging_test PRIVATE
    FURROW_CMAKE_COMMAND="${CMAKE_COMMAND}"
    FURROW_DESKTOP_FILE_VALIDATE="${FURROW_DESKTOP_FILE_VALIDATE}"
    FURROW_GUI_NAME="$<TARGET_FILE_NAME:furrow>"
)
# `cmake --install` needs what it installs.
add_dependencies(packaging_test furrow furrow-cli)
