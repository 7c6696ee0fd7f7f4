# SPDX-License-Identifier: GPL-3.0-or-later
# One QtTest executable per class or module; all run headless.
set(FURROW_FIXTURES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
# A test running longer than this has hung. The sanitized builds of .ci/sanitize run several
# times slower and give more.
set(FURROW_TEST_TIMEOUT 600 CACHE STRING "Seconds a test may take before CTest stops it")

# Paths compiled into the tests are relative to the test's working directory, its own build
# folder, where CTest starts it (run a test binary by hand from there too). The compile commands
# are then the same in every clone of the tree, and ccache (top CMakeLists.txt) hands one clone's
# objects to another, which keeps CI's clean clone from compiling the whole suite again.
# For the same reason the absolute QT_TESTCASE_BUILDDIR and QT_TESTCASE_SOURCEDIR that Qt6::Test
# puts on every test go: they only serve QFINDTESTDATA, which Furrow's tests do not use.
get_target_property(furrow_qt_test_definitions Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER furrow_qt_test_definitions EXCLUDE REGEX "^QT_TESTCASE_")
set_property(TARGET Qt6::Test PROPERTY INTERFACE_COMPILE_DEFINITIONS ${furrow_qt_test_definitions})
# furrow_test_path(OUT PATH): PATH relative to the test folder calling it.
function(furrow_test_path out path)
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_BINARY_DIR} ${path})
    # "./" ahead, so that a program in the test's own folder is not looked up on PATH.
    set(${out} ./${relative} PARENT_SCOPE)
endfunction()
# furrow_test_paths(TARGET NAME PATH [NAME PATH...]): compile definitions NAME="PATH", relative so.
function(furrow_test_paths target)
    set(pairs ${ARGN})
    while(pairs)
        list(POP_FRONT pairs name path)
        furrow_test_path(relative ${path})
        target_compile_definitions(${target} PRIVATE ${name}="${relative}")
    endwhile()
endfunction()
# furrow_test_file(OUT TARGET): the generator expression of TARGET's file, relative the same way.
function(furrow_test_file out target)
    set(${out} "./$<PATH:RELATIVE_PATH,$<TARGET_FILE:${target}>,${CMAKE_CURRENT_BINARY_DIR}>" PARENT_SCOPE)
endfunction()

# furrow_add_test(NAME SOURCES... [LIBRARIES libs...])
function(furrow_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE furrow_core Qt6::Test ${ARG_LIBRARIES})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    furrow_test_path(fixtures ${FURROW_FIXTURES_DIR})
    furrow_test_file(cli furrow-cli)
    target_compile_definitions(${name} PRIVATE FURROW_FIXTURES_DIR="${fixtures}" FURROW_CLI_PATH="${cli}")
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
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
