# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli batch, run as a process.
furrow_add_test(test_batch_command SOURCES test_batch_command.cpp)
target_compile_definitions(test_batch_command PRIVATE FURROW_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/resources/examples")
add_dependencies(test_batch_command furrow-cli)
