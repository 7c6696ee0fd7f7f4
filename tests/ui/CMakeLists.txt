# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the desktop application's widgets; they run offscreen and set their own
# application name, so they never touch the user's settings.
furrow_add_test(view_transform_test SOURCES view_transform_test.cpp LIBRARIES furrow_ui)
furrow_add_test(project_document_test SOURCES project_document_test.cpp LIBRARIES furrow_ui)
furrow_add_test(field_view_test SOURCES field_view_test.cpp LIBRARIES furrow_ui)
furrow_add_test(main_window_test SOURCES main_window_test.cpp LIBRARIES furrow_ui)
furrow_add_test(translations_test SOURCES translations_test.cpp LIBRARIES furrow_ui)
target_compile_definitions(translations_test PRIVATE FURROW_QM_DIR="${FURROW_QM_DIR}")
add_dependencies(translations_test furrow_lrelease)
