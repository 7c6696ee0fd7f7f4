# SPDX-License-Identifier: GPL-3.0-or-later
# The setup panel and its presets; offscreen, with their own application names.
furrow_add_test(setup_panel_test SOURCES setup_panel_test.cpp LIBRARIES furrow_setup)
furrow_add_test(preset_store_test SOURCES preset_store_test.cpp LIBRARIES furrow_setup)
