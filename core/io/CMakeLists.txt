# SPDX-License-Identifier: GPL-3.0-or-later
# Files in and out: the JSON reader/writer, .furrow projects, field import (CSV, GeoJSON)
# and the projection between WGS 84 and the field's local plane (PROJ).
target_sources(furrow_core PRIVATE
    loaded.h
    json.h json.cpp
    reading.h reading.cpp
    file_access.h file_access.cpp
    projection.h projection.cpp
    project_file.h project_file.cpp
    field_import.h field_import.cpp
    plan_export.h plan_export.cpp
)
