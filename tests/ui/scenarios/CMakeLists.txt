# SPDX-License-Identifier: GPL-3.0-or-later
# Scenario comparison (ui/scenarios): the runner against core's planField, the table's CSV,
# the panel driven as a user drives it.
furrow_add_test(scenario_runner_test SOURCES scenario_runner_test.cpp LIBRARIES furrow_scenarios)
furrow_add_test(scenario_table_model_test SOURCES scenario_table_model_test.cpp LIBRARIES furrow_scenarios)
furrow_add_test(scenario_panel_test SOURCES scenario_panel_test.cpp LIBRARIES furrow_scenarios)
