# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of core/io: JSON, project files, field import, projection, the bad example files, and
# the report's CSVs.
set(FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples)

furrow_add_test(test_json SOURCES test_json.cpp)
furrow_add_test(test_project_file SOURCES test_project_file.cpp)
furrow_add_test(test_project_obstacles SOURCES test_project_obstacles.cpp)
furrow_add_test(test_field_import SOURCES test_field_import.cpp)
furrow_add_test(test_projection SOURCES test_projection.cpp LIBRARIES PROJ::proj)
furrow_add_test(test_file_problems SOURCES test_file_problems.cpp LIBRARIES furrow_text)
furrow_add_test(test_report_csv SOURCES test_report_csv.cpp)
furrow_add_test(test_gis_export SOURCES test_gis_export.cpp LIBRARIES GDAL::GDAL)
# Fields in through GDAL/OGR; the test writes its files with GDAL itself.
furrow_add_test(test_gis_import SOURCES test_gis_import.cpp LIBRARIES furrow_text GDAL::GDAL)
# Multipolygons: each part a field of its own (the fixture tests/fixtures/gis/two_part_field.geojson).
furrow_add_test(test_gis_parts SOURCES test_gis_parts.cpp LIBRARIES furrow_text GDAL::GDAL)
# ISOXML: the exported TASKDATA.XML is checked against the ISO 11783-10 schema by xmllint
# (libxml2-utils), with the schema copied into the fixtures so a clean clone has it.
find_program(FURROW_XMLLINT xmllint)
furrow_add_test(test_isoxml SOURCES test_isoxml.cpp LIBRARIES furrow_text PROJ::proj)
furrow_test_paths(test_isoxml FURROW_ISOXML_SCHEMA ${FURROW_FIXTURES_DIR}/isoxml/ISO11783_TaskFile_V4-3.xsd)
target_compile_definitions(test_isoxml PRIVATE
    FURROW_XMLLINT="$<$<BOOL:${FURROW_XMLLINT}>:${FURROW_XMLLINT}>")
foreach(test test_field_import test_file_problems)
    furrow_test_paths(${test} FURROW_EXAMPLES_DIR ${FURROW_EXAMPLES_DIR})
endforeach()
