# SPDX-License-Identifier: GPL-3.0-or-later
# tests of the planner (core/planning) and its statistics (core/stats)
furrow_add_test(test_planner_shieh SOURCES test_planner_shieh.cpp)
furrow_add_test(test_planner_properties SOURCES test_planner_properties.cpp random_fields.h)
furrow_add_test(test_direction_search SOURCES test_direction_search.cpp random_fields.h)
furrow_add_test(test_zones SOURCES test_zones.cpp)
furrow_add_test(test_trailed_planning SOURCES test_trailed_planning.cpp)
furrow_add_test(test_scenarios SOURCES test_scenarios.cpp)
furrow_add_test(test_least_headland SOURCES test_least_headland.cpp LIBRARIES furrow_text)
