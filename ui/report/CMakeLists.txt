# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_report: the plan's PDF report and its printing, shared by the window and furrow-cli.
# It paints with the screen's code: FieldPainter for the map, the charts dock's charts, the
# statistics panel's figures, the scenario panel's table and chart.
# GLOBAL: furrow-cli and the tests link this library from other folders.
find_package(Qt6 6.4 REQUIRED COMPONENTS PrintSupport GLOBAL)
qt_add_library(furrow_report STATIC
    report.h report.cpp
    report_preview.h report_preview.cpp
)
# Includes read "report/report.h", like "widgets/project_document.h".
target_include_directories(furrow_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_report PUBLIC furrow_ui furrow_charts furrow_scenarios Qt6::PrintSupport)
