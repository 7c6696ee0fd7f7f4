# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark targets (Debian's libbenchmark-dev); built, not run by ctest.
find_package(benchmark REQUIRED)
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE furrow_core benchmark::benchmark)
# Field validation of a 200 000-corner ring (issue 10).
add_executable(bench_validation bench_validation.cpp)
target_link_libraries(bench_validation PRIVATE furrow_core benchmark::benchmark)
# Re-plan and redraw after one corner is moved: needs the GUI's drawing code.
if(FURROW_BUILD_GUI)
    add_executable(bench_redraw bench_redraw.cpp)
    target_link_libraries(bench_redraw PRIVATE furrow_ui benchmark::benchmark)
endif()
# The PDF report of the pentagon (issue 8: under 1 s).
if(FURROW_BUILD_GUI AND TARGET furrow_report)
    add_executable(bench_report bench_report.cpp)
    target_link_libraries(bench_report PRIVATE furrow_report benchmark::benchmark)
endif()
# furrow-cli batch's work: 1 000 fields of 1 to 100 ha planned in threads, one summary CSV.
add_executable(bench_batch bench_batch.cpp)
target_include_directories(bench_batch PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(bench_batch PRIVATE furrow_core benchmark::benchmark)
