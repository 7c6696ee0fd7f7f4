# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli import, run as a process over GIS files that ogr2ogr (Debian: gdal-bin) makes
# from the GeoJSON fixtures.
find_program(FURROW_OGR2OGR ogr2ogr)
if(NOT FURROW_OGR2OGR)
    message(WARNING "ogr2ogr not found (Debian package gdal-bin): test_import_command will fail")
    set(FURROW_OGR2OGR "")
endif()
furrow_add_test(test_import_command SOURCES test_import_command.cpp)
target_compile_definitions(test_import_command PRIVATE FURROW_OGR2OGR="${FURROW_OGR2OGR}")
add_dependencies(test_import_command furrow-cli)
