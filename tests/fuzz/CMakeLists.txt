# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets for the readers and the planner (README.md: Fuzzing), and the replay test
# that runs the seed corpus and every past finding through the same checks in the test suite.
set(FURROW_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_library(furrow_fuzz_inputs STATIC fuzz_inputs.h fuzz_loaded.h fuzz_inputs.cpp fuzz_exchange_inputs.cpp)
# GDAL directly for its memory file system (/vsimem/), where the GIS target puts its input.
target_link_libraries(furrow_fuzz_inputs PUBLIC furrow_core PRIVATE GDAL::GDAL)

if(FURROW_BUILD_FUZZERS)
    # The top-level CMakeLists.txt compiles everything with -fsanitize=fuzzer-no-link,...;
    # only these executables take libFuzzer's main().
    foreach(target IN ITEMS project csv geojson planner isoxml gis_import)
        add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_main.h)
        target_link_libraries(fuzz_${target} PRIVATE furrow_fuzz_inputs)
        target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    endforeach()
    add_custom_target(furrow_fuzzers DEPENDS fuzz_project fuzz_csv fuzz_geojson fuzz_planner fuzz_isoxml
                                             fuzz_gis_import)
endif()

if(FURROW_BUILD_TESTS)
    furrow_add_test(fuzz_replay_test SOURCES fuzz_replay_test.cpp LIBRARIES furrow_fuzz_inputs)
    furrow_test_paths(fuzz_replay_test FURROW_FUZZ_DIR ${FURROW_FUZZ_DIR})
    # A planner input as a .furrow project, to plan a finding with furrow-cli (README.md there).
    add_executable(fuzz_decode fuzz_decode.cpp)
    target_link_libraries(fuzz_decode PRIVATE furrow_fuzz_inputs)
endif()
