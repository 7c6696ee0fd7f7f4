# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_charts: the charts dock (Qt Charts) of the turn library's figures against the
# headland angle and of the current plan; series data from core in turn_chart_data.
qt_add_library(furrow_charts STATIC
    turn_chart_data.h turn_chart_data.cpp
    charts_panel.h charts_panel.cpp
)
# Includes read "charts/charts_panel.h", like "widgets/project_document.h".
target_include_directories(furrow_charts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_charts PUBLIC furrow_ui Qt6::Charts Qt6::Svg)
