# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_text: the wording of core's results for people; Qt Core only, so the command line
# can use it without a display.
qt_add_library(furrow_text STATIC
    text/problem_text.h text/problem_text.cpp
)
target_include_directories(furrow_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(furrow_text PUBLIC furrow_core Qt6::Core)

if(NOT FURROW_BUILD_GUI)
    return()
endif()

# furrow_ui (widgets/, commands/): the project document, its undo commands, the field view.
add_subdirectory(widgets)
# The workbench's parts, each a library on furrow_ui.
set(FURROW_UI_PARTS setup editor charts scenarios preferences report exchange CACHE STRING
    "The workbench's parts to build (folders of ui/); a part left out is missing from the window")
set(FURROW_UI_PART_LIBRARIES "")
foreach(part IN LISTS FURROW_UI_PARTS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
        list(APPEND FURROW_UI_PART_LIBRARIES furrow_${part})
    endif()
endforeach()
# furrow_workbench: the main window, wiring the parts together.
add_subdirectory(workbench)
