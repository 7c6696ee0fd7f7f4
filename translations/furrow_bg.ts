<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="bg_BG">
<context>
    <name>FieldPainter</name>
    <message>
        <source>Unnamed field</source>
        <translation>Нива без име</translation>
    </message>
    <message numerus="yes">
        <source>Area %1 · %n corner(s)</source>
        <translation>
            <numerusform>Площ %1 · %n ъгъл</numerusform>
            <numerusform>Площ %1 · %n ъгъла</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n corner(s)</source>
        <translation>
            <numerusform>%n ъгъл</numerusform>
            <numerusform>%n ъгъла</numerusform>
        </translation>
    </message>
    <message>
        <source>guiding edge (corner 1 → 2)</source>
        <translation>водеща страна (ъгъл 1 → 2)</translation>
    </message>
    <message>
        <source>%1 ha (%2 m²)</source>
        <translation>%1 ха (%2 м²)</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 м²</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 км</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>working path</source>
        <translation>работен път</translation>
    </message>
    <message>
        <source>turn</source>
        <translation>завой</translation>
    </message>
    <message>
        <source>reversing (dashed)</source>
        <translation>заден ход (прекъсната линия)</translation>
    </message>
    <message>
        <source>transit between parts</source>
        <translation>преход между частите</translation>
    </message>
    <message>
        <source>unworked</source>
        <translation>необработено</translation>
    </message>
</context>
<context>
    <name>FurrowCli</name>
    <message>
        <source>Usage: furrow-cli COMMAND [OPTIONS]

Plans the tillage path of a tractor in a field (Shieh 1993, Trendafilov 2018).

Commands:
  validate FILE...   check fields (.csv, .geojson) and projects (.furrow); prints every
                     problem and exits 2 if any file has an error
  turns              CSV of every headland turn over a range of headland angles
                     (furrow-cli turns --help)
  plan               plan the path over a field (furrow-cli plan --help)

Options:
  --help             show this help
  --version          show the version

Exit status: 0 success, 2 invalid input, 1 other failure.
</source>
        <translation type="unfinished"></translation>
    </message>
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
        <source>Usage: furrow-cli validate FILE...

Checks field files (.csv with x,y in metres; .geojson or .json in WGS 84 longitude/
latitude) and projects (.furrow). Every problem is printed to standard error as
FILE:LINE:COLUMN at JSON-PATH: error|warning: MESSAGE; a valid file gets a line
FILE: OK (field NAME, N corners, AREA ha) on standard output.

Options:
  --help   show this help

Exit status: 0 when every file is valid (warnings allowed), 2 when any file has an error.
</source>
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
        <source>Usage: furrow-cli plan [PROJECT.furrow] [OPTIONS]

Plans the tractor&apos;s path over a convex field: headland loops, passes and every
turn (Shieh 1993; trailed turns of Trendafilov 2018 at each pass end&apos;s own angle).
Without a project, the machine and plan come from --preset (default shieh1993).

  --field FILE               the field (.csv x,y in metres, or .geojson)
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
  --cover-remainder yes|no   work the strip Shieh&apos;s rule 7 leaves with one more pass
                             (default yes; the shieh1993 preset: no, as Table 1)
  --summary json             print the plan&apos;s figures as one JSON object
  --path-csv FILE            write the path: x_m,y_m,heading_deg,kind,gear,piece
  machine: --implement-width M, --kinematic-length M, --radius M, --spacing M,
    --curve-speed KMH, --straight-speed KMH, --reverse-speed KMH, --shift-time S,
    --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,
    --implement-offset M, --hitch mounted|trailed

Exit status: 0 planned, 2 invalid field, machine, option or file, or no plan possible.
</source>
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
        <source>furrow-cli: cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ProblemText</name>
    <message>
        <source>%1 km/h</source>
        <translation>%1 км/ч</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>tractor length</source>
        <translation>дължина на трактора</translation>
    </message>
    <message>
        <source>tractor width</source>
        <translation>ширина на трактора</translation>
    </message>
    <message>
        <source>forward (working) speed</source>
        <translation>работна скорост (напред)</translation>
    </message>
    <message>
        <source>reverse speed</source>
        <translation>скорост на заден ход</translation>
    </message>
    <message>
        <source>turning speed</source>
        <translation>скорост при завиване</translation>
    </message>
    <message>
        <source>gear-shift time</source>
        <translation>време за превключване на предавка</translation>
    </message>
    <message>
        <source>turning radius</source>
        <translation>радиус на завой</translation>
    </message>
    <message>
        <source>implement width</source>
        <translation>работна ширина</translation>
    </message>
    <message>
        <source>pass spacing</source>
        <translation>разстояние между ходовете</translation>
    </message>
    <message>
        <source>implement-to-tractor distance</source>
        <translation>разстояние от машината до трактора</translation>
    </message>
    <message>
        <source>kinematic length</source>
        <translation>кинематична дължина</translation>
    </message>
    <message>
        <source>speed on the curved parts of a turn</source>
        <translation>скорост по криволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>speed on the straight parts of a turn</source>
        <translation>скорост по праволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>headland width</source>
        <translation>ширина на ивицата за завиване</translation>
    </message>
    <message>
        <source>band width</source>
        <translation>ширина на лентата от обиколки</translation>
    </message>
    <message>
        <source>driving direction</source>
        <translation>посока на движение</translation>
    </message>
    <message>
        <source>start node</source>
        <translation>начален ъгъл</translation>
    </message>
    <message>
        <source>zones</source>
        <translation>зони</translation>
    </message>
    <message>
        <source>headland angle α</source>
        <translation>ъгъл α спрямо ивицата за завиване</translation>
    </message>
    <message numerus="yes">
        <source>The field boundary needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>Границата на нивата трябва да има поне 3 различни ъгъла; има %n.</numerusform>
            <numerusform>Границата на нивата трябва да има поне 3 различни ъгъла; има %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of the field has a coordinate that is not a number.</source>
        <translation>Ъгъл %1 на нивата има координата, която не е число.</translation>
    </message>
    <message>
        <source>Corner %1 of the field is the same point as corner %2; remove one of them.</source>
        <translation>Ъгъл %1 на нивата е същата точка като ъгъл %2; премахнете единия от тях.</translation>
    </message>
    <message>
        <source>The field boundary crosses itself: the edge from corner %1 meets the edge from corner %2.</source>
        <translation>Границата на нивата се пресича: страната от ъгъл %1 среща страната от ъгъл %2.</translation>
    </message>
    <message>
        <source>The field has no area to work (%1 m²): its corners lie on one line or too close together.</source>
        <translation>Нивата няма площ за обработка (%1 м²): ъглите ѝ лежат на една права или са твърде близо един до друг.</translation>
    </message>
    <message>
        <source>The field is not convex: the boundary turns the wrong way at corner %1. Only convex fields can be planned for now.</source>
        <translation>Нивата не е изпъкнала: границата завива в обратна посока при ъгъл %1. Засега могат да се планират само изпъкнали ниви.</translation>
    </message>
    <message>
        <source>The field is %1 km across, more than the %2 km a field can be; are the coordinates in metres?</source>
        <translation>Нивата е широка %1 км, повече от %2 км, колкото може да бъде една нива; в метри ли са координатите?</translation>
    </message>
    <message>
        <source>The %1 is not a number.</source>
        <translation>Параметърът „%1“ не е число.</translation>
    </message>
    <message>
        <source>The %1 must be greater than zero; it is %2.</source>
        <translation>Параметърът „%1“ трябва да е по-голям от нула; сега е %2.</translation>
    </message>
    <message>
        <source>The %1 cannot be negative; it is %2.</source>
        <translation>Параметърът „%1“ не може да е отрицателен; сега е %2.</translation>
    </message>
    <message>
        <source>The %1 of %2 is more than the largest sensible value, %3.</source>
        <translation>Стойността %2 на параметъра „%1“ е над най-голямата разумна стойност, %3.</translation>
    </message>
    <message>
        <source>The pass spacing (%1) is wider than the implement (%2): strips between the passes would stay unworked.</source>
        <translation>Разстоянието между ходовете (%1) е по-голямо от работната ширина (%2): между ходовете ще останат необработени ивици.</translation>
    </message>
    <message>
        <source>A trailed implement needs a kinematic length greater than zero.</source>
        <translation>Прикачната машина трябва да има кинематична дължина, по-голяма от нула.</translation>
    </message>
    <message>
        <source>The plan needs at least one zone.</source>
        <translation>Планът трябва да има поне една зона.</translation>
    </message>
    <message>
        <source>The start node must be 1 or more; it is %1.</source>
        <translation>Началният ъгъл трябва да е 1 или повече; сега е %1.</translation>
    </message>
    <message>
        <source>The start node is %1, but the field has only %2 corners.</source>
        <translation>Началният ъгъл е %1, но нивата има само %2 ъгъла.</translation>
    </message>
    <message>
        <source>The file cannot be read: %1.</source>
        <translation>Файлът не може да бъде прочетен: %1.</translation>
    </message>
    <message>
        <source>The file cannot be written: %1.</source>
        <translation>Файлът не може да бъде записан: %1.</translation>
    </message>
    <message>
        <source>The file is empty.</source>
        <translation>Файлът е празен.</translation>
    </message>
    <message>
        <source>The file is %1 MB, more than the %2 MB a field or project file can be.</source>
        <translation>Файлът е %1 МБ, повече от %2 МБ, колкото може да бъде файл на нива или проект.</translation>
    </message>
    <message>
        <source>Furrow does not know files of type “%1”; use .furrow, .csv or .geojson.</source>
        <translation>Furrow не познава файлове от вида „%1“; използвайте .furrow, .csv или .geojson.</translation>
    </message>
    <message>
        <source>This is not valid JSON: %1.</source>
        <translation>Това не е валиден JSON: %1.</translation>
    </message>
    <message>
        <source>Expected %1 here.</source>
        <translation>Тук се очаква %1.</translation>
    </message>
    <message>
        <source>The key “%1” is missing.</source>
        <translation>Ключът „%1“ липсва.</translation>
    </message>
    <message>
        <source>“%1” is not allowed here; use one of: %2.</source>
        <translation>„%1“ не е позволено тук; използвайте едно от: %2.</translation>
    </message>
    <message>
        <source>The file does not say which version of the Furrow format it uses (key “schema_version”).</source>
        <translation>Файлът не посочва коя версия на формата на Furrow използва (ключ „schema_version“).</translation>
    </message>
    <message>
        <source>The file uses version %1 of the Furrow format; this Furrow reads up to version %2. Open it with a newer Furrow.</source>
        <translation>Файлът използва версия %1 на формата на Furrow; тази версия на Furrow чете до версия %2. Отворете го с по-нова версия на Furrow.</translation>
    </message>
    <message>
        <source>“%1” is not a number; expected x and y in metres.</source>
        <translation>„%1“ не е число; очакват се x и y в метри.</translation>
    </message>
    <message numerus="yes">
        <source>Expected 2 values (x,y in metres); found %n.</source>
        <translation>
            <numerusform>Очакват се 2 стойности (x,y в метри); намерена е %n.</numerusform>
            <numerusform>Очакват се 2 стойности (x,y в метри); намерени са %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>The file holds no corners; expected lines of x,y in metres.</source>
        <translation>Файлът не съдържа ъгли; очакват се редове x,y в метри.</translation>
    </message>
    <message>
        <source>GeoJSON type “%1” cannot be a field; expected a Polygon, a Feature or a FeatureCollection.</source>
        <translation>GeoJSON типът „%1“ не може да бъде нива; очаква се Polygon, Feature или FeatureCollection.</translation>
    </message>
    <message>
        <source>Longitude %1, latitude %2 is not a place on Earth; expected WGS 84 degrees, longitude first.</source>
        <translation>Географска дължина %1 и ширина %2 не са място на Земята; очакват се градуси в WGS 84, първо дължината.</translation>
    </message>
    <message>
        <source>The polygon has holes; Furrow plans the outer boundary only, for now.</source>
        <translation>Многоъгълникът има дупки; засега Furrow планира само външната граница.</translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; the first one was taken as the field.</source>
        <translation>
            <numerusform>Файлът съдържа %n многоъгълник; първият е взет за нива.</numerusform>
            <numerusform>Файлът съдържа %n многоъгълника; първият е взет за нива.</numerusform>
        </translation>
    </message>
    <message>
        <source>The coordinates could not be projected to a local plane: %1.</source>
        <translation>Координатите не могат да бъдат проектирани в местна равнина: %1.</translation>
    </message>
    <message>
        <source>The key “%1” appears twice; keep one of them.</source>
        <translation>Ключът „%1“ се среща два пъти; оставете само единия.</translation>
    </message>
    <message>
        <source>The key “%1” is not known here and was ignored; check its spelling.</source>
        <translation>Ключът „%1“ не е познат тук и е пропуснат; проверете изписването му.</translation>
    </message>
    <message>
        <source>The number %1 is too large or too small to use.</source>
        <translation>Числото %1 е твърде голямо или твърде малко, за да се използва.</translation>
    </message>
    <message>
        <source>The file nests deeper than %1 levels; it is not a field or project file.</source>
        <translation>Влагането във файла е по-дълбоко от %1 равнища; това не е файл на нива или проект.</translation>
    </message>
    <message>
        <source>The file holds more than %1 values; it is too large to be a field or project file.</source>
        <translation>Файлът съдържа повече от %1 стойности; твърде голям е, за да бъде файл на нива или проект.</translation>
    </message>
    <message>
        <source>The file says it uses version %1 of the Furrow format, which does not exist; expected a whole number from 1.</source>
        <translation>Файлът посочва версия %1 на формата на Furrow, която не съществува; очаква се цяло число от 1 нагоре.</translation>
    </message>
    <message>
        <source>The field has %1 corners, more than the %2 Furrow can plan; simplify the boundary.</source>
        <translation>Нивата има %1 ъгъла, повече от %2, които Furrow може да планира; опростете границата.</translation>
    </message>
    <message numerus="yes">
        <source>Reading stopped after %n problems.</source>
        <translation>
            <numerusform>Четенето спря след %n проблем.</numerusform>
            <numerusform>Четенето спря след %n проблема.</numerusform>
        </translation>
    </message>
    <message>
        <source>The GeoJSON file holds no polygon; a field needs a Polygon or MultiPolygon.</source>
        <translation>GeoJSON файлът не съдържа многоъгълник; за нива е нужен Polygon или MultiPolygon.</translation>
    </message>
    <message>
        <source>Unknown problem.</source>
        <translation>Неизвестен проблем.</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 в %2</translation>
    </message>
    <message>
        <source>error</source>
        <translation>грешка</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>предупреждение</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>U turn</source>
        <translation>U-образен завой</translation>
    </message>
    <message>
        <source>reverse (▽) turn</source>
        <translation>завой със заден ход (▽)</translation>
    </message>
    <message>
        <source>figure-8 turn</source>
        <translation>завой във форма на осмица</translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation>Ω-образен завой</translation>
    </message>
    <message>
        <source>L turn</source>
        <translation>L-образен завой</translation>
    </message>
    <message>
        <source>Δ turn</source>
        <translation>Δ-образен завой</translation>
    </message>
    <message>
        <source>α turn</source>
        <translation>α-образен завой</translation>
    </message>
    <message>
        <source>outer-corner turn</source>
        <translation>завой при външен ъгъл</translation>
    </message>
    <message>
        <source>oblong pear-shaped turn</source>
        <translation>удължен крушовиден завой</translation>
    </message>
    <message>
        <source>shortened pear-shaped turn</source>
        <translation>скъсен крушовиден завой</translation>
    </message>
    <message>
        <source>eight-shaped turn</source>
        <translation>осморкообразен завой</translation>
    </message>
    <message>
        <source>“%1” turn</source>
        <translation>завой „%1“</translation>
    </message>
    <message>
        <source>exterior angle of the corner</source>
        <translation>външен ъгъл при върха</translation>
    </message>
    <message>
        <source>offset between the pass ends</source>
        <translation>отместване между краищата на ходовете</translation>
    </message>
    <message>
        <source>The %1 needs a pass spacing of at least %2; it is %3.</source>
        <translation>За %1 е нужно разстояние между ходовете поне %2; сега е %3.</translation>
    </message>
    <message>
        <source>The %1 works only with a pass spacing of at most %2; it is %3.</source>
        <translation>За %1 разстоянието между ходовете трябва да е най-много %2; сега е %3.</translation>
    </message>
    <message>
        <source>At a headland angle of %1 the %2 works only with a kinematic length of at most %3; it is %4.</source>
        <translation>При ъгъл %1 спрямо ивицата за завиване за %2 кинематичната дължина трябва да е най-много %3; сега е %4.</translation>
    </message>
    <message>
        <source>The %1 needs a turning radius of at least the kinematic length, %2; the radius is %3.</source>
        <translation>За %1 радиусът на завой трябва да е поне колкото кинематичната дължина, %2; радиусът е %3.</translation>
    </message>
    <message>
        <source>The %1 is not built by the %2 turn builder.</source>
        <translation>Построителят на завои „%2“ не построява %1.</translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and at most %3.</source>
        <translation>Параметърът „%1“ е %2; трябва да е повече от 0° и най-много %3.</translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and less than %3.</source>
        <translation>Параметърът „%1“ е %2; трябва да е повече от 0° и по-малко от %3.</translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes.</source>
        <translation>При „%1“ %2 от нивата не остава нищо за обработка с работни ходове.</translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); make the headland wider.</source>
        <translation>Никой завой не се побира в ивицата за завиване от %1 в края на ход %2 (опитани: %3); разширете ивицата.</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven at turn %2 inside the field; used %3 there.</source>
        <translation type="vanished">Избраният завой (%1) не може да се изпълни в нивата при завой %2; там е използван %3.</translation>
    </message>
    <message>
        <source>A move between two parts of the plan leaves the field by %1.</source>
        <translation type="vanished">Преходът между две части на плана излиза от нивата с %1.</translation>
    </message>
    <message>
        <source>No headland up to %1 fits every turn of this plan; choose the turns or the headland by hand.</source>
        <translation>Никоя ивица за завиване до %1 не побира всички завои на този план; изберете завоите или ивицата ръчно.</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven at some pass ends (it does not fit or the passes are too far apart for it); %2 is used there.</source>
        <translation>Избраният завой (%1) не може да се изпълни в някои краища на ходовете (не се побира или ходовете са твърде раздалечени за него); там се използва %2.</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven inside the field at a corner of loop %2; %3 is used there.</source>
        <translation>Избраният завой (%1) не може да се изпълни в нивата при ъгъл на обиколка %2; там се използва %3.</translation>
    </message>
    <message>
        <source>The machine cannot move between two parts of the plan without leaving the field (its turning radius is too large for the room there); try another start node, direction or headland.</source>
        <translation>Агрегатът не може да премине между две части на плана, без да излезе от нивата (радиусът на завой е твърде голям за мястото там); опитайте друг начален ъгъл, посока или ивица за завиване.</translation>
    </message>
    <message>
        <source>Loop %1 turns by %2 at one corner, too sharp for a turning radius of %3: no turn stays inside the field there.</source>
        <translation>Обиколка %1 завива с %2 при един ъгъл — твърде остро за радиус на завой %3: там никой завой не остава в нивата.</translation>
    </message>
    <message>
        <source>Internal planner error (%1, by %2); please report it with this field.</source>
        <translation>Вътрешна грешка на планировчика (%1, с %2); моля, съобщете за нея заедно с тази нива.</translation>
    </message>
</context>
<context>
    <name>furrow::FieldView</name>
    <message>
        <source>Field view</source>
        <translation>Изглед на нивата</translation>
    </message>
    <message>
        <source>No field yet.
Open a field (.csv, .geojson) or a project (.furrow) with File ▸ Open.</source>
        <translation>Все още няма нива.
Отворете нива (.csv, .geojson) или проект (.furrow) с Файл ▸ Отваряне.</translation>
    </message>
</context>
<context>
    <name>furrow::MainWindow</name>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json);;Furrow projects (*.furrow);;Fields (*.csv *.geojson *.json);;All files (*)</source>
        <translation>Проекти и ниви (*.furrow *.csv *.geojson *.json);;Проекти на Furrow (*.furrow);;Ниви (*.csv *.geojson *.json);;Всички файлове (*)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Отваряне…</translation>
    </message>
    <message>
        <source>Open a project (.furrow) or a field (.csv, .geojson)</source>
        <translation>Отваряне на проект (.furrow) или нива (.csv, .geojson)</translation>
    </message>
    <message>
        <source>Open &amp;Example</source>
        <translation>Отваряне на &amp;пример</translation>
    </message>
    <message>
        <source>Open the hexagonal field of Shieh (1993), Table 1</source>
        <translation>Отваряне на шестоъгълната нива от Shieh (1993), таблица 1</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Изход</translation>
    </message>
    <message>
        <source>Quit Furrow</source>
        <translation>Изход от Furrow</translation>
    </message>
    <message>
        <source>&amp;Fit Field</source>
        <translation>&amp;Цялата нива</translation>
    </message>
    <message>
        <source>Show the whole field (or double-click the field)</source>
        <translation>Показване на цялата нива (или двукратно щракване върху нивата)</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Увеличаване</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>&amp;Намаляване</translation>
    </message>
    <message>
        <source>&amp;About Furrow</source>
        <translation>&amp;Относно Furrow</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Относно &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Изглед</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Помощ</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 м, y %2 м</translation>
    </message>
    <message>
        <source>Open Project or Field</source>
        <translation>Отваряне на проект или нива</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Отворен е %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (see the details).</source>
        <translation>
            <numerusform>… и още %n (вижте подробностите).</numerusform>
            <numerusform>… и още %n (вижте подробностите).</numerusform>
        </translation>
    </message>
    <message>
        <source>Opened with Warnings</source>
        <translation>Отворено с предупреждения</translation>
    </message>
    <message>
        <source>“%1” was opened, but:</source>
        <translation>„%1“ е отворен, но:</translation>
    </message>
    <message>
        <source>Cannot Open File</source>
        <translation>Файлът не може да бъде отворен</translation>
    </message>
    <message>
        <source>“%1” cannot be opened.</source>
        <translation>„%1“ не може да бъде отворен.</translation>
    </message>
    <message>
        <source>“%1” cannot be opened:</source>
        <translation>„%1“ не може да бъде отворен:</translation>
    </message>
    <message>
        <source>The current project was kept.</source>
        <translation>Текущият проект е запазен.</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Furrow %1&lt;/h3&gt;&lt;p&gt;Tillage path planning for tractors: headlands, passes and turns.&lt;/p&gt;&lt;p&gt;Furrow builds on two papers:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;%2&lt;/li&gt;&lt;li&gt;%3&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Furrow is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Furrow %1&lt;/h3&gt;&lt;p&gt;Планиране на пътя на трактора при обработка на почвата: ивици за завиване, работни ходове и завои.&lt;/p&gt;&lt;p&gt;Furrow се основава на две статии:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;%2&lt;/li&gt;&lt;li&gt;%3&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Furrow е свободен софтуер: можете да го разпространявате и/или променяте при условията на GNU General Public License, публикуван от Free Software Foundation, версия 3 на лиценза или (по ваш избор) всяка по-нова версия (GPL-3.0-or-later). Програмата се предоставя БЕЗ НИКАКВИ ГАРАНЦИИ.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About Furrow</source>
        <translation>Относно Furrow</translation>
    </message>
    <message>
        <source>%1[*] — Furrow</source>
        <translation>%1[*] — Furrow</translation>
    </message>
    <message>
        <source>Wheel: zoom around the cursor · drag: pan · double-click: whole field</source>
        <translation>Колелце: мащабиране около курсора · влачене: преместване · двукратно щракване: цялата нива</translation>
    </message>
    <message>
        <source>Show &amp;Path</source>
        <translation>Показване на &amp;пътя</translation>
    </message>
    <message>
        <source>Draw the planned path and the unworked areas on the field</source>
        <translation>Показване на планирания път и необработените участъци върху нивата</translation>
    </message>
    <message>
        <source>Plan &amp;Figures</source>
        <translation>&amp;Показатели на плана</translation>
    </message>
    <message>
        <source>Show or hide the plan&apos;s figures</source>
        <translation>Показване или скриване на показателите на плана</translation>
    </message>
    <message>
        <source>Plan Figures</source>
        <translation>Показатели на плана</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Планиране…</translation>
    </message>
    <message>
        <source>This project cannot be planned; the plan&apos;s figures say why.</source>
        <translation>Този проект не може да се планира; причината е посочена в показателите на плана.</translation>
    </message>
</context>
<context>
    <name>furrow::ProjectDocument</name>
    <message>
        <source>Untitled</source>
        <translation>Без име</translation>
    </message>
</context>
<context>
    <name>furrow::StatisticsPanel</name>
    <message>
        <source>Figure</source>
        <translation>Показател</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Стойност</translation>
    </message>
    <message>
        <source>Plan figures</source>
        <translation>Показатели на плана</translation>
    </message>
    <message>
        <source>%1 m (%2 km)</source>
        <translation>%1 м (%2 км)</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 с)</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Corners cut by L turns</source>
        <translation>Ъгли, отрязани от L-образни завои</translation>
    </message>
    <message>
        <source>Corner tips</source>
        <translation>Върхове на ъглите</translation>
    </message>
    <message>
        <source>Corner slivers</source>
        <translation>Ивици при ъглите</translation>
    </message>
    <message>
        <source>Strip past the last pass</source>
        <translation>Ивица след последния ход</translation>
    </message>
    <message>
        <source>Centre too tight for loops</source>
        <translation>Център, твърде тесен за обиколки</translation>
    </message>
    <message>
        <source>Unexplained gaps</source>
        <translation>Необяснени пропуски</translation>
    </message>
    <message>
        <source>Other gaps</source>
        <translation>Други пропуски</translation>
    </message>
    <message>
        <source>An L turn cuts the corner of the field (Shieh 1993 uses it only when asked for).</source>
        <translation>L-образен завой отрязва ъгъла на нивата (Shieh 1993 го използва само при изрично искане).</translation>
    </message>
    <message>
        <source>The tip of a field corner that the outermost loop&apos;s corner turns do not reach.</source>
        <translation>Върхът на ъгъл на нивата, до който завоите на най-външната обиколка не достигат.</translation>
    </message>
    <message>
        <source>The outer corner of a swath that the overshoot of an α or Δ turn does not reach.</source>
        <translation>Външният ъгъл на обработена ивица, до който излизането напред при α- или Δ-образен завой не достига.</translation>
    </message>
    <message>
        <source>Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond the last pass is left (see “cover remainder” in the plan settings).</source>
        <translation>Правило 7 завършва ходовете до едно разстояние между ходовете преди най-далечния ъгъл; ивицата след последния ход остава (вижте „обработване на остатъка“ в настройките на плана).</translation>
    </message>
    <message>
        <source>Inside the innermost loop the machine can turn in.</source>
        <translation>Вътре в най-вътрешната обиколка, в която агрегатът може да завие.</translation>
    </message>
    <message>
        <source>A gap the planner did not mean to leave; please report it with this field.</source>
        <translation>Пропуск, който планировчикът не е трябвало да остави; моля, съобщете за него заедно с тази нива.</translation>
    </message>
    <message>
        <source>Path and time (Shieh 1993)</source>
        <translation>Път и време (Shieh 1993)</translation>
    </message>
    <message>
        <source>Net working path</source>
        <translation>Чист работен път</translation>
    </message>
    <message>
        <source>Net working time</source>
        <translation>Чисто работно време</translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation>Път при завиване</translation>
    </message>
    <message>
        <source>Turning time (with gear shifts)</source>
        <translation>Време за завиване (с превключванията)</translation>
    </message>
    <message>
        <source>Total time</source>
        <translation>Общо време</translation>
    </message>
    <message>
        <source>Field efficiency (net / total time)</source>
        <translation>Полева ефективност (чисто / общо време)</translation>
    </message>
    <message>
        <source>Driving</source>
        <translation>Движение</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>Ходове</translation>
    </message>
    <message>
        <source>Headland loops</source>
        <translation>Обиколки</translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation>Ширина на ивицата за завиване</translation>
    </message>
    <message>
        <source>Band of loops</source>
        <translation>Ивица на обиколките</translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation>Заден ход</translation>
    </message>
    <message>
        <source>Gear shifts</source>
        <translation>Превключвания</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>Завои</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Площ</translation>
    </message>
    <message>
        <source>Field area</source>
        <translation>Площ на нивата</translation>
    </message>
    <message>
        <source>Worked area</source>
        <translation>Обработена площ</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>Покритие</translation>
    </message>
    <message>
        <source>Worked twice or more</source>
        <translation>Обработено двукратно или повече</translation>
    </message>
    <message>
        <source>Unworked area</source>
        <translation>Необработена площ</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n place(s))</source>
        <translation>
            <numerusform>%1 (%n място)</numerusform>
            <numerusform>%1 (%n места)</numerusform>
        </translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Предупреждения</translation>
    </message>
    <message>
        <source>Planning… The figures below are of the previous plan.</source>
        <translation>Планиране… Показателите по-долу са на предишния план.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Планиране…</translation>
    </message>
    <message>
        <source>This project cannot be planned: %1</source>
        <translation>Този проект не може да се планира: %1</translation>
    </message>
    <message>
        <source>The figures below are of the last plan that could be made.</source>
        <translation>Показателите по-долу са на последния план, който можа да бъде съставен.</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>Все още няма план.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Furrow plans the tillage path of a tractor in a field.</source>
        <translation>Furrow планира пътя на трактора при обработка на нивата.</translation>
    </message>
    <message>
        <source>A project (.furrow) or a field (.csv, .geojson) to open.</source>
        <translation>Проект (.furrow) или нива (.csv, .geojson) за отваряне.</translation>
    </message>
</context>
</TS>
