# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli batch, run as a process.
furrow_add_test(test_batch_command SOURCES test_batch_command.cpp)
furrow_test_paths(test_batch_command FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_batch_command furrow-cli)
# furrow-cli writes --report-dir's PDFs only when it links the report (app/cli/CMakeLists.txt).
if(FURROW_BUILD_GUI AND TARGET furrow_report)
    target_compile_definitions(test_batch_command PRIVATE FURROW_CLI_REPORTS)
endif()
