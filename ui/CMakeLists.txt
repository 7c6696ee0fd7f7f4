# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_text: the wording of core's results for people; Qt Core only, so the command line
# can use it without a display.
qt_add_library(furrow_text STATIC
    text/problem_text.h text/problem_text.cpp
)
target_include_directories(furrow_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(furrow_text PUBLIC furrow_core Qt6::Core)

if(FURROW_BUILD_GUI)
    add_subdirectory(widgets)
endif()
