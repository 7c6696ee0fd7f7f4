# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_ui: the desktop application's widgets, the project document and the field painting.
qt_add_library(furrow_ui STATIC
    plan_runner.h plan_runner.cpp
    project_document.h project_document.cpp
    plan_drawing.h plan_drawing.cpp
    view_transform.h view_transform.cpp
    field_painter.h field_painter.cpp
    field_view.h field_view.cpp
    field_editing.h field_editing.cpp
    statistics_panel.h statistics_panel.cpp
    path_overlay.h path_overlay.cpp
    playback_bar.h playback_bar.cpp
    display_units.h display_units.cpp
    ../commands/project_commands.h ../commands/project_commands.cpp
)
# Includes read "widgets/field_view.h", like "text/problem_text.h".
target_include_directories(furrow_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_ui PUBLIC furrow_core furrow_text Qt6::Widgets Qt6::Concurrent Qt6::Svg)
