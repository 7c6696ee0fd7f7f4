# SPDX-License-Identifier: GPL-3.0-or-later
# The charts dock: its series against core's turn library and plan, hover, saving.
furrow_add_test(charts_panel_test SOURCES charts_panel_test.cpp LIBRARIES furrow_charts Qt6::Svg)
furrow_add_test(turn_chart_data_test SOURCES turn_chart_data_test.cpp LIBRARIES furrow_charts)
