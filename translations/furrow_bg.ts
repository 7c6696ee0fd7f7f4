<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="bg_BG">
<context>
    <name>FieldPainter</name>
    <message>
        <source>Unnamed field</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Area %1 · %n corner(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n corner(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>guiding edge (corner 1 → 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ha (%2 m²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m²</source>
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
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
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
        <source>The field is not convex: the boundary turns the wrong way at corner %1. Only convex fields can be planned for now.</source>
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
        <source>Furrow does not know files of type “%1”; use .furrow, .csv or .geojson.</source>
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
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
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
    <message>
        <source>The polygon has holes; Furrow plans the outer boundary only, for now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; the first one was taken as the field.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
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
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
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
</context>
<context>
    <name>furrow::MainWindow</name>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json);;Furrow projects (*.furrow);;Fields (*.csv *.geojson *.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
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
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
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
</context>
<context>
    <name>furrow::ProjectDocument</name>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::cli</name>
    <message>
        <source>unknown preset “%1”; known presets: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--hitch expects one of %1, not “%2”</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>furrow::cli::Arguments</name>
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
