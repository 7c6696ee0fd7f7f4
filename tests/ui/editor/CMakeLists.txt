# SPDX-License-Identifier: GPL-3.0-or-later
# The field editor (drawing and editing in the field view) and the corner table; offscreen,
# with their own application names.
furrow_add_test(field_editor_test SOURCES field_editor_test.cpp LIBRARIES furrow_editor)
furrow_add_test(corner_table_test SOURCES corner_table_test.cpp LIBRARIES furrow_editor)
