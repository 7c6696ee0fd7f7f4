# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli validate, run as a process over the example files.
furrow_add_test(test_cli_validate SOURCES test_cli_validate.cpp)
furrow_test_paths(test_cli_validate FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_cli_validate furrow-cli)
