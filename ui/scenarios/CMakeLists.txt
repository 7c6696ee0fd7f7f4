# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_scenarios: scenario comparison (the papers' tables as a feature): the scenarios
# planned off the GUI thread, their figures as a sortable table and a bar chart, CSV export.
# The scenarios themselves are made by core (planning/scenarios.h).
qt_add_library(furrow_scenarios STATIC
    scenario_text.h scenario_text.cpp
    scenario_runner.h scenario_runner.cpp
    scenario_table_model.h scenario_table_model.cpp
    scenario_panel.h scenario_panel.cpp
)
# Includes read "scenarios/scenario_panel.h", like "widgets/project_document.h".
target_include_directories(furrow_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_scenarios PUBLIC furrow_ui Qt6::Charts Qt6::Concurrent)
