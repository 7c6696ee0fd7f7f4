# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_preferences: the preferences (language, unit of areas, snapping), their store in
# QSettings, the dialog, and installing the translators of a language.
qt_add_library(furrow_preferences STATIC
    language.h language.cpp
    preferences.h preferences.cpp
    preferences_dialog.h preferences_dialog.cpp
)
target_include_directories(furrow_preferences PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_preferences PUBLIC furrow_ui Qt6::Widgets)
