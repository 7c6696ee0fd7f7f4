# SPDX-License-Identifier: GPL-3.0-or-later
# Files in and out: the JSON reader/writer, .furrow projects, field import (CSV, GeoJSON),
# the projection between WGS 84 and the field's local plane (PROJ), and the plan's exports
# (summary JSON, path CSV, the report's per-pass table and CSVs).
target_sources(furrow_core PRIVATE
    loaded.h
    json.h json.cpp
    reading.h reading.cpp
    file_access.h file_access.cpp
    projection.h projection.cpp
    project_file.h project_file.cpp
    field_import.h field_import.cpp
    plan_export.h plan_export.cpp
    pass_table.h pass_table.cpp
    cell_table.h cell_table.cpp
    report_csv.h report_csv.cpp
    gdal_support.h gdal_support.cpp
    isoxml.h isoxml.cpp
    gis_import.h gis_import.cpp
    gis_export.h gis_export.cpp
)
# The JSON reading is nlohmann/json's (Debian: nlohmann-json3-dev), header-only; json.cpp
# alone includes it.
find_package(nlohmann_json 3.11 REQUIRED CONFIG GLOBAL) # GLOBAL: furrow_core's users see it too
target_link_libraries(furrow_core PRIVATE nlohmann_json::nlohmann_json)
# Vector GIS files in and out (Shapefile, GeoPackage, KML, GML, GeoJSON) through GDAL/OGR
# (Debian: libgdal-dev); ISOXML TASKDATA.XML through pugixml (libpugixml-dev).
find_package(GDAL 3.6 REQUIRED CONFIG GLOBAL)
find_package(pugixml 1.13 REQUIRED CONFIG GLOBAL)
target_link_libraries(furrow_core PRIVATE GDAL::GDAL pugixml::pugixml)
