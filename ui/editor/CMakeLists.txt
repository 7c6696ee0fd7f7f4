# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_editor: the corners of the field's boundary or of one of its obstacles as a table (a
# dock beside the field view, which does the drawing), in step with the drawing both ways
# through the document's undoable edits.
qt_add_library(furrow_editor STATIC
    corner_table_model.h corner_table_model.cpp
    corner_table.h corner_table.cpp
)
# Includes read "editor/corner_table.h".
target_include_directories(furrow_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_editor PUBLIC furrow_ui Qt6::Widgets)
