# SPDX-License-Identifier: GPL-3.0-or-later
# Resources compiled into the desktop application (through furrow_ui, so the widgets' tests
# see the same icons and example). Installed copies are in packaging/.
if(NOT FURROW_BUILD_GUI)
    return()
endif()

qt_add_resources(furrow_ui "furrow_icons"
    PREFIX "/"
    FILES
        icons/furrow.svg
        icons/actions/application-exit.svg
        icons/actions/document-export.svg
        icons/actions/document-new.svg
        icons/actions/document-open.svg
        icons/actions/document-revert.svg
        icons/actions/document-save.svg
        icons/actions/document-save-as.svg
        icons/actions/edit-redo.svg
        icons/actions/edit-undo.svg
        icons/actions/preferences-system.svg
        icons/actions/help-about.svg
        icons/actions/zoom-fit-best.svg
        icons/actions/zoom-in.svg
        icons/actions/zoom-out.svg
)

# The example project opened when furrow starts without a file. Until it exists, the
# application builds the same project from core's Shieh 1993 field and preset.
set(FURROW_EXAMPLE_PROJECT ${CMAKE_CURRENT_SOURCE_DIR}/examples/shieh1993-hexagon.furrow)
if(EXISTS ${FURROW_EXAMPLE_PROJECT})
    qt_add_resources(furrow_ui "furrow_examples"
        PREFIX "/"
        FILES examples/shieh1993-hexagon.furrow
              examples/shieh1993-rectangle.furrow
              examples/notched-parcel-with-pond.furrow
    )
else()
    message(STATUS "resources/examples/shieh1993-hexagon.furrow not found: furrow will build its example")
endif()
