#!/usr/bin/env bash
# Writes the seed corpora of fuzz_isoxml and fuzz_gis_import (corpus/<target>/) from the
# fixtures of tests/fixtures, with ogr2ogr (gdal-bin) for the GIS formats. A GIS seed is one
# letter naming its format (J GeoJSON, K KML, G GML, P GeoPackage, S Shapefile: see
# kGisFormats in fuzz_exchange_inputs.cpp) and then the file; a Shapefile's .shp, .shx, .dbf
# and .prj follow each other, each but the last ended by the part separator.
#   bash tests/fuzz/make_exchange_seeds.sh     (then commit what changed)
set -euo pipefail
cd "$(dirname "$0")"
fixtures=../fixtures
isoxml=corpus/fuzz_isoxml
gis=corpus/fuzz_gis_import
separator=$'\n--furrow-fuzz-part--\n'
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$isoxml" "$gis"

cp "$fixtures"/isoxml/*.xml "$isoxml"/
# pugixml reads UTF-16 too (and converts it): the places of problems must still be found.
for name in two-partfields bad-latitude; do
    sed 's/encoding="UTF-8"/encoding="UTF-16"/' "$fixtures/isoxml/$name.xml" | iconv -f UTF-8 -t UTF-16 >"$isoxml/utf16-$name.xml"
done
# furrow-export-hexagon.xml is what furrow-cli plan --isoxml writes (kept as written, not
# made here: furrow-cli plan --field corpus/fuzz_geojson/hexagon-yambol.geojson
# --preset shieh1993 --isoxml DIR).

# seed NAME LETTER FILE: the letter, then the file.
seed() { { printf '%s' "$2"; cat "$3"; } >"$gis/$1"; }
# shapefile NAME SHP: its parts, the .prj last (left out when there is none).
shapefile() {
    local stem="${2%.shp}"
    {
        printf 'S'
        cat "$stem.shp"; printf '%s' "$separator"
        cat "$stem.shx"; printf '%s' "$separator"
        cat "$stem.dbf"; printf '%s' "$separator"
        [ ! -e "$stem.prj" ] || cat "$stem.prj"
    } >"$gis/$1"
}
# GeoPackages hold 4 KiB pages of mostly empty tables: 512-byte pages keep a seed small.
gpkg() {
    ogr2ogr -f GPKG "$scratch/$1.gpkg" "$2" "${@:3}"
    sqlite3 "$scratch/$1.gpkg" 'PRAGMA page_size=512; VACUUM;'
    seed "gpkg-$1.bin" P "$scratch/$1.gpkg"
}

hexagon=corpus/fuzz_geojson/hexagon-yambol.geojson
for name in two_fields holed_field dented_field_utm35n; do
    seed "geojson-$name.bin" J "$fixtures/gis/$name.geojson"
done
seed geojson-hexagon.bin J "$hexagon"
ogr2ogr -f GeoJSON "$scratch/multi.geojson" "$fixtures/gis/two_fields.geojson" -nlt MULTIPOLYGON
seed geojson-multipolygon.bin J "$scratch/multi.geojson"
ogr2ogr -f GeoJSON "$scratch/lines.geojson" "$hexagon" -nlt MULTILINESTRING
seed geojson-line.bin J "$scratch/lines.geojson"

for name in two_fields holed_field; do
    ogr2ogr -f KML "$scratch/$name.kml" "$fixtures/gis/$name.geojson"
    seed "kml-$name.bin" K "$scratch/$name.kml"
done
ogr2ogr -f LIBKML "$scratch/hexagon.kml" "$hexagon"
seed kml-hexagon-libkml.bin K "$scratch/hexagon.kml"

for name in two_fields dented_field_utm35n; do
    ogr2ogr -f GML "$scratch/$name.gml" "$fixtures/gis/$name.geojson"
    seed "gml-$name.bin" G "$scratch/$name.gml"
done
ogr2ogr -f GML "$scratch/hexagon.gml" "$hexagon" -dsco FORMAT=GML3
seed gml-hexagon-gml3.bin G "$scratch/hexagon.gml"

gpkg hexagon "$hexagon"
gpkg two_fields "$fixtures/gis/two_fields.geojson"

ogr2ogr -f "ESRI Shapefile" "$scratch/hexagon.shp" "$hexagon"
shapefile shp-hexagon.bin "$scratch/hexagon.shp"
ogr2ogr -f "ESRI Shapefile" "$scratch/dented.shp" "$fixtures/gis/dented_field_utm35n.geojson"
shapefile shp-dented-utm35n.bin "$scratch/dented.shp"
rm "$scratch/hexagon.prj"
shapefile shp-hexagon-without-prj.bin "$scratch/hexagon.shp"
