# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_setup: the setup panel (Shieh 1993, Fig. 10, extended to trailed units) and the
# user's presets.
qt_add_library(furrow_setup STATIC
    preset_store.h preset_store.cpp
    setup_panel.h setup_panel.cpp
)
# Includes read "setup/setup_panel.h".
target_include_directories(furrow_setup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_setup PUBLIC furrow_ui Qt6::Widgets)
