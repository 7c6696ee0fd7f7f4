# SPDX-License-Identifier: GPL-3.0-or-later
# One QtTest executable per class or module; all run headless.
set(FURROW_FIXTURES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
# A test running longer than this has hung. The sanitized builds of .ci/sanitize run several
# times slower and give more.
set(FURROW_TEST_TIMEOUT 600 CACHE STRING "Seconds a test may take before CTest stops it")

# furrow_add_test(NAME SOURCES... [LIBRARIES libs...])
function(furrow_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE furrow_core Qt6::Test ${ARG_LIBRARIES})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE FURROW_FIXTURES_DIR="${FURROW_FIXTURES_DIR}"
                                               FURROW_CLI_PATH="$<TARGET_FILE:furrow-cli>")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT ${FURROW_TEST_TIMEOUT})
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(ci)
add_subdirectory(fuzz)
if(FURROW_BUILD_GUI)
    add_subdirectory(ui)
endif()
if(FURROW_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
