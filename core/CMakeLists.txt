# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_core: plain C++ (Eigen, Boost.Geometry, PROJ). It must never link a Qt module;
# every module below adds its own sources to the target.
add_library(furrow_core STATIC)
target_include_directories(furrow_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(furrow_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE PROJ::proj)
target_compile_definitions(furrow_core PUBLIC FURROW_VERSION="${PROJECT_VERSION}")

add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(model)
add_subdirectory(turns)
add_subdirectory(planning)
add_subdirectory(stats)
add_subdirectory(io)
