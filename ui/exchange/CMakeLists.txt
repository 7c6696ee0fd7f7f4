# SPDX-License-Identifier: GPL-3.0-or-later
# furrow_exchange: fields in from GIS and ISOXML files (the dialog that lists a file's polygon
# features or partfields and imports the one chosen, through core/io/gis_import.h and
# core/io/isoxml.h).
qt_add_library(furrow_exchange STATIC
    gis_feature_model.h gis_feature_model.cpp
    isoxml_partfield_model.h isoxml_partfield_model.cpp
    field_import_dialog.h field_import_dialog.cpp
)
target_include_directories(furrow_exchange PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(furrow_exchange PUBLIC furrow_ui furrow_text Qt6::Widgets)
