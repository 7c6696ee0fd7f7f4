# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli plan --kml/--geojson/--shapefile/--gpkg, run as a process; the files read back
# with OGR.
furrow_add_test(test_gis_export_command SOURCES test_gis_export_command.cpp LIBRARIES GDAL::GDAL)
furrow_test_paths(test_gis_export_command FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)
add_dependencies(test_gis_export_command furrow-cli)
