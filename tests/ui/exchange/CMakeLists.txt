# SPDX-License-Identifier: GPL-3.0-or-later
# The field import dialog, over GIS files that ogr2ogr (Debian: gdal-bin) makes from the
# GeoJSON fixtures.
find_program(FURROW_OGR2OGR ogr2ogr)
if(NOT FURROW_OGR2OGR)
    message(WARNING "ogr2ogr not found (Debian package gdal-bin): field_import_dialog_test will fail")
    set(FURROW_OGR2OGR "")
endif()
furrow_add_test(field_import_dialog_test SOURCES field_import_dialog_test.cpp LIBRARIES furrow_exchange)
target_compile_definitions(field_import_dialog_test PRIVATE FURROW_OGR2OGR="${FURROW_OGR2OGR}")
