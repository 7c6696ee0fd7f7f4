# SPDX-License-Identifier: GPL-3.0-or-later
# tests of the planner (core/planning) and its statistics (core/stats)
furrow_add_test(test_planner_shieh SOURCES test_planner_shieh.cpp)
furrow_add_test(test_planner_properties SOURCES test_planner_properties.cpp random_fields.h)
furrow_add_test(test_direction_search SOURCES test_direction_search.cpp random_fields.h pentagon.h)
furrow_add_test(test_zones SOURCES test_zones.cpp)
furrow_add_test(test_pass_lines SOURCES test_pass_lines.cpp)
furrow_add_test(test_trailed_planning SOURCES test_trailed_planning.cpp)
furrow_add_test(test_scenarios SOURCES test_scenarios.cpp)
furrow_add_test(test_least_headland SOURCES test_least_headland.cpp LIBRARIES furrow_text)
furrow_add_test(test_batch SOURCES test_batch.cpp random_fields.h)
furrow_test_paths(test_batch FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
furrow_add_test(test_random_inputs SOURCES test_random_inputs.cpp random_fields.h)
# The sample as two tests of alternate inputs, which ctest -j2 runs side by side. Each is one
# test function of about two minutes alone: QtTest's 5 minutes a function gave out on a loaded
# machine (a CI trial beside two builds), so it gets 15, and CTest's timeout is the guard.
add_test(NAME test_random_inputs_2of2 COMMAND test_random_inputs WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_random_inputs PROPERTIES
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FURROW_RANDOM_PART=1/2;QTEST_FUNCTION_TIMEOUT=900000")
set_tests_properties(test_random_inputs_2of2 PROPERTIES
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FURROW_RANDOM_PART=2/2;QTEST_FUNCTION_TIMEOUT=900000"
                     TIMEOUT ${FURROW_TEST_TIMEOUT})
furrow_add_test(test_objective SOURCES test_objective.cpp random_fields.h)
furrow_add_test(test_envelope_planning SOURCES test_envelope_planning.cpp random_fields.h)
furrow_add_test(test_hard_boundary SOURCES test_hard_boundary.cpp random_fields.h LIBRARIES furrow_text)
furrow_add_test(test_planner_obstacles SOURCES test_planner_obstacles.cpp LIBRARIES furrow_text)
furrow_add_test(test_coverage_goal SOURCES test_coverage_goal.cpp random_fields.h)
# The slowest tests first (COST: about their seconds in the plain suite), so that the short ones fill
# the other core while they run rather than leaving one long test alone at the end.
set_tests_properties(test_random_inputs test_random_inputs_2of2 PROPERTIES COST 110)
set_tests_properties(test_direction_search PROPERTIES COST 60)
set_tests_properties(test_planner_properties PROPERTIES COST 60)
set_tests_properties(test_envelope_planning PROPERTIES COST 16)
set_tests_properties(test_hard_boundary PROPERTIES COST 40)
furrow_add_test(test_cell_planner SOURCES test_cell_planner.cpp ../random_parcels.h)
furrow_add_test(test_cell_direction_search SOURCES test_cell_direction_search.cpp ../random_parcels.h pentagon.h)
