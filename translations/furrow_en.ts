<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>CornerEdits</name>
    <message>
        <source>Insert corner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s)</source>
        <translation>
            <numerusform>Delete %n corner</numerusform>
            <numerusform>Delete %n corners</numerusform>
        </translation>
    </message>
    <message>
        <source>Start at corner %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FieldPainter</name>
    <message>
        <source>Unnamed field</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Area %1 · %n corner(s)</source>
        <translation>
            <numerusform>Area %1 · %n corner</numerusform>
            <numerusform>Area %1 · %n corners</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n corner(s)</source>
        <translation>
            <numerusform>%n corner</numerusform>
            <numerusform>%n corners</numerusform>
        </translation>
    </message>
    <message>
        <source>guiding edge (corner 1 → 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>working path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reversing (dashed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>transit between parts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unworked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>machine&apos;s swept envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>obstacle (not worked)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>obstacle&apos;s safety margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 net, %n obstacle(s)</source>
        <translation>
            <numerusform>%1 net, %n obstacle</numerusform>
            <numerusform>%1 net, %n obstacles</numerusform>
        </translation>
    </message>
    <message>
        <source>convex cell (its number: the driving order)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FurrowCli</name>
    <message>
        <source>unknown command “%1”; try furrow-cli --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes no value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 needs a value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown option %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects a number (with a decimal point), not “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects a whole number, not “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown preset “%1”; known presets: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--hitch expects one of %1, not “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validate needs at least one file; try furrow-cli validate --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>without a name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: OK (field %2, %3 corners, %4 ha)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli turns [OPTIONS] --alpha FROM:TO:STEP

Prints CSV with one row for every headland angle α and every turn of the turn
library: its curved, straight and reverse parts, length, gear shifts, the minimum
headland it needs, the passes k (the least whole number with k·B ≥ that minimum),
the real headland k·B and the time. A turn that cannot be built for the machine has
feasible=0 and empty figures; the reason is printed to stderr once per turn.

  --alpha FROM:TO:STEP  headland angles in degrees, e.g. 20:90:10 (or one angle, 60);
                        every angle must lie in [-90, 90] and not be 0. α is the angle
                        between the headland boundary and the passes (90 for a
                        rectangular field); negative α mirrors the turns.
  --preset NAME         start from a preset (shieh1993, trendafilov2018);
                        default trendafilov2018
  --implement-width M   working width B
  --kinematic-length M  kinematic length l_a of a trailed unit
  --radius M            turning radius R
  --spacing M           spacing s between neighbouring passes
  --curve-speed KMH     speed on the arcs of a turn
  --straight-speed KMH  speed on the forward straights of a turn
  --reverse-speed KMH   reverse speed
  --shift-time S        time of one gear shift between forward and reverse
  also: --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,
        --implement-offset M, --hitch mounted|trailed
  --help                show this help

How each turn uses α:
  u, reverse, figure8, omega (pass-end turns, Shieh 1993): the two passes meet a
    boundary slanted at α, so their ends are s/tan α apart; the shorter leg is
    extended by that straight (rule 5). At 90 they are the square turns.
  l, delta, alpha, outer_corner (corner turns, Shieh 1993): built at the exterior
    angle φ = α of the loop&apos;s corner; at 90 they are Shieh&apos;s 90-degree corners.
  oblong_pear, shortened_pear, eight (trailed unit, Trendafilov 2018): at α, both
    directions (left and right); the others are mirror images and say &apos;any&apos;.

Columns: alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,
headland_min_m,passes,headland_m,time_s,feasible (lengths in m, time in s, C locale).

Exit status: 0 success, 2 invalid option or machine.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha expects FROM:TO:STEP in degrees (for example 20:90:10) or one angle, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha: the step must be greater than 0; it is %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha: FROM (%1) is greater than TO (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha: headland angles lie between -90 and 90 degrees; %1:%2 goes beyond</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha: %1 gives %2 angles; at most %3 are allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--alpha: %1 includes 0, which is not a headland angle (the passes would run along the boundary); leave it out, e.g. -90:-10:10 and 10:90:10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turns takes no file or other argument: “%1”; try furrow-cli turns --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turns needs --alpha FROM:TO:STEP (degrees); try furrow-cli turns --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 is not feasible (first at α = %3°): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects one of %2, not “%3”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects metres or “auto”, not “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan takes one project file; got %1 files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan needs a field: give a project file or --field FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--direction expects edge, auto or an angle in degrees, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--cover-remainder expects yes or no, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--summary expects json, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli COMMAND [OPTIONS]

Plans the tillage path of a tractor in a field (Shieh 1993, Trendafilov 2018).

Commands:
  validate FILE...   check fields (.csv .geojson .shp .gpkg .kml .gml .xml) and projects
                     (.furrow); prints every problem and exits 2 if any file has an error
  turns              CSV of every headland turn over a range of headland angles
                     (furrow-cli turns --help)
  plan               plan the path over a field (furrow-cli plan --help)
  import FILE        a field from a GIS file (Shapefile, GeoPackage, KML, GML,
                     GeoJSON) as a project (furrow-cli import --help)
  batch FILE...      plan many projects or fields at once into one summary CSV
                     (furrow-cli batch --help)

Options:
  --help             show this help
  --version          show the version

Exit status: 0 success, 2 invalid input, 1 other failure.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli validate FILE...

Checks field files (.csv with x,y in metres; .geojson or .json in WGS 84 longitude/
latitude; .shp, .gpkg, .kml, .gml with one polygon; ISOXML TASKDATA.XML) and
projects (.furrow). Every problem is printed to standard error as
FILE:LINE:COLUMN at JSON-PATH: error|warning: MESSAGE; a valid file gets a line
FILE: OK (field NAME, N corners, AREA ha) on standard output.

Options:
  --help   show this help

Exit status: 0 when every file is valid (warnings allowed), 2 when any file has an error.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--reference expects LONGITUDE,LATITUDE in degrees, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects a length of 0 m or more, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no coordinate reference system</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>layer “%1” (%2): %n polygons</source>
        <translation>
            <numerusform>layer “%1” (%2): %n polygon</numerusform>
            <numerusform>layer “%1” (%2): %n polygons</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>area unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  feature %1: %2, %3, %4 corners, %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(only the first %1 polygons are listed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>import needs one GIS file; try furrow-cli import --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>import needs the project to write: -o FIELD.furrow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--feature counts from 1, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, layer “%2”, feature %3 (%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>furrow-cli: %1: not imported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3 (%4): %5 corners, %6 ha written to %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli batch PROJECT_OR_FIELD... --summary-csv FILE [OPTIONS]

Plans every project (.furrow) or field file (those validate opens, planned with the
shieh1993 machine and plan) given, several at once, and writes one summary CSV with a
row per input in the order given: the file (name), the keys of plan --summary json,
the turn counts as turns_&lt;name&gt;, and a last column problem saying why an input was
not planned. An input that cannot be read or planned does not stop the others.
Progress goes to standard error, then every problem found.

  --summary-csv FILE  the summary (RFC 4180, CRLF, C locale); required
  --threads N         how many inputs are planned at once (default: one per processor)
  --report-dir DIR    also write each planned input&apos;s PDF report there, as
                      STEM.pdf after its file (STEM-2.pdf for a second of that stem);
                      the folder is made if missing (needs the desktop libraries)
  --paper a4|letter   the reports&apos; paper (default a4)
  --help              show this help

Exit status: 0 when every input was planned, 2 when any was not (the CSV is still
written) or the CSV or a report cannot be written.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the report %1 could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reports %1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>batch needs at least one project or field file; try furrow-cli batch --help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>batch needs --summary-csv FILE for its results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--paper expects a4 or letter, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--report-dir needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: error: the report folder cannot be made: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--threads expects at least 1, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>planned %1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--report-pdf needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--holes expects obstacles or refuse, not “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--part counts from 1, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>furrow-cli: --partfield expects a position from 1 to %1 or a partfield&apos;s designator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>furrow-cli: choose the part to plan with --part N, from 1 to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>furrow-cli: --part expects a part from 1 to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--partfield expects a position from 1 or a partfield&apos;s designator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--partfield counts from 1, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 chooses within the --field file; give --field FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--part chooses a part of a multipolygon in a GeoJSON or GIS file; an ISOXML file&apos;s partfield is chosen with --partfield</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--partfield chooses a partfield of an ISOXML file (.xml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli import FILE [OPTIONS] -o FIELD.furrow

Reads a field from a GIS vector file through GDAL/OGR: Shapefile (.shp), GeoPackage
(.gpkg), KML, GML or GeoJSON, in any coordinate reference system, and writes it as
a project with the default machine and plan (the Shieh 1993 preset). A layer that
does not say its coordinate reference system is refused. A boundary recorded by GPS
is simplified; when its dents are within the convex tolerance, its convex hull is
planned and the area that adds is reported; deeper dents are the field&apos;s own and
kept (a field that is not convex is planned on convex cells). A polygon&apos;s holes
are its obstacles. Each part of a multipolygon is a field of its own: choose one
with --part (without it, a multipolygon of several parts is refused).

  --list                 print the layers and their polygon features; write nothing
  --layer NAME           the layer holding the field
  --feature N            the feature in that layer, counted from 1 as --list shows
                         (default: the only polygon of the layer or the file)
  --part N               the part of a multipolygon feature, counted from 1 as
                         --list shows
  --simplify M           simplify the boundary within M metres (default 0.1; 0 keeps
                         every corner)
  --convex-tolerance M   plan the convex hull over dents up to M metres deep
                         (default 0.5; 0 keeps every dent)
  --holes obstacles|refuse  a polygon&apos;s holes become the field&apos;s obstacles, planned
                         around (default), or refuse the feature
  -o, --output FILE      the project to write (written atomically)
  --help                 show this help

Exit status: 0 success, 2 when the file, the feature or an option is refused.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    part %1 of %2: %3 corners, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3, part %4 of %5 (%6): %7 corners, %8 ha written to %9</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: furrow-cli plan [PROJECT.furrow] [OPTIONS]

Plans the tractor&apos;s path over a field: headland loops, passes and every turn
(Shieh 1993; trailed turns of Trendafilov 2018 at each pass end&apos;s own angle). A
field that is not convex or holds obstacles is planned on convex cells joined by
transits.
Without a project, the machine and plan come from --preset (default shieh1993).

  --field FILE               the field: .csv (x,y in metres), .geojson, a GIS file
                             with one polygon (.shp .gpkg .kml .gml; several: use
                             furrow-cli import) or an ISOXML TASKDATA.XML (its first
                             partfield, or the one --partfield names)
  --part N                   the part of a multipolygon in the field file, from 1:
                             each part is a field of its own, planned alone
  --partfield N|NAME         the ISOXML partfield to plan: its position in the file,
                             from 1, or its designator
  --holes obstacles|refuse   the field file&apos;s holes become its obstacles (default)
                             or refuse the file
  --preset NAME              shieh1993 or trendafilov2018: machine and plan settings
  --method continuous|return
  --headland M|auto          return method: headland width; auto = the least k·B
                             every chosen turn fits; continuous: the band of loops
                             around a central return-plowed region (auto: loops only)
  --zones LIST               one method per zone: gathering,casting,sequencing
  --start-node N             the node where the rotation starts (1-based)
  --continuous-turns any|l|delta|alpha
  --return-turns any|u|reverse|figure8|omega|oblong_pear|shortened_pear|eight
  --policy paper|fastest     Shieh&apos;s rules, or the quickest turn that fits
  --direction edge|auto|DEG  passes along node 1→2, the quickest direction, or an angle
  --cell-directions field|per_cell
                             on a field planned on convex cells (not convex, or with
                             obstacles): every cell&apos;s passes in the plan&apos;s direction
                             (default), or each cell&apos;s in the direction that plans it
                             best; no effect on a convex field without obstacles
                             (summary: cell_directions)
  --cover-remainder yes|no   work the strip Shieh&apos;s rule 7 leaves with one more pass
                             (default yes; the shieh1993 preset: no, as Table 1)
  --boundary hard|soft       hard: the turns keep the whole machine, tractor and
                             implement, inside (a warning says where none can); soft
                             (default): a passable edge (a farm road), only the path
                             is kept inside and turns may cross it
  --boundary-margin M        the strip along the boundary kept clear, metres (default 0)
                             (summary: boundary, boundary_margin_m, and
                             boundary_excursion_m, how far the machine gets past it)
  --summary json             print the plan&apos;s figures as one JSON object
  --path-csv FILE            write the path: x_m,y_m,heading_deg,kind,gear,piece
  --summary-csv FILE         write the summary as CSV: a name column, the keys of
                             --summary json, the turn counts as turns_&lt;name&gt;
  --pass-csv FILE            write one row per pass: its length, and at each end
                             the headland angle and the turn with its length, time
                             and reason; on cells, the pass&apos;s cell
  --cells-csv FILE           write one row per convex cell of a field planned on
                             cells: its order, method, headland, area, passes, turns,
                             loops, length, time, the transit to it and its direction
                             (a field planned whole: the header only)
                             (CSV files: RFC 4180, CRLF, C locale)
  --report-pdf FILE          write the plan&apos;s report as a PDF: map, inputs, figures,
                             the per-pass table and the charts (--paper a4|letter)
  --isoxml DIR               write DIR/TASKDATA.XML (ISO 11783-10 v4.3) for a tractor
                             terminal: boundary, headland, one guidance line per pass
  --kml FILE                 write the boundary, headland, passes, turns and path as
                             styled placemarks for Google Earth (a field in local
                             metres needs --reference)
  --geojson FILE             the same as a GeoJSON FeatureCollection with properties
                             (kind, pass, turn, length_m, time_s; WGS 84, or the
                             field&apos;s own metres under a local CRS)
  --shapefile DIR|FILE.shp   the same as one Shapefile per layer: DIR/boundary.shp,
                             headland, passes, turns, path; or FILE_boundary.shp, ...
  --gpkg FILE                the same as a GeoPackage, one layer per kind
  --reference LON,LAT        where a field drawn in local metres lies on the Earth:
                             the WGS 84 degrees of its (0,0), for exports that need
                             longitude and latitude (ignored for a geo-referenced field)
  machine: --implement-width M, --kinematic-length M, --radius M, --spacing M,
    --curve-speed KMH, --straight-speed KMH, --reverse-speed KMH, --shift-time S,
    --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,
    --implement-offset M, --hitch mounted|trailed,
    --setup-time S (coming back to set up at one unworked place, default 60)
  The automatic choices (--direction auto, an automatic headland) minimise the total
  time plus the time to work the unworked land afterwards: its area / (implement
  width x forward speed) + the set-up time per unworked place (summary: cleanup_time_s,
  objective_s). The automatic headland weighs the least k x width that fits and the next
  two; --direction auto every direction its search plans in full.

Exit status: 0 planned, 2 invalid field, machine, option or file, an output file that
cannot be written, or no plan possible.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>furrow-cli: %1: the field is convex and has no obstacles, so it is planned whole, without cells: the file holds the header only</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ObstacleEdits</name>
    <message>
        <source>Add obstacle %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insert corner %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s) of %1</source>
        <translation>
            <numerusform>Delete %n corner of %1</numerusform>
            <numerusform>Delete %n corners of %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Safety margin of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PathOverlay</name>
    <message>
        <source>Working: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Working: headland loop %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Working</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The whole turn: %1, %2 (with gear shifts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transit between parts of the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>arc of radius %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>straight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reversing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This piece: %1, %2, %3 long, %4 to drive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driven from %1 to %2 after the start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shifting into reverse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shifting into forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Working %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Working headland loop %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving to the next part of the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, reversing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <comment>a cell not planned</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell not planned
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell %1 of %2 in the driving order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Return plowing, headland %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continuous plowing, band of loops %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <comment>a cell&apos;s passes, turns and loops</comment>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n pass(es)</source>
        <translation>
            <numerusform>%n pass</numerusform>
            <numerusform>%n passes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n turn(s)</source>
        <translation>
            <numerusform>%n turn</numerusform>
            <numerusform>%n turns</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n loop(s)</source>
        <translation>
            <numerusform>%n loop</numerusform>
            <numerusform>%n loops</numerusform>
        </translation>
    </message>
    <message>
        <source>Transit from cell %1 to cell %2 in the driving order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving to cell %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ProblemText</name>
    <message>
        <source>%1 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tractor length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tractor width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forward (working) speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reverse speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turning speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gear-shift time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turning radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implement width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pass spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implement-to-tractor distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kinematic length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed on the curved parts of a turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed on the straight parts of a turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>headland width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>band width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>driving direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>headland angle α</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The field boundary needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>The field boundary needs at least 3 different corners; it has %n.</numerusform>
            <numerusform>The field boundary needs at least 3 different corners; it has %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of the field has a coordinate that is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner %1 of the field is the same point as corner %2; remove one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field boundary crosses itself: the edge from corner %1 meets the edge from corner %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field has no area to work (%1 m²): its corners lie on one line or too close together.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field is %1 km across, more than the %2 km a field can be; are the coordinates in metres?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 must be greater than zero; it is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 cannot be negative; it is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 of %2 is more than the largest sensible value, %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pass spacing (%1) is wider than the implement (%2): strips between the passes would stay unworked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A trailed implement needs a kinematic length greater than zero.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan needs at least one zone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The start node must be 1 or more; it is %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The start node is %1, but the field has only %2 corners.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file cannot be read: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file cannot be written: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file is empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file is %1 MB, more than the %2 MB a field or project file can be.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not valid JSON: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected %1 here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The key “%1” is missing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not allowed here; use one of: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file does not say which version of the Furrow format it uses (key “schema_version”).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file uses version %1 of the Furrow format; this Furrow reads up to version %2. Open it with a newer Furrow.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a number; expected x and y in metres.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Expected 2 values (x,y in metres); found %n.</source>
        <translation>
            <numerusform>Expected 2 values (x,y in metres); found %n.</numerusform>
            <numerusform>Expected 2 values (x,y in metres); found %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>The file holds no corners; expected lines of x,y in metres.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoJSON type “%1” cannot be a field; expected a Polygon, a Feature or a FeatureCollection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longitude %1, latitude %2 is not a place on Earth; expected WGS 84 degrees, longitude first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; the first one was taken as the field.</source>
        <translation>
            <numerusform>The file holds %n polygon; it was taken as the field.</numerusform>
            <numerusform>The file holds %n polygons; the first one was taken as the field.</numerusform>
        </translation>
    </message>
    <message>
        <source>The coordinates could not be projected to a local plane: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The key “%1” appears twice; keep one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The key “%1” is not known here and was ignored; check its spelling.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The number %1 is too large or too small to use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file nests deeper than %1 levels; it is not a field or project file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file holds more than %1 values; it is too large to be a field or project file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file says it uses version %1 of the Furrow format, which does not exist; expected a whole number from 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field has %1 corners, more than the %2 Furrow can plan; simplify the boundary.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Reading stopped after %n problems.</source>
        <translation>
            <numerusform>Reading stopped after %n problem.</numerusform>
            <numerusform>Reading stopped after %n problems.</numerusform>
        </translation>
    </message>
    <message>
        <source>The GeoJSON file holds no polygon; a field needs a Polygon or MultiPolygon.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown problem.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reverse (▽) turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>figure-8 turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δ turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outer-corner turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>oblong pear-shaped turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shortened pear-shaped turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>eight-shaped turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exterior angle of the corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offset between the pass ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 needs a pass spacing of at least %2; it is %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 works only with a pass spacing of at most %2; it is %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At a headland angle of %1 the %2 works only with a kinematic length of at most %3; it is %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 needs a turning radius of at least the kinematic length, %2; the radius is %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 is not built by the %2 turn builder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and at most %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and less than %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); make the headland wider.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No headland up to %1 fits every turn of this plan; choose the turns or the headland by hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven at some pass ends (it does not fit or the passes are too far apart for it); %2 is used there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven inside the field at a corner of loop %2; %3 is used there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The machine cannot move between two parts of the plan without leaving the field (its turning radius is too large for the room there); try another start node, direction or headland.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop %1 turns by %2 at one corner, too sharp for a turning radius of %3: no turn stays inside the field there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Internal planner error (%1, by %2); please report it with this field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At some pass ends no turn of the papers fits the %1 headland; the passes are joined by a plain move there. A wider headland (or “auto”) gives proper turns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Internal planner error (%1); please report it with this field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes; the least headland that fits is %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); the least headland that fits is %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furrow does not know files of type “%1”; use .furrow, .csv, .geojson, a GIS file (.shp, .gpkg, .kml, .gml) or ISOXML (.xml).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not valid XML: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The XML file holds “%1”, not ISOXML task data (ISO11783_TaskData).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ISOXML task data holds no partfield (PFD).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>No partfield is called “%1”; the file holds %n partfields.</source>
        <translation>
            <numerusform>No partfield is called “%1”; the file holds %n partfield.</numerusform>
            <numerusform>No partfield is called “%1”; the file holds %n partfields.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no partfield %1; the file holds %n partfields.</source>
        <translation>
            <numerusform>There is no partfield %1; the file holds %n partfield.</numerusform>
            <numerusform>There is no partfield %1; the file holds %n partfields.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n partfields; the first one, “%1”, was taken as the field.</source>
        <translation>
            <numerusform>The file holds %n partfield; the first one, “%1”, was taken as the field.</numerusform>
            <numerusform>The file holds %n partfields; the first one, “%1”, was taken as the field.</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield “%1” has no boundary (a PLN of type 1 with an outer line string).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The partfield&apos;s boundary has %n separate parts; Furrow plans a field of one part only.</source>
        <translation>
            <numerusform>The partfield&apos;s boundary has %n separate part; Furrow plans a field of one part only.</numerusform>
            <numerusform>The partfield&apos;s boundary has %n separate parts; Furrow plans a field of one part only.</numerusform>
        </translation>
    </message>
    <message>
        <source>The attribute %1 is missing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The attribute %1 is “%2”, not a valid value; a point needs its latitude (C) and longitude (D) in degrees.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 needs longitude and latitude, but this field is drawn in local metres; give a reference point (longitude, latitude) for its origin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file cannot be read as a GIS vector file (Shapefile, GeoPackage, KML, GML, GeoJSON): %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The layer “%1” holds no polygon; a field needs one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file holds no polygon; a field needs one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” holds %n polygons; choose the feature to import.</source>
        <translation>
            <numerusform>The layer “%1” holds %n polygon; choose the feature to import.</numerusform>
            <numerusform>The layer “%1” holds %n polygons; choose the feature to import.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; choose the layer and feature to import.</source>
        <translation>
            <numerusform>The file holds %n polygon; choose the layer and feature to import.</numerusform>
            <numerusform>The file holds %n polygons; choose the layer and feature to import.</numerusform>
        </translation>
    </message>
    <message>
        <source>The file has no layer “%1”; its layers are: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The file has %n layers (%1); say which layer the feature is in.</source>
        <translation>
            <numerusform>The file has %n layer (%1); say which layer the feature is in.</numerusform>
            <numerusform>The file has %n layers (%1); say which layer the feature is in.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” has no feature %2; it has %n features.</source>
        <translation>
            <numerusform>The layer “%1” has no feature %2; it has %n feature.</numerusform>
            <numerusform>The layer “%1” has no feature %2; it has %n features.</numerusform>
        </translation>
    </message>
    <message>
        <source>Feature %1 of the layer “%2” is a %3, not a polygon; a field needs a polygon.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The layer “%1” does not say which coordinate reference system it is in (a Shapefile&apos;s .prj may be missing), so its size and place are unknown; give it one, or import the field as a CSV in metres.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The boundary&apos;s %1 corners were simplified to %2 (within %3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The boundary has dents of up to %1; its convex hull is planned, which adds %2 m² to the %3 m² read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set-up time per unworked place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>boundary margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>boundary (hard or soft)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the implement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in turn %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With a hard boundary and a margin of %1, no manoeuvre keeps %2 inside: it would come %3 too close to the boundary %4 at (%5, %6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With a hard boundary, no manoeuvre keeps %1 inside: it would get %2 past the boundary %3 at (%4, %5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 The least band that keeps the machine inside is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 The least headland that keeps the machine inside is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Widen the headland or the band, or make the boundary soft.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keyhole turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Obstacle %1 needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>Obstacle %1 needs at least 3 different corners; it has %n.</numerusform>
            <numerusform>Obstacle %1 needs at least 3 different corners; it has %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 has a coordinate that is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is the same point as the corner before it; remove one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle %1 crosses itself: the edge from its corner %2 meets the edge from its corner %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle %1 has no area (%2 m²): its corners lie on one line or too close together.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is not inside the field; an obstacle must lie inside the boundary without touching it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle %1 crosses or touches the field boundary; an obstacle must lie inside the boundary without touching it (an obstacle at the edge is a dent in the boundary).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 are %3 apart, closer than their safety margins together (%4): the machine cannot pass between them. Join them into one obstacle or narrow the margins.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 overlap or touch; join them into one obstacle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 cannot be negative; it is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is %2, more than the largest sensible margin, %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field has %1 obstacles, more than the %2 a field can hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The field has %n obstacles, and Furrow cannot plan around obstacles yet: the field is not planned rather than planned through them.</source>
        <translation>
            <numerusform>The field has %n obstacle, and Furrow cannot plan around obstacles yet: the field is not planned rather than planned through it.</numerusform>
            <numerusform>The field has %n obstacles, and Furrow cannot plan around obstacles yet: the field is not planned rather than planned through them.</numerusform>
        </translation>
    </message>
    <message>
        <source>The field is not convex: the boundary turns the wrong way at corner %1. It is planned on convex cells joined by transits.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field is not convex: at corner %1 (x %2 m, y %3 m) the boundary dents %4 inside its convex hull, more than the %5 the hull may span. The boundary is kept as it is and planned on convex cells.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell %1 of the field (%2 m²) is too small or too narrow for any plan of this machine; it is left unworked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The feature is a multipolygon of %n separate parts; a plan covers one part: choose the part (1 to %n) to read as the field.</source>
        <translation>
            <numerusform>The feature is a multipolygon of %n separate part; a plan covers one part: choose the part (1 to %n) to read as the field.</numerusform>
            <numerusform>The feature is a multipolygon of %n separate parts; a plan covers one part: choose the part (1 to %n) to read as the field.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no part %1: the feature has %n parts.</source>
        <translation>
            <numerusform>There is no part %1: the feature has %n part.</numerusform>
            <numerusform>There is no part %1: the feature has %n parts.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.</source>
        <translation>
            <numerusform>The polygon has %n hole, which was not to be read: read holes as obstacles to plan around it.</numerusform>
            <numerusform>The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield&apos;s boundary has a hole (a line string of type 2), which was not to be read: read holes and obstacles to plan around it as an obstacle.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReportPainter</name>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>any (Shieh&apos;s rules choose)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unnamed field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furrow plan report · %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field: %1 · Date: %2 · Furrow %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the last plan that could be made; the current inputs differ from it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <comment>north</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Geographic reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>origin at %1° E, %2° N (WGS 84)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trailed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mounted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass-end turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: loops all the way in (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>along the guiding edge (corner 1 → 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the quickest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Work the strip left by rule 7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turns and why they were chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This plan makes no turns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This plan has no passes: its loops turn at the corners.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start of the pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End of the pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Charts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plan to report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plan to report: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print Preview · %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard: the whole machine stays inside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>soft: passable, turns may cross it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells in driving order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transit to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>one per cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>one for the whole field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ScenarioText</name>
    <message>
        <source>Headland width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1), or “auto”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner numbers separated by “;”, or a range such as %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degrees separated by “;”, ranges as first:last:step, “edge” (the guiding edge) or “auto”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zone plans separated by “;”, each a list of %1, %2 or %3 separated by “,”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 and/or %2, separated by “;”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gathering</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>casting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sequencing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>continuous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>return</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fastest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh 1993 Table 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh 1993 Table 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>guiding edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>node %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Example %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ex. %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Example</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a number or a range first:last:step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The range “%1” gives no numbers, or more than %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a corner number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a zone method: use %2, %3 or %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a turn policy: use %2 or %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a method: use %2 or %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>More than %1 values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type at least one value.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::ChartsPanel</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;Chart…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the chart shown as a PNG image or an SVG drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland widths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time budget</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Turn:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Chart…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save this chart as a PNG image or an SVG drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland width [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Work</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gear shifts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass %1: α = %2° (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 at α = %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: none for this machine: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: none above α = %2°: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: none below α = %2°: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: none at α = %2°: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total length l_T</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>curved part l_c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>straight part l_s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length of the %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dashed: Shieh&apos;s turns at the same machine, total length.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, k·B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland width each turn needs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solid: the least headland width E (Trendafilov 2018, Table 1). Dashed: that headland in whole passes, k·B (eq. 1), in the turn&apos;s colour.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time of a turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curved parts at %1 km/h, straight parts at %2 km/h. Dashed: Shieh&apos;s turns at the same machine.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Of the last plan that could be made: the current inputs cannot be planned.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland angle α at every pass end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This plan has no pass ends: its loops turn at corners.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α is positive when the boundary&apos;s corner is on the unit&apos;s right as it enters the headland (Trendafilov 2018, Fig. 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the time goes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2, %3 of the total time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Total time %1. Turns are booked by the turn their pieces belong to; reversing and gear shifts are shown on their own, whichever manoeuvre they are part of.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no such chart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file cannot be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save the chart to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::CornerTable</name>
    <message>
        <source>Add corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type coordinates in metres. Ctrl+V pastes x/y columns from a spreadsheet over the corners from the current row on; Delete removes the selected corners.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a corner after the current one, halfway to the next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected corners</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line %1 is not a pair of numbers x and y: “%2”. Nothing was pasted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 corners are more than the %2 a field can have. Nothing was pasted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clipboard holds no x and y columns to paste.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Paste %n corner(s)</source>
        <translation>
            <numerusform>Paste %n corner</numerusform>
            <numerusform>Paste %n corners</numerusform>
        </translation>
    </message>
    <message>
        <source>Corners &amp;of:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety &amp;margin:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The boundary&apos;s corners or an obstacle&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far the machine keeps from the obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pond, pylon, tree…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a square obstacle in the middle of the field; type its corners or drag them in obstacle mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the obstacle shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Delete obstacle removes the whole obstacle.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::CornerTableModel</name>
    <message>
        <source>Corner %1, x %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner %1, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a coordinate; type metres, such as %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit corner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start node: the plan starts at this corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, corner %2, x %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, corner %2, y %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit corner %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::DisplayUnits</name>
    <message>
        <source>square metres (m²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hectares (ha)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::Exporter</name>
    <message>
        <source>View as &amp;PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a picture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View as &amp;SVG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a vector drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan &amp;Figures as CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the plan&apos;s figures as one CSV row, for a spreadsheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P&amp;asses and Turns as CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save one row per pass: its length, and at each end α and the turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pa&amp;th as CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the path sampled along its length: position, heading, kind and gear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF &amp;Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the report: map, inputs, figures, every pass and turn, the charts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;ISOXML Task Data…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save TASKDATA.XML (ISO 11783-10) with the boundary, headland and guidance lines, for the tractor&apos;s terminal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;KML for Google Earth…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as placemarks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>KML files (*.kml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;GeoJSON…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoJSON features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoJSON files (*.geojson)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;hapefiles…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save one Shapefile per layer: boundary, headland, passes, turns, path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapefiles (*.shp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Geo&amp;Package…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoPackage tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GeoPackage files (*.gpkg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the report, after a preview of its pages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plan of the current project to print yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place the Field on Earth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This field was drawn in local metres. KML and ISOXML need longitude and latitude: give the place of the field&apos;s origin (0, 0), in WGS 84 degrees.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Longitude (east +):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L&amp;atitude (north +):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plan of the current project to export yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the folder does not exist or cannot be written to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Customer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing “%1”…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cells as CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save one row per convex cell: its order, area, passes, turns and time, the transit to it and its direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cells to save: a convex field without obstacles is planned whole, not on cells</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::FieldEditing</name>
    <message>
        <source>Click to place the field&apos;s corners; Enter, a double click or a click on the first corner closes the field; Esc removes the last corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drawing cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>A field needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>A field needs at least three corners; %n placed so far.</numerusform>
            <numerusform>A field needs at least three corners; %n placed so far.</numerusform>
        </translation>
    </message>
    <message>
        <source>Draw field</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Field drawn with %n corner(s).</source>
        <translation>
            <numerusform>Field drawn with %n corner.</numerusform>
            <numerusform>Field drawn with %n corners.</numerusform>
        </translation>
    </message>
    <message>
        <source>Move corner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove last corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set corner %1 as start node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insert corner here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw a new field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drawing a field: click to place corners; Enter, a double click or a click on the first corner closes it; Esc removes the last corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid lines every %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners snap to a %1 grid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Obstacles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the field&apos;s obstacles (ponds, pylons, trees) instead of its boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners, drag an obstacle&apos;s corner, double-click its edge to insert one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it, Esc cancels. Drag an obstacle&apos;s corner to move it, double-click its edge to insert one; Delete removes the selected corner or obstacle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacle mode off: the boundary&apos;s corners can be edited.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>An obstacle needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>An obstacle needs at least three corners; %n placed so far.</numerusform>
            <numerusform>An obstacle needs at least three corners; %n placed so far.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Obstacle added with %n corner(s).</source>
        <translation>
            <numerusform>Obstacle added with %n corner.</numerusform>
            <numerusform>Obstacle added with %n corners.</numerusform>
        </translation>
    </message>
    <message>
        <source>New obstacle cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move corner %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click to place the obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it; Esc cancels it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Shift+Delete deletes the whole obstacle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety Margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety margin of %1 [m]:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename Obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name of %1:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety margin of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave obstacle mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placing an obstacle: click to place its corners; Enter, a double click or a click on its first corner closes it; Backspace removes the last corner, Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::FieldImportDialog</name>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Polygons in the file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simplify the boundary within:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan the convex hull over dents &amp;up to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GPS records thousands of corners; corners closer than this to the line through their neighbours are dropped. 0 keeps every corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A boundary whose dents are no deeper than this is planned as its convex hull; a deeper dent is refused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corners, %2.</source>
        <translation>
            <numerusform>%1: %n corner, %2.</numerusform>
            <numerusform>%1: %n corners, %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing can be imported from this file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This feature cannot be imported:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read &amp;holes as obstacles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A polygon&apos;s holes (ponds, buildings) become the field&apos;s obstacles, which the machine keeps out of; unchecked, a polygon with holes is not imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Partfields in the file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read &amp;holes and obstacles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The boundary&apos;s holes (ponds, buildings) and the partfield&apos;s obstacles become the field&apos;s obstacles, which the machine keeps out of; unchecked, a boundary with holes is not imported and obstacles are not read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This partfield cannot be imported:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::FieldView</name>
    <message>
        <source>Field view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No field yet.
Open a field (.csv, .geojson) or a project (.furrow) with File ▸ Open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furrow: the field and the plan&apos;s path</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::GisFeatureModel</name>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Layer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, part %2 of %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::IsoxmlPartfieldModel</name>
    <message>
        <source>This partfield has no boundary (a polygon of type 1): it cannot be imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not stated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Partfield</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stated area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Holes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::Language</name>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::MainWindow</name>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a project (.furrow) or a field (.csv, .geojson)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Example</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the hexagonal field of Shieh (1993), Table 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit Furrow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole field (or double-click the field)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Furrow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Project or Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (see the details).</source>
        <translation>
            <numerusform>… and %n more (see the details).</numerusform>
            <numerusform>… and %n more (see the details).</numerusform>
        </translation>
    </message>
    <message>
        <source>Opened with Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” was opened, but:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Open File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” cannot be opened.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” cannot be opened:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current project was kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Furrow %1&lt;/h3&gt;&lt;p&gt;Tillage path planning for tractors: headlands, passes and turns.&lt;/p&gt;&lt;p&gt;Furrow builds on two papers:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;%2&lt;/li&gt;&lt;li&gt;%3&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Furrow is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Furrow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — Furrow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel: zoom around the cursor · drag: pan · double-click: whole field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;Path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw the planned path and the unworked areas on the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the plan&apos;s figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This project cannot be planned; the plan&apos;s figures say why.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a project with an empty field to draw, keeping the machine and the plan settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import Field…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace the field of this project by one from a CSV or GeoJSON file (undoable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the project to another file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop the unsaved changes and read the project&apos;s file again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop every change since the project was saved and read “%1” again?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo the edit last undone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Draw Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw a new field corner by corner (the current one is replaced when it is closed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>10 &amp;m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place corners on a %1 m grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place corners where clicked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language, units of area, snapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom in on the middle of the view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom out from the middle of the view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Snap to Grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the dock “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Charts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” has changes that are not saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furrow projects (*.furrow)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reverted to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import field “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project could not be saved to “%1”:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was lost: the project is still open, and the file as it was before.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass &amp;Numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number the working passes in the order they are driven</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving &amp;Direction Arrows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark each pass with the direction it is driven</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play&amp;back Bar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the bar that drives the tractor along the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan Fi&amp;gures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the least headland that fits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a %1 m headland</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The least headland in which every turn fits, as the planner found it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be written to “%1”:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furrow did not close properly. “%1” had changes that were not saved (last kept %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore them? Otherwise they are deleted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restored the unsaved changes of “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;Furrow projects (*.furrow);;%1;;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fields (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>;;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine &amp;Envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw the ground the whole machine, tractor and implement, sweeps along the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the least band that holds the machine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a %1 m band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The least width with which the whole machine stays inside the boundary, as the planner found it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outline the convex cells a field that is not convex or holds obstacles is planned on, with their driving order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;hexagon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;rectangle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the rectangular field of Shieh (1993), Table 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A &amp;parcel with a notch and a pond</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a field that is not convex and holds a pond: planned on convex cells joined by transits</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::PlaybackBar</name>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the plan (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time in the plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elapsed time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the tractor does</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan to play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause the plan (Space)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::PreferencesDialog</name>
    <message>
        <source>The language changes when Furrow is restarted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Area unit:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Snap corners to:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::PresetStore</name>
    <message>
        <source>Give the preset a name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is the name of a built-in preset; choose another name.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::ProjectDocument</name>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::ScenarioPanel</name>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters of the current setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenarios planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v of %m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s examples, planned on “%1”. Selecting a row loads its machine and settings onto your field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With the current method (%1) this changes nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid values: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A grid needs two different parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>More than %1 scenarios: use fewer values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These values do not fit the parameter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 × %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 on “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cancelled after %2 of %3 scenarios.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: scenarios planned: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not plannable: %1 (see the row&apos;s tooltip).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load scenario “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded “%1”. It was planned on “%2”; your field is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (not plannable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No scenarios yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export scenarios as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write “%1”: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported to “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::ScenarioTableModel</name>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
Not plannable: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
Warnings: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not plannable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Net path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Net time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Total time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Efficiency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::SetupPanel</name>
    <message>
        <source>Tractor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Implement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Presets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tractor length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change tractor length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tractor width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change tractor width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change turning radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gear-shift time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change gear-shift time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Implement width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change implement width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change pass spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Implement-to-tractor distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change implement-to-tractor distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mounted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trailed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change hitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kinematic length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change kinematic length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trailed units: the distance l_a from the tractor&apos;s rear axle to the implement&apos;s working point (Trendafilov 2018).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forward speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change forward speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reverse speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change reverse speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change turning speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed on turn curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same as turning speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change speed on turn curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed on turn straights</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same as forward speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change speed on turn straights</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continuous plowing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Return plowing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tillage method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change tillage method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change headland width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change band width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The least headland width in which every turn fits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loops all the way in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of zones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Strips of equal width parallel to the guiding edge, numbered from it (Shieh 1993).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change number of zones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field corner where the rotation starts and which edge guides the passes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change start node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Work the last strip with an overlapping pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change working of the last strip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gathering</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From the zone&apos;s centre outwards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Casting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From the outside towards the zone&apos;s centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequencing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From one side of the zone to the other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zone %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change method of zone %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L turn (leaves the corner unworked)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δ turn (with reversing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α turn (forward loop)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner turns (continuous)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change corner turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>▽ turn (with reversing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure-8 turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Oblong pear-shaped turn (trailed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shortened pear-shaped turn (trailed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eight-shaped turn (trailed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass-end turns (return)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change pass-end turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fastest turn that fits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn choice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change turn choice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Along the guiding edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At an angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic (fastest plan)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change driving direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counter-clockwise from the field&apos;s x axis (east).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply preset “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied preset “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name of the preset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A preset named “%1” exists. Replace it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved preset “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New name of the preset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A preset named “%1” exists already; choose another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renamed preset “%1” to “%2”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the preset “%1”?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deleted preset “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set-up time per unworked place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change set-up time per unworked place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coming back to one place the plan leaves unworked and setting up to work it: the automatic direction and headland add it for every such place to the time to work the unworked land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard: the whole machine stays inside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soft: passable (a farm road), turns may cross it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change field boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard: the tractor&apos;s and the implement&apos;s outlines never leave the field. Soft: only the path is kept inside; the machine may swing over the edge in turns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A strip along the boundary that the machine keeps clear of.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change boundary margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One for the whole field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One per cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change cell directions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fields that are not convex or hold obstacles are planned on convex cells: their passes all run in the plan&apos;s direction, or each cell&apos;s in the direction that plans it best. A convex field without obstacles is planned whole, and this changes nothing.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::StatisticsPanel</name>
    <message>
        <source>Figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m (%2 km)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners cut by L turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner tips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner slivers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Strip past the last pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre too tight for loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unexplained gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An L turn cuts the corner of the field (Shieh 1993 uses it only when asked for).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tip of a field corner that the outermost loop&apos;s corner turns do not reach.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The outer corner of a swath that the overshoot of an α or Δ turn does not reach.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inside the innermost loop the machine can turn in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A gap the planner did not mean to leave; please report it with this field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path and time (Shieh 1993)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Net working path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Net working time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning time (with gear shifts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Total time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field efficiency (net / total time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band of loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gear shifts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worked area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worked twice or more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unworked area</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n place(s))</source>
        <translation>
            <numerusform>%1 (%n place)</numerusform>
            <numerusform>%1 (%n places)</numerusform>
        </translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning… The figures below are of the previous plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This project cannot be planned: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The figures below are of the last plan that could be made.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass or turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes and turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan settings restrict the turns to this one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: the turning radius is at most half the pass spacing, so a U turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is wide enough for an Ω turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is too narrow for an Ω turn, so a reverse turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: there is room for the α turn&apos;s loop on both sides of the corner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: no room for the α turn&apos;s loop, so a Δ turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: the corners of the outermost loop use the sequence of Fig. 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fastest of the turns that fit (turn policy “fastest”).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rule&apos;s turn leaves the field here; this is the quickest turn that stays inside.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A corner under 3°: a plain curve; the sliver it leaves is reported as unworked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn %1: %2 at the end of pass %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn %1: %2 on loop %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond the last pass is left (see “Work the last strip with an overlapping pass” in the setup).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beside a trailed implement off the tractor&apos;s line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A trailed implement follows its hitch: after a turn it swings in behind the tractor for a few kinematic lengths, and on a curve it cuts inside, so it misses land beside its pass.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Working the unworked land afterwards</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The unworked area at the implement&apos;s width and the working speed, and %1 to come back and set up at each of the %n unworked place(s)</source>
        <translation>
            <numerusform>The unworked area at the implement&apos;s width and the working speed, and %1 to come back and set up at the one unworked place</numerusform>
            <numerusform>The unworked area at the implement&apos;s width and the working speed, and %1 to come back and set up at each of the %n unworked places</numerusform>
        </translation>
    </message>
    <message>
        <source>Total time with the unworked land</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the automatic direction and headland minimise: the total time and the time to work the unworked land afterwards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine past the boundary (hard)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine past the boundary (soft)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the implement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farthest out: %1 in %2, at (%3 m, %4 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest to the boundary: %1 in %2, %3 inside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A trailed implement runs its kinematic length behind the tractor: the turn drives on past the corner and back onto the next edge before it, far enough for the implement to work the corner, as far as the field allows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Within obstacles&apos; safety margins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells not planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Land within an obstacle&apos;s safety margin, which the whole machine keeps clear of.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A part (cell) of the field too small or too narrow for any plan of this machine.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cells planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field is not convex or holds obstacles: it is cut into convex cells along the driving direction, each planned on its own and joined to the next by a transit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transits between cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transit time (with gear shifts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inside the boundary %1, less the obstacles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Driven %1 of %2: %n pass(es) at %3°, %4, reached by a transit of %5</source>
        <translation>
            <numerusform>Driven %1 of %2: %n pass at %3°, %4, reached by a transit of %5</numerusform>
            <numerusform>Driven %1 of %2: %n passes at %3°, %4, reached by a transit of %5</numerusform>
        </translation>
    </message>
    <message>
        <source>Not planned (%1): too small or too narrow for any plan of this machine</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Furrow plans the tillage path of a tractor in a field.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A project (.furrow) or a field (.csv, .geojson) to open.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
