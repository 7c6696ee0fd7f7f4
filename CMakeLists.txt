# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(Furrow VERSION 0.1.0
        DESCRIPTION "Tillage path planning for tractors: headlands, passes and turns"
        HOMEPAGE_URL "https://example.org/furrow"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release by default, at -O2 rather than CMake's -O3: the code README's speed figures were measured
# with (they were RelWithDebInfo, -O2 -g), without the debug information, which took a third of
# the compile time. -DCMAKE_BUILD_TYPE=RelWithDebInfo for a debugger.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
    set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds." FORCE)
endif()

# ccache where it is installed (.ci/install-deps installs it) and no launcher was chosen. Paths
# are taken relative to the checkout and the build folder is left out of the hash, so another
# clone of the same tree gets the objects already compiled (CI builds a clean clone twice, plain
# and sanitized). The tests' compiled-in paths are relative too (tests/CMakeLists.txt).
find_program(FURROW_CCACHE ccache)
if(FURROW_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=true ${FURROW_CCACHE})
endif()

option(FURROW_BUILD_GUI "Build the desktop application and its tests" ON)
option(FURROW_BUILD_TESTS "Build the test suite" ON)
option(FURROW_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(FURROW_BUILD_FUZZERS "Build the libFuzzer targets (clang; README.md: Fuzzing)" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PROJ 9 REQUIRED CONFIG)

set(FURROW_QT_COMPONENTS Core)
if(FURROW_BUILD_GUI)
    list(APPEND FURROW_QT_COMPONENTS Gui Widgets Concurrent Charts Svg LinguistTools)
endif()
if(FURROW_BUILD_TESTS)
    list(APPEND FURROW_QT_COMPONENTS Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${FURROW_QT_COMPONENTS})
qt_standard_project_setup()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(FURROW_BUILD_FUZZERS)
    # Everything in this build carries the sanitizers; tests/fuzz links libFuzzer's main().
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

# A sanitized build of everything (CI runs the suite under address;undefined and the tests
# that plan off the GUI thread under thread). Any report aborts the test that made it.
set(FURROW_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address;undefined or thread")
if(FURROW_SANITIZE)
    list(JOIN FURROW_SANITIZE "," furrow_sanitizers)
    add_compile_options(-fsanitize=${furrow_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=${furrow_sanitizers})
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(resources)
add_subdirectory(app)
add_subdirectory(translations)

if(FURROW_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(FURROW_BUILD_FUZZERS AND NOT FURROW_BUILD_TESTS)
    add_subdirectory(tests/fuzz)
endif()

add_subdirectory(packaging)
