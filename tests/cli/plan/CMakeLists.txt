# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli plan, run as a process.
furrow_add_test(test_plan_command SOURCES test_plan_command.cpp)
furrow_test_paths(test_plan_command FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_plan_command furrow-cli)

furrow_add_test(test_plan_boundary SOURCES test_plan_boundary.cpp)
furrow_test_paths(test_plan_boundary FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_plan_boundary furrow-cli)

furrow_add_test(test_plan_cell_directions SOURCES test_plan_cell_directions.cpp)
furrow_test_paths(test_plan_cell_directions FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_plan_cell_directions furrow-cli)

furrow_add_test(test_plan_cells_csv SOURCES test_plan_cells_csv.cpp)
furrow_test_paths(test_plan_cells_csv FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_plan_cells_csv furrow-cli)
