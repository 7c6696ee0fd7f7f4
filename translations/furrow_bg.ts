<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="bg_BG">
<context>
    <name>CornerEdits</name>
    <message>
        <source>Insert corner %1</source>
        <translation>Вмъкване на ъгъл %1</translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation>Изтриване на ъгъл %1</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s)</source>
        <translation>
            <numerusform>Изтриване на %n ъгъл</numerusform>
            <numerusform>Изтриване на %n ъгъла</numerusform>
        </translation>
    </message>
    <message>
        <source>Start at corner %1</source>
        <translation>Начало от ъгъл %1</translation>
    </message>
</context>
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
    <message>
        <source>machine&apos;s swept envelope</source>
        <translation>габарит на агрегата по пътя</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Препятствие %1</translation>
    </message>
    <message>
        <source>obstacle (not worked)</source>
        <translation>препятствие (не се обработва)</translation>
    </message>
    <message>
        <source>obstacle&apos;s safety margin</source>
        <translation>предпазен отстъп на препятствието</translation>
    </message>
    <message numerus="yes">
        <source>%1 net, %n obstacle(s)</source>
        <translation>
            <numerusform>%1 нето, %n препятствие</numerusform>
            <numerusform>%1 нето, %n препятствия</numerusform>
        </translation>
    </message>
    <message>
        <source>convex cell (its number: the driving order)</source>
        <translation>изпъкнала клетка (номерът ѝ: редът на движение)</translation>
    </message>
</context>
<context>
    <name>FurrowCli</name>
    <message>
        <source>unknown command “%1”; try furrow-cli --help</source>
        <translation>непозната команда „%1“; опитайте furrow-cli --help</translation>
    </message>
    <message>
        <source>%1 takes no value</source>
        <translation>%1 не приема стойност</translation>
    </message>
    <message>
        <source>%1 needs a value</source>
        <translation>%1 изисква стойност</translation>
    </message>
    <message>
        <source>unknown option %1</source>
        <translation>непозната опция %1</translation>
    </message>
    <message>
        <source>%1 expects a number (with a decimal point), not “%2”</source>
        <translation>%1 очаква число (с десетична точка), а не „%2“</translation>
    </message>
    <message>
        <source>%1 expects a whole number, not “%2”</source>
        <translation>%1 очаква цяло число, а не „%2“</translation>
    </message>
    <message>
        <source>unknown preset “%1”; known presets: %2</source>
        <translation>непознат шаблон „%1“; известни шаблони: %2</translation>
    </message>
    <message>
        <source>--hitch expects one of %1, not “%2”</source>
        <translation>--hitch очаква едно от %1, а не „%2“</translation>
    </message>
    <message>
        <source>validate needs at least one file; try furrow-cli validate --help</source>
        <translation>validate изисква поне един файл; опитайте furrow-cli validate --help</translation>
    </message>
    <message>
        <source>without a name</source>
        <translation>без име</translation>
    </message>
    <message>
        <source>%1: OK (field %2, %3 corners, %4 ha)</source>
        <translation>%1: OK (нива %2, %3 ъгъла, %4 ха)</translation>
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
        <translation>Употреба: furrow-cli turns [ОПЦИИ] --alpha ОТ:ДО:СТЪПКА

Извежда CSV с по един ред за всеки ъгъл α спрямо ивицата за завиване и всеки завой
от библиотеката със завои: криволинейните и праволинейните участъци и участъците на
заден ход, дължината, превключванията на предавка, най-малката ширина на ивицата за
завиване, която завоят изисква, броя ходове k (най-малкото цяло число, за което
k·B ≥ този минимум), действителната ширина k·B и времето. Завой, който не може да
се построи за агрегата, има feasible=0 и празни стойности; причината се извежда в
stderr веднъж за всеки завой.

  --alpha ОТ:ДО:СТЪПКА  ъгли спрямо ивицата за завиване в градуси, напр. 20:90:10
                        (или един ъгъл, 60); всеки ъгъл трябва да е в [-90, 90] и
                        различен от 0. α е ъгълът между границата на ивицата за
                        завиване и ходовете (90 за правоъгълна нива); отрицателен
                        ъгъл α дава огледални завои.
  --preset ИМЕ          начален шаблон (shieh1993, trendafilov2018);
                        по подразбиране trendafilov2018
  --implement-width M   работна ширина B
  --kinematic-length M  кинематична дължина l_a на прикачен агрегат
  --radius M            радиус на завой R
  --spacing M           разстояние s между съседните ходове
  --curve-speed KMH     скорост по дъгите на завоя
  --straight-speed KMH  скорост по праволинейните участъци напред на завоя
  --reverse-speed KMH   скорост на заден ход
  --shift-time S        време за едно превключване между преден и заден ход
  също: --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,
        --implement-offset M, --hitch mounted|trailed
  --help                показване на тази помощ

Как всеки завой използва α:
  u, reverse, figure8, omega (завои в края на ходовете, Shieh 1993): двата хода
    стигат до граница, наклонена под ъгъл α, затова краищата им са на s/tan α
    един от друг; по-късото рамо се удължава с тази права (правило 5). При 90
    това са завоите при граница под прав ъгъл.
  l, delta, alpha, outer_corner (завои в ъглите, Shieh 1993): строят се при
    външния ъгъл φ = α при върха на обиколката; при 90 това са ъглите от 90° при
    Shieh.
  oblong_pear, shortened_pear, eight (прикачен агрегат, Trendafilov 2018): при α,
    в двете посоки (лява и дясна); при останалите завои двете посоки са огледални
    и посоката е &apos;any&apos;.

Колони: alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,
headland_min_m,passes,headland_m,time_s,feasible (дължини в м, време в с, локал C).

Код на изход: 0 успех, 2 невалидна опция или агрегат.
</translation>
    </message>
    <message>
        <source>--alpha expects FROM:TO:STEP in degrees (for example 20:90:10) or one angle, not “%1”</source>
        <translation>--alpha очаква ОТ:ДО:СТЪПКА в градуси (например 20:90:10) или един ъгъл, а не „%1“</translation>
    </message>
    <message>
        <source>--alpha: the step must be greater than 0; it is %1</source>
        <translation>--alpha: стъпката трябва да е по-голяма от 0; сега е %1</translation>
    </message>
    <message>
        <source>--alpha: FROM (%1) is greater than TO (%2)</source>
        <translation>--alpha: ОТ (%1) е по-голямо от ДО (%2)</translation>
    </message>
    <message>
        <source>--alpha: headland angles lie between -90 and 90 degrees; %1:%2 goes beyond</source>
        <translation>--alpha: ъглите спрямо ивицата за завиване са между -90 и 90 градуса; %1:%2 излиза извън тези граници</translation>
    </message>
    <message>
        <source>--alpha: %1 gives %2 angles; at most %3 are allowed</source>
        <translation>--alpha: %1 дава %2 ъгъла; позволени са най-много %3</translation>
    </message>
    <message>
        <source>--alpha: %1 includes 0, which is not a headland angle (the passes would run along the boundary); leave it out, e.g. -90:-10:10 and 10:90:10</source>
        <translation>--alpha: %1 включва 0, което не е ъгъл спрямо ивицата за завиване (ходовете биха вървели по границата); изключете го, например -90:-10:10 и 10:90:10</translation>
    </message>
    <message>
        <source>turns takes no file or other argument: “%1”; try furrow-cli turns --help</source>
        <translation>turns не приема файл или друг аргумент: „%1“; опитайте furrow-cli turns --help</translation>
    </message>
    <message>
        <source>turns needs --alpha FROM:TO:STEP (degrees); try furrow-cli turns --help</source>
        <translation>turns изисква --alpha ОТ:ДО:СТЪПКА (в градуси); опитайте furrow-cli turns --help</translation>
    </message>
    <message>
        <source>%1 %2 is not feasible (first at α = %3°): %4</source>
        <translation>завоят %1 %2 не може да се изпълни (за първи път при α = %3°): %4</translation>
    </message>
    <message>
        <source>%1 expects one of %2, not “%3”</source>
        <translation>%1 очаква едно от %2, а не „%3“</translation>
    </message>
    <message>
        <source>%1 expects metres or “auto”, not “%2”</source>
        <translation>%1 очаква метри или „auto“, а не „%2“</translation>
    </message>
    <message>
        <source>plan takes one project file; got %1 files</source>
        <translation>plan приема един файл на проект; подадени са %1 файла</translation>
    </message>
    <message>
        <source>plan needs a field: give a project file or --field FILE</source>
        <translation>plan изисква нива: подайте файл на проект или --field ФАЙЛ</translation>
    </message>
    <message>
        <source>--direction expects edge, auto or an angle in degrees, not “%1”</source>
        <translation>--direction очаква edge, auto или ъгъл в градуси, а не „%1“</translation>
    </message>
    <message>
        <source>--cover-remainder expects yes or no, not “%1”</source>
        <translation>--cover-remainder очаква yes или no, а не „%1“</translation>
    </message>
    <message>
        <source>--summary expects json, not “%1”</source>
        <translation>--summary очаква json, а не „%1“</translation>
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
        <translation>Употреба: furrow-cli КОМАНДА [ОПЦИИ]

Планира пътя на трактора при обработка на нива (Shieh 1993, Trendafilov 2018).

Команди:
  validate ФАЙЛ...   проверка на ниви (.csv .geojson .shp .gpkg .kml .gml .xml) и
                     проекти (.furrow); извежда всеки проблем и завършва с код 2,
                     ако някой файл съдържа грешка
  turns              CSV с всички завои в ивицата за завиване за диапазон от ъгли
                     спрямо ивицата (furrow-cli turns --help)
  plan               планиране на пътя в нива (furrow-cli plan --help)
  import ФАЙЛ        нива от ГИС файл (Shapefile, GeoPackage, KML, GML, GeoJSON)
                     като проект (furrow-cli import --help)
  batch ФАЙЛ...      планиране на много проекти или ниви наведнъж с един
                     обобщаващ CSV (furrow-cli batch --help)

Опции:
  --help             показване на тази помощ
  --version          показване на версията

Код на изход: 0 успех, 2 невалидни входни данни, 1 друга грешка.
</translation>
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
        <translation>Употреба: furrow-cli validate ФАЙЛ...

Проверява файлове на ниви (.csv с x,y в метри; .geojson или .json с географска
дължина/ширина в WGS 84; .shp, .gpkg, .kml, .gml с един полигон; ISOXML
TASKDATA.XML) и проекти (.furrow). Всеки проблем се извежда в стандартния изход
за грешки като
ФАЙЛ:РЕД:КОЛОНА в JSON-ПЪТ: грешка|предупреждение: СЪОБЩЕНИЕ; за валиден файл
в стандартния изход се извежда ред
ФАЙЛ: OK (нива ИМЕ, N ъгъла, ПЛОЩ ха).

Опции:
  --help   показване на тази помощ

Код на изход: 0, ако всички файлове са валидни (предупреждения са допустими),
2, ако някой файл съдържа грешка.
</translation>
    </message>
    <message>
        <source>--reference expects LONGITUDE,LATITUDE in degrees, not “%1”</source>
        <translation>--reference очаква ДЪЛЖИНА,ШИРИНА в градуси, а не „%1“</translation>
    </message>
    <message>
        <source>%1 expects a length of 0 m or more, not %2</source>
        <translation>%1 очаква дължина от 0 м или повече, а не %2</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>„%1“</translation>
    </message>
    <message>
        <source>no coordinate reference system</source>
        <translation>без координатна референтна система</translation>
    </message>
    <message numerus="yes">
        <source>layer “%1” (%2): %n polygons</source>
        <translation>
            <numerusform>слой „%1“ (%2): %n полигон</numerusform>
            <numerusform>слой „%1“ (%2): %n полигона</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation>%1 ха</translation>
    </message>
    <message>
        <source>area unknown</source>
        <translation>неизвестна площ</translation>
    </message>
    <message>
        <source>  feature %1: %2, %3, %4 corners, %5</source>
        <translation>  обект %1: %2, %3, %4 ъгъла, %5</translation>
    </message>
    <message>
        <source>(only the first %1 polygons are listed)</source>
        <translation>(изброени са само първите %1 полигона)</translation>
    </message>
    <message>
        <source>import needs one GIS file; try furrow-cli import --help</source>
        <translation>import изисква един ГИС файл; опитайте furrow-cli import --help</translation>
    </message>
    <message>
        <source>import needs the project to write: -o FIELD.furrow</source>
        <translation>import изисква проекта, който да се запише: -o НИВА.furrow</translation>
    </message>
    <message>
        <source>--feature counts from 1, not %1</source>
        <translation>--feature се брои от 1, а не от %1</translation>
    </message>
    <message>
        <source>%1, layer “%2”, feature %3 (%4)</source>
        <translation>%1, слой „%2“, обект %3 (%4)</translation>
    </message>
    <message>
        <source>furrow-cli: %1: not imported</source>
        <translation>furrow-cli: %1: не е внесено</translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3 (%4): %5 corners, %6 ha written to %7</source>
        <translation>%1: слой „%2“, обект %3 (%4): %5 ъгъла, %6 ха, записано в %7</translation>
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
        <translation>Употреба: furrow-cli batch ПРОЕКТ_ИЛИ_НИВА... --summary-csv ФАЙЛ [ОПЦИИ]

Планира всички подадени проекти (.furrow) или файлове на ниви (тези, които
validate отваря, планирани с агрегата и плана shieh1993), по няколко наведнъж, и
записва един обобщаващ CSV с по един ред за всеки входен файл в реда на
подаване: файлът (name), ключовете на plan --summary json, броят на завоите като
turns_&lt;име&gt; и последна колона problem с причината, поради която даден входен файл
не е планиран. Входен файл, който не може да бъде прочетен или планиран, не спира
останалите. Напредъкът се извежда в стандартния изход за грешки, след това всеки
намерен проблем.

  --summary-csv ФАЙЛ  обобщението (RFC 4180, CRLF, локал C); задължително
  --threads N         колко входни файла се планират едновременно (по
                      подразбиране: по един на процесор)
  --report-dir ПАПКА  записване там и на PDF отчета за всеки планиран входен файл
                      като ИМЕ.pdf по името на файла (ИМЕ-2.pdf за втори файл
                      със същото име); папката се създава, ако липсва (изисква
                      библиотеките за работния плот)
  --paper a4|letter   хартията на отчетите (по подразбиране a4)
  --help              показване на тази помощ

Код на изход: 0, ако всички входни файлове са планирани, 2, ако някой не е
(CSV файлът пак се записва) или ако CSV файлът или някой отчет не може да бъде
записан.
</translation>
    </message>
    <message>
        <source>the report %1 could not be written</source>
        <translation>отчетът %1 не можа да бъде записан</translation>
    </message>
    <message>
        <source>reports %1 / %2</source>
        <translation>отчети %1 / %2</translation>
    </message>
    <message>
        <source>batch needs at least one project or field file; try furrow-cli batch --help</source>
        <translation>batch изисква поне един файл на проект или нива; опитайте furrow-cli batch --help</translation>
    </message>
    <message>
        <source>batch needs --summary-csv FILE for its results</source>
        <translation>batch изисква --summary-csv ФАЙЛ за резултатите</translation>
    </message>
    <message>
        <source>--paper expects a4 or letter, not “%1”</source>
        <translation>--paper очаква a4 или letter, а не „%1“</translation>
    </message>
    <message>
        <source>--report-dir needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation>--report-dir изисква furrow-cli, компилиран с библиотеките за работния плот (FURROW_BUILD_GUI)</translation>
    </message>
    <message>
        <source>%1: error: the report folder cannot be made: %2</source>
        <translation>%1: грешка: папката за отчетите не може да бъде създадена: %2</translation>
    </message>
    <message>
        <source>--threads expects at least 1, not %1</source>
        <translation>--threads очаква поне 1, а не %1</translation>
    </message>
    <message>
        <source>planned %1 / %2</source>
        <translation>планирани %1 / %2</translation>
    </message>
    <message>
        <source>--report-pdf needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation>--report-pdf изисква furrow-cli, компилиран с библиотеките за работния плот (FURROW_BUILD_GUI)</translation>
    </message>
    <message>
        <source>--holes expects obstacles or refuse, not “%1”</source>
        <translation>--holes очаква obstacles или refuse, а не „%1“</translation>
    </message>
    <message>
        <source>--part counts from 1, not %1</source>
        <translation>--part брои от 1, не %1</translation>
    </message>
    <message>
        <source>furrow-cli: --partfield expects a position from 1 to %1 or a partfield&apos;s designator</source>
        <translation>furrow-cli: --partfield очаква място от 1 до %1 или обозначение на парцел</translation>
    </message>
    <message>
        <source>furrow-cli: choose the part to plan with --part N, from 1 to %1</source>
        <translation>furrow-cli: изберете частта за планиране с --part N, от 1 до %1</translation>
    </message>
    <message>
        <source>furrow-cli: --part expects a part from 1 to %1</source>
        <translation>furrow-cli: --part очаква част от 1 до %1</translation>
    </message>
    <message>
        <source>--partfield expects a position from 1 or a partfield&apos;s designator</source>
        <translation>--partfield очаква място от 1 или обозначение на парцел</translation>
    </message>
    <message>
        <source>--partfield counts from 1, not %1</source>
        <translation>--partfield брои от 1, не %1</translation>
    </message>
    <message>
        <source>%1 chooses within the --field file; give --field FILE</source>
        <translation>%1 избира във файла от --field; задайте --field ФАЙЛ</translation>
    </message>
    <message>
        <source>--part chooses a part of a multipolygon in a GeoJSON or GIS file; an ISOXML file&apos;s partfield is chosen with --partfield</source>
        <translation>--part избира част от мултиполигон в GeoJSON или ГИС файл; парцелът на ISOXML файл се избира с --partfield</translation>
    </message>
    <message>
        <source>--partfield chooses a partfield of an ISOXML file (.xml)</source>
        <translation>--partfield избира парцел от ISOXML файл (.xml)</translation>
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
        <translation>Употреба: furrow-cli import ФАЙЛ [ОПЦИИ] -o НИВА.furrow

Чете нива от векторен ГИС файл чрез GDAL/OGR: Shapefile (.shp), GeoPackage
(.gpkg), KML, GML или GeoJSON, в произволна координатна референтна система, и я
записва като проект с агрегата и плана по подразбиране (шаблона Shieh 1993). Слой,
който не посочва координатната си референтна система, не се приема. Граница,
записана с GPS, се опростява; когато вдлъбнатините ѝ са в рамките на допуска за
изпъкналост, се планира изпъкналата ѝ обвивка и се съобщава добавената площ;
по-дълбоките вдлъбнатини са част от самата нива и се запазват (нива, която не е
изпъкнала, се планира на изпъкнали клетки). Дупките в полигона стават
препятствия на нивата. Всяка част на мултиполигон е отделна нива: изберете я
с --part (без него мултиполигон от няколко части не се приема).

  --list                 извеждане на слоевете и обектите полигони в тях; нищо не
                         се записва
  --layer ИМЕ            слоят, който съдържа нивата
  --feature N            обектът в този слой, номериран от 1, както го показва
                         --list (по подразбиране: единственият полигон в слоя или
                         във файла)
  --part N               частта на обект мултиполигон, номерирана от 1, както я
                         показва --list
  --simplify M           опростяване на границата с допуск M метра (по
                         подразбиране 0.1; 0 запазва всички ъгли)
  --convex-tolerance M   планиране на изпъкналата обвивка при вдлъбнатини с
                         дълбочина до M метра (по подразбиране 0.5; 0 запазва
                         всички вдлъбнатини)
  --holes obstacles|refuse  дупките в полигона стават препятствия на нивата, които
                         планът заобикаля (по подразбиране), или обектът не се
                         приема
  -o, --output ФАЙЛ      проектът, който да се запише (записва се атомарно)
  --help                 показване на тази помощ

Код на изход: 0 успех, 2, когато файлът, обектът или някоя опция не се приемат.
</translation>
    </message>
    <message>
        <source>    part %1 of %2: %3 corners, %4</source>
        <translation>    част %1 от %2: %3 ъгъла, %4</translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3, part %4 of %5 (%6): %7 corners, %8 ha written to %9</source>
        <translation>%1: слой „%2“, обект %3, част %4 от %5 (%6): %7 ъгъла, %8 ха, записано в %9</translation>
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
        <translation>Употреба: furrow-cli plan [ПРОЕКТ.furrow] [ОПЦИИ]

Планира пътя на трактора в нива: обиколките в ивицата за завиване, ходовете и
всеки завой (Shieh 1993; завоите за прикачни агрегати от Trendafilov 2018 при
собствения ъгъл на всеки край на ход). Нива, която не е изпъкнала или съдържа
препятствия, се планира на изпъкнали клетки, свързани с преходи.
Без проект агрегатът и планът се вземат от --preset (по подразбиране shieh1993).

  --field ФАЙЛ               нивата: .csv (x,y в метри), .geojson, ГИС файл с един
                             полигон (.shp .gpkg .kml .gml; при няколко използвайте
                             furrow-cli import) или ISOXML TASKDATA.XML (първият
                             парцел в него или този, който посочва --partfield)
  --part N                   частта на мултиполигон във файла на нивата, от 1: всяка
                             част е отделна нива и се планира сама
  --partfield N|ИМЕ          парцелът от ISOXML за планиране: мястото му във файла,
                             от 1, или обозначението му
  --holes obstacles|refuse   дупките във файла на нивата стават нейни препятствия
                             (по подразбиране), или файлът не се приема
  --preset ИМЕ               shieh1993 или trendafilov2018: агрегатът и настройките
                             на плана
  --method continuous|return
  --headland M|auto          при return: ширината на ивицата за завиване; auto =
                             най-малкото k·B, в което се побира всеки избран завой;
                             при continuous: лентата от обиколки около централната
                             част, обработвана совалково (auto: само обиколки)
  --zones СПИСЪК             по един метод за всяка зона: gathering,casting,sequencing
  --start-node N             ъгълът, от който започва обикалянето (номериран от 1)
  --continuous-turns any|l|delta|alpha
  --return-turns any|u|reverse|figure8|omega|oblong_pear|shortened_pear|eight
  --policy paper|fastest     правилата на Shieh или най-бързият завой, който се побира
  --direction edge|auto|DEG  ходове по страната от ъгъл 1→2, най-бързата посока или
                             ъгъл
  --cell-directions field|per_cell
                             на нива, планирана на изпъкнали клетки (неизпъкнала или
                             с препятствия): ходовете на всяка клетка в посоката на
                             плана (по подразбиране) или във всяка клетка в посоката,
                             която я планира най-добре; без ефект върху изпъкнала нива
                             без препятствия (обобщение: cell_directions)
  --cover-remainder yes|no   обработване с още един ход на ивицата, която правило 7 на
                             Shieh оставя (по подразбиране yes; шаблонът shieh1993: no,
                             както в таблица 1)
  --boundary hard|soft       hard: при завоите целият агрегат, трактор и машина,
                             остава вътре (предупреждение посочва къде това е
                             невъзможно); soft (по подразбиране): проходим край
                             (полски път), вътре се запазва само пътят и завоите
                             може да го пресичат
  --boundary-margin M        ивицата покрай границата, в която агрегатът не
                             навлиза, в метри (по подразбиране 0) (обобщение:
                             boundary, boundary_margin_m и boundary_excursion_m –
                             колко агрегатът излиза извън нея)
  --summary json             извеждане на показателите на плана като един JSON обект
  --path-csv ФАЙЛ            записване на пътя: x_m,y_m,heading_deg,kind,gear,piece
  --summary-csv ФАЙЛ         записване на обобщението като CSV: колона с име,
                             ключовете на --summary json, броят на завоите като
                             turns_&lt;име&gt;
  --pass-csv ФАЙЛ            записване на по един ред за всеки ход: дължината му и
                             за всеки край ъгълът спрямо ивицата за завиване и
                             завоят с дължината, времето и причината; при клетки
                             и клетката на хода
  --cells-csv ФАЙЛ           записване на по един ред за всяка изпъкнала клетка на
                             нива, планирана на клетки: редът, методът, ивицата за
                             завиване, площта, ходовете, завоите, обиколките,
                             дължината, времето, преходът до нея и посоката ѝ
                             (нива, планирана цяла: само заглавният ред)
                             (CSV файлове: RFC 4180, CRLF, локал C)
  --report-pdf ФАЙЛ          записване на отчета за плана като PDF: карта, входни
                             данни, показатели, таблицата по ходове и диаграмите
                             (--paper a4|letter)
  --isoxml ПАПКА             записване на ПАПКА/TASKDATA.XML (ISO 11783-10 v4.3) за
                             терминала на трактора: граница, ивица за завиване и по
                             една линия за насочване за всеки ход
  --kml ФАЙЛ                 записване на границата, ивицата за завиване, ходовете,
                             завоите и пътя като оформени отметки за Google Earth
                             (за нива в местни метри е нужен --reference)
  --geojson ФАЙЛ             същото като GeoJSON FeatureCollection със свойства
                             (kind, pass, turn, length_m, time_s; в WGS 84 или в
                             собствените метри на нивата при местна координатна
                             система)
  --shapefile ПАПКА|ФАЙЛ.shp същото като по един Shapefile за всеки слой:
                             ПАПКА/boundary.shp, headland, passes, turns, path; или
                             ФАЙЛ_boundary.shp, ...
  --gpkg ФАЙЛ                същото като GeoPackage, по един слой за всеки вид
  --reference ДЪЛЖ,ШИР       къде на Земята се намира нива, начертана в местни метри:
                             градусите в WGS 84 на нейната точка (0,0), за експорт,
                             който изисква географска дължина и ширина (пренебрегва
                             се за нива с географска привръзка)
  агрегат: --implement-width M, --kinematic-length M, --radius M, --spacing M,
    --curve-speed KMH, --straight-speed KMH, --reverse-speed KMH, --shift-time S,
    --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,
    --implement-offset M, --hitch mounted|trailed,
    --setup-time S (връщане и подготовка на едно необработено място, по
    подразбиране 60)
  Автоматичният избор (--direction auto, автоматична ивица за завиване) свежда до
  минимум общото време плюс времето за последваща обработка на необработената
  площ: площта ѝ / (работна ширина x работна скорост) + времето за подготовка на
  всяко необработено място (обобщение: cleanup_time_s, objective_s).
  Автоматичната ивица за завиване сравнява най-малкото k x ширина, което става, и
  следващите две; --direction auto – всяка посока, която търсенето планира изцяло.

Код на изход: 0 при съставен план, 2 при невалидна нива, агрегат, опция или файл, при
изходен файл, който не може да бъде записан, или когато план не е възможен.
</translation>
    </message>
    <message>
        <source>furrow-cli: %1: the field is convex and has no obstacles, so it is planned whole, without cells: the file holds the header only</source>
        <translation>furrow-cli: %1: нивата е изпъкнала и няма препятствия, затова се планира цяла, без клетки: файлът съдържа само заглавния ред</translation>
    </message>
</context>
<context>
    <name>ObstacleEdits</name>
    <message>
        <source>Add obstacle %1</source>
        <translation>Добавяне на препятствие %1</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>Изтриване на %1</translation>
    </message>
    <message>
        <source>Insert corner %1 of %2</source>
        <translation>Вмъкване на ъгъл %1 на %2</translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation>Изтриване на ъгъл %1 на %2</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s) of %1</source>
        <translation>
            <numerusform>Изтриване на %n ъгъл на %1</numerusform>
            <numerusform>Изтриване на %n ъгъла на %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Safety margin of %1</source>
        <translation>Предпазен отстъп на %1</translation>
    </message>
    <message>
        <source>Rename %1</source>
        <translation>Преименуване на %1</translation>
    </message>
</context>
<context>
    <name>PathOverlay</name>
    <message>
        <source>Working: %1</source>
        <translation>Обработка: %1</translation>
    </message>
    <message>
        <source>Working: headland loop %1</source>
        <translation>Обработка: обиколка %1</translation>
    </message>
    <message>
        <source>Working</source>
        <translation>Обработка</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>Причина: %1</translation>
    </message>
    <message>
        <source>The whole turn: %1, %2 (with gear shifts)</source>
        <translation>Целият завой: %1, %2 (с превключванията)</translation>
    </message>
    <message>
        <source>Turning</source>
        <translation>Завиване</translation>
    </message>
    <message>
        <source>Transit between parts of the field</source>
        <translation>Преход между частите на нивата</translation>
    </message>
    <message>
        <source>arc of radius %1</source>
        <translation>дъга с радиус %1</translation>
    </message>
    <message>
        <source>straight</source>
        <translation>прав участък</translation>
    </message>
    <message>
        <source>reversing</source>
        <translation>заден ход</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>напред</translation>
    </message>
    <message>
        <source>This piece: %1, %2, %3 long, %4 to drive</source>
        <translation>Този участък: %1, %2, дължина %3, %4 за изминаване</translation>
    </message>
    <message>
        <source>Driven from %1 to %2 after the start</source>
        <translation>Изминава се от %1 до %2 след началото</translation>
    </message>
    <message>
        <source>No plan</source>
        <translation>Няма план</translation>
    </message>
    <message>
        <source>Shifting into reverse</source>
        <translation>Превключване на заден ход</translation>
    </message>
    <message>
        <source>Shifting into forward</source>
        <translation>Превключване на преден ход</translation>
    </message>
    <message>
        <source>Working %1</source>
        <translation>Обработка: %1</translation>
    </message>
    <message>
        <source>Working headland loop %1</source>
        <translation>Обработка на обиколка %1</translation>
    </message>
    <message>
        <source>Moving to the next part of the field</source>
        <translation>Преминаване към следващата част на нивата</translation>
    </message>
    <message>
        <source>%1, reversing</source>
        <translation>%1, заден ход</translation>
    </message>
    <message>
        <source>—</source>
        <comment>a cell not planned</comment>
        <translation>—</translation>
    </message>
    <message>
        <source>Cell not planned
%1</source>
        <translation>Клетката не е планирана
%1</translation>
    </message>
    <message>
        <source>Cell %1 of %2 in the driving order</source>
        <translation>Клетка %1 от %2 по реда на движение</translation>
    </message>
    <message>
        <source>Return plowing, headland %1</source>
        <translation>Совалкова обработка, ивица за завиване %1</translation>
    </message>
    <message>
        <source>Continuous plowing, band of loops %1</source>
        <translation>Кръгова обработка, лента от обиколки %1</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <comment>a cell&apos;s passes, turns and loops</comment>
        <translation>%1, %2, %3</translation>
    </message>
    <message numerus="yes">
        <source>%n pass(es)</source>
        <translation>
            <numerusform>%n ход</numerusform>
            <numerusform>%n хода</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n turn(s)</source>
        <translation>
            <numerusform>%n завой</numerusform>
            <numerusform>%n завоя</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n loop(s)</source>
        <translation>
            <numerusform>%n обиколка</numerusform>
            <numerusform>%n обиколки</numerusform>
        </translation>
    </message>
    <message>
        <source>Transit from cell %1 to cell %2 in the driving order</source>
        <translation>Преход от клетка %1 към клетка %2 по реда на движение</translation>
    </message>
    <message>
        <source>Moving to cell %1</source>
        <translation>Преминаване към клетка %1</translation>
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
    <message numerus="yes">
        <source>The file holds %n polygons; the first one was taken as the field.</source>
        <translation>
            <numerusform>Файлът съдържа %n полигон; първият е взет за нива.</numerusform>
            <numerusform>Файлът съдържа %n полигона; първият е взет за нива.</numerusform>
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
        <translation>GeoJSON файлът не съдържа полигон; за нива е нужен Polygon или MultiPolygon.</translation>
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
    <message>
        <source>At some pass ends no turn of the papers fits the %1 headland; the passes are joined by a plain move there. A wider headland (or “auto”) gives proper turns.</source>
        <translation>В някои краища на ходовете никой от завоите в статиите не се побира в ивицата за завиване от %1; там ходовете са свързани с обикновен преход. По-широка ивица за завиване (или автоматична ширина) дава пълноценни завои.</translation>
    </message>
    <message>
        <source>Internal planner error (%1); please report it with this field.</source>
        <translation>Вътрешна грешка на планировчика (%1); моля, съобщете за нея заедно с тази нива.</translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes; the least headland that fits is %3.</source>
        <translation>При „%1“ %2 от нивата не остава нищо за обработка с работни ходове; най-тясната ивица за завиване, която става, е %3.</translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); the least headland that fits is %4.</source>
        <translation>Никой завой не се побира в ивицата за завиване от %1 в края на ход %2 (опитани: %3); най-тясната ивица, в която се побира всеки завой, е %4.</translation>
    </message>
    <message>
        <source>Furrow does not know files of type “%1”; use .furrow, .csv, .geojson, a GIS file (.shp, .gpkg, .kml, .gml) or ISOXML (.xml).</source>
        <translation>Furrow не познава файлове от вида „%1“; използвайте .furrow, .csv, .geojson, ГИС файл (.shp, .gpkg, .kml, .gml) или ISOXML (.xml).</translation>
    </message>
    <message>
        <source>This is not valid XML: %1.</source>
        <translation>Това не е валиден XML: %1.</translation>
    </message>
    <message>
        <source>The XML file holds “%1”, not ISOXML task data (ISO11783_TaskData).</source>
        <translation>XML файлът съдържа „%1“, а не ISOXML данни за задачата (ISO11783_TaskData).</translation>
    </message>
    <message>
        <source>The ISOXML task data holds no partfield (PFD).</source>
        <translation>ISOXML данните за задачата не съдържат парцел (PFD).</translation>
    </message>
    <message numerus="yes">
        <source>No partfield is called “%1”; the file holds %n partfields.</source>
        <translation>
            <numerusform>Няма парцел с име „%1“; файлът съдържа %n парцел.</numerusform>
            <numerusform>Няма парцел с име „%1“; файлът съдържа %n парцела.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no partfield %1; the file holds %n partfields.</source>
        <translation>
            <numerusform>Няма парцел %1; файлът съдържа %n парцел.</numerusform>
            <numerusform>Няма парцел %1; файлът съдържа %n парцела.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n partfields; the first one, “%1”, was taken as the field.</source>
        <translation>
            <numerusform>Файлът съдържа %n парцел; първият, „%1“, е взет за нива.</numerusform>
            <numerusform>Файлът съдържа %n парцела; първият, „%1“, е взет за нива.</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield “%1” has no boundary (a PLN of type 1 with an outer line string).</source>
        <translation>Парцелът „%1“ няма граница (PLN от тип 1 с външна полилиния).</translation>
    </message>
    <message numerus="yes">
        <source>The partfield&apos;s boundary has %n separate parts; Furrow plans a field of one part only.</source>
        <translation>
            <numerusform>Границата на парцела има %n отделна част; Furrow планира само ниви от една част.</numerusform>
            <numerusform>Границата на парцела има %n отделни части; Furrow планира само ниви от една част.</numerusform>
        </translation>
    </message>
    <message>
        <source>The attribute %1 is missing.</source>
        <translation>Атрибутът %1 липсва.</translation>
    </message>
    <message>
        <source>The attribute %1 is “%2”, not a valid value; a point needs its latitude (C) and longitude (D) in degrees.</source>
        <translation>Атрибутът %1 е „%2“, което не е валидна стойност; точката трябва да има географска ширина (C) и дължина (D) в градуси.</translation>
    </message>
    <message>
        <source>%1 needs longitude and latitude, but this field is drawn in local metres; give a reference point (longitude, latitude) for its origin.</source>
        <translation>За %1 са нужни географска дължина и ширина, но тази нива е начертана в местни координати в метри; задайте отправна точка (географска дължина, ширина) за началото на координатите ѝ.</translation>
    </message>
    <message>
        <source>The file cannot be read as a GIS vector file (Shapefile, GeoPackage, KML, GML, GeoJSON): %1.</source>
        <translation>Файлът не може да бъде прочетен като векторен ГИС файл (Shapefile, GeoPackage, KML, GML, GeoJSON): %1.</translation>
    </message>
    <message>
        <source>The layer “%1” holds no polygon; a field needs one.</source>
        <translation>Слоят „%1“ не съдържа полигон; за нива е нужен полигон.</translation>
    </message>
    <message>
        <source>The file holds no polygon; a field needs one.</source>
        <translation>Файлът не съдържа полигон; за нива е нужен полигон.</translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” holds %n polygons; choose the feature to import.</source>
        <translation>
            <numerusform>Слоят „%1“ съдържа %n полигон; изберете обекта за внасяне.</numerusform>
            <numerusform>Слоят „%1“ съдържа %n полигона; изберете обекта за внасяне.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; choose the layer and feature to import.</source>
        <translation>
            <numerusform>Файлът съдържа %n полигон; изберете слоя и обекта за внасяне.</numerusform>
            <numerusform>Файлът съдържа %n полигона; изберете слоя и обекта за внасяне.</numerusform>
        </translation>
    </message>
    <message>
        <source>The file has no layer “%1”; its layers are: %2.</source>
        <translation>Във файла няма слой „%1“; слоевете в него са: %2.</translation>
    </message>
    <message numerus="yes">
        <source>The file has %n layers (%1); say which layer the feature is in.</source>
        <translation>
            <numerusform>Файлът има %n слой (%1); посочете в кой слой е обектът.</numerusform>
            <numerusform>Файлът има %n слоя (%1); посочете в кой слой е обектът.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” has no feature %2; it has %n features.</source>
        <translation>
            <numerusform>Слоят „%1“ няма обект %2; в него има %n обект.</numerusform>
            <numerusform>Слоят „%1“ няма обект %2; в него има %n обекта.</numerusform>
        </translation>
    </message>
    <message>
        <source>Feature %1 of the layer “%2” is a %3, not a polygon; a field needs a polygon.</source>
        <translation>Обект %1 от слоя „%2“ е %3, а не полигон; за нива е нужен полигон.</translation>
    </message>
    <message>
        <source>The layer “%1” does not say which coordinate reference system it is in (a Shapefile&apos;s .prj may be missing), so its size and place are unknown; give it one, or import the field as a CSV in metres.</source>
        <translation>Слоят „%1“ не посочва в каква координатна референтна система е (може би липсва файлът .prj на Shapefile), затова размерът и местоположението му са неизвестни; задайте му координатна система или внесете нивата като CSV в метри.</translation>
    </message>
    <message>
        <source>The boundary&apos;s %1 corners were simplified to %2 (within %3).</source>
        <translation>Границата е опростена от %1 до %2 ъгъла (с допуск %3).</translation>
    </message>
    <message>
        <source>The boundary has dents of up to %1; its convex hull is planned, which adds %2 m² to the %3 m² read.</source>
        <translation>Границата има вдлъбнатини до %1; планира се изпъкналата ѝ обвивка, което добавя %2 м² към прочетените %3 м².</translation>
    </message>
    <message>
        <source>set-up time per unworked place</source>
        <translation>време за подготовка на необработено място</translation>
    </message>
    <message>
        <source>boundary margin</source>
        <translation>отстъп от границата</translation>
    </message>
    <message>
        <source>boundary (hard or soft)</source>
        <translation>граница (твърда или мека)</translation>
    </message>
    <message>
        <source>the implement</source>
        <translation>машината</translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation>тракторът</translation>
    </message>
    <message>
        <source>in turn %1</source>
        <translation>в завой %1</translation>
    </message>
    <message>
        <source>on the path</source>
        <translation>по пътя</translation>
    </message>
    <message>
        <source>With a hard boundary and a margin of %1, no manoeuvre keeps %2 inside: it would come %3 too close to the boundary %4 at (%5, %6).</source>
        <translation>При твърда граница и отстъп от %1 никоя маневра не запазва %2 вътре: отстъпът би бил нарушен с %3 %4 при (%5, %6).</translation>
    </message>
    <message>
        <source>With a hard boundary, no manoeuvre keeps %1 inside: it would get %2 past the boundary %3 at (%4, %5).</source>
        <translation>При твърда граница никоя маневра не запазва %1 вътре: границата би била премината с %2 %3 при (%4, %5).</translation>
    </message>
    <message>
        <source>%1 The least band that keeps the machine inside is %2.</source>
        <translation>%1 Най-тясната лента от обиколки, при която агрегатът остава вътре, е %2.</translation>
    </message>
    <message>
        <source>%1 The least headland that keeps the machine inside is %2.</source>
        <translation>%1 Най-тясната ивица за завиване, при която агрегатът остава вътре, е %2.</translation>
    </message>
    <message>
        <source>%1 Widen the headland or the band, or make the boundary soft.</source>
        <translation>%1 Разширете ивицата за завиване или лентата от обиколки или направете границата мека.</translation>
    </message>
    <message>
        <source>keyhole turn</source>
        <translation>завой тип „ключалка“</translation>
    </message>
    <message numerus="yes">
        <source>Obstacle %1 needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>Препятствие %1 трябва да има поне 3 различни ъгъла; има %n.</numerusform>
            <numerusform>Препятствие %1 трябва да има поне 3 различни ъгъла; има %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 has a coordinate that is not a number.</source>
        <translation>Ъгъл %1 на препятствие %2 има координата, която не е число.</translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is the same point as the corner before it; remove one of them.</source>
        <translation>Ъгъл %1 на препятствие %2 е същата точка като предишния ъгъл; премахнете единия от тях.</translation>
    </message>
    <message>
        <source>Obstacle %1 crosses itself: the edge from its corner %2 meets the edge from its corner %3.</source>
        <translation>Препятствие %1 се пресича: страната от неговия ъгъл %2 среща страната от неговия ъгъл %3.</translation>
    </message>
    <message>
        <source>Obstacle %1 has no area (%2 m²): its corners lie on one line or too close together.</source>
        <translation>Препятствие %1 няма площ (%2 м²): ъглите му лежат на една права или са твърде близо един до друг.</translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is not inside the field; an obstacle must lie inside the boundary without touching it.</source>
        <translation>Ъгъл %1 на препятствие %2 не е в нивата; препятствието трябва да лежи вътре в границата, без да я докосва.</translation>
    </message>
    <message>
        <source>Obstacle %1 crosses or touches the field boundary; an obstacle must lie inside the boundary without touching it (an obstacle at the edge is a dent in the boundary).</source>
        <translation>Препятствие %1 пресича или докосва границата на нивата; препятствието трябва да лежи вътре в границата, без да я докосва (препятствие на края е вдлъбнатина в границата).</translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 are %3 apart, closer than their safety margins together (%4): the machine cannot pass between them. Join them into one obstacle or narrow the margins.</source>
        <translation>Препятствия %1 и %2 са на %3 едно от друго, по-близо от сбора на предпазните им отстъпи (%4): машината не може да мине между тях. Обединете ги в едно препятствие или намалете отстъпите.</translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 overlap or touch; join them into one obstacle.</source>
        <translation>Препятствия %1 и %2 се застъпват или докосват; обединете ги в едно препятствие.</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is not a number.</source>
        <translation>Предпазният отстъп на препятствие %1 не е число.</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 cannot be negative; it is %2.</source>
        <translation>Предпазният отстъп на препятствие %1 не може да е отрицателен; той е %2.</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is %2, more than the largest sensible margin, %3.</source>
        <translation>Предпазният отстъп на препятствие %1 е %2, повече от най-големия разумен отстъп, %3.</translation>
    </message>
    <message>
        <source>The field has %1 obstacles, more than the %2 a field can hold.</source>
        <translation>Нивата има %1 препятствия, повече от %2, които една нива може да съдържа.</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n obstacles, and Furrow cannot plan around obstacles yet: the field is not planned rather than planned through them.</source>
        <translation>
            <numerusform>Нивата има %n препятствие, а Furrow още не може да планира около препятствия: нивата не се планира, вместо да се планира през тях.</numerusform>
            <numerusform>Нивата има %n препятствия, а Furrow още не може да планира около препятствия: нивата не се планира, вместо да се планира през тях.</numerusform>
        </translation>
    </message>
    <message>
        <source>The field is not convex: the boundary turns the wrong way at corner %1. It is planned on convex cells joined by transits.</source>
        <translation>Нивата не е изпъкнала: при ъгъл %1 границата завива в обратна посока. Тя се планира на изпъкнали клетки, свързани с преходи.</translation>
    </message>
    <message>
        <source>The field is not convex: at corner %1 (x %2 m, y %3 m) the boundary dents %4 inside its convex hull, more than the %5 the hull may span. The boundary is kept as it is and planned on convex cells.</source>
        <translation>Нивата не е изпъкнала: при ъгъл %1 (x %2 м, y %3 м) границата е вдлъбната с %4 навътре от изпъкналата си обвивка – повече от %5, които обвивката може да покрие. Границата се запазва такава, каквато е, и се планира на изпъкнали клетки.</translation>
    </message>
    <message>
        <source>Cell %1 of the field (%2 m²) is too small or too narrow for any plan of this machine; it is left unworked.</source>
        <translation>Клетка %1 на нивата (%2 м²) е твърде малка или твърде тясна за какъвто и да е план с този агрегат; тя остава необработена.</translation>
    </message>
    <message numerus="yes">
        <source>The feature is a multipolygon of %n separate parts; a plan covers one part: choose the part (1 to %n) to read as the field.</source>
        <translation>
            <numerusform>Обектът е мултиполигон от %n отделна част; планът обхваща една част: изберете частта (от 1 до %n), която да се прочете като нива.</numerusform>
            <numerusform>Обектът е мултиполигон от %n отделни части; планът обхваща една част: изберете частта (от 1 до %n), която да се прочете като нива.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no part %1: the feature has %n parts.</source>
        <translation>
            <numerusform>Няма част %1: обектът има %n част.</numerusform>
            <numerusform>Няма част %1: обектът има %n части.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.</source>
        <translation>
            <numerusform>Полигонът има %n дупка, която не беше прочетена: прочетете дупките като препятствия, за да се планира около тях.</numerusform>
            <numerusform>Полигонът има %n дупки, които не бяха прочетени: прочетете дупките като препятствия, за да се планира около тях.</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield&apos;s boundary has a hole (a line string of type 2), which was not to be read: read holes and obstacles to plan around it as an obstacle.</source>
        <translation>Границата на парцела има дупка (линия от тип 2), която не беше прочетена: прочетете дупките и препятствията, за да се планира около нея като препятствие.</translation>
    </message>
</context>
<context>
    <name>ReportPainter</name>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>%1 km/h</source>
        <translation>%1 км/ч</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>any (Shieh&apos;s rules choose)</source>
        <translation>всеки подходящ (по правилата на Shieh)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no</source>
        <translation>не</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>Страница %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Страница %1 от %2</translation>
    </message>
    <message>
        <source>Unnamed field</source>
        <translation>Нива без име</translation>
    </message>
    <message>
        <source>Furrow plan report · %1</source>
        <translation>Отчет за плана на Furrow · %1</translation>
    </message>
    <message>
        <source>%1 · %2 %3</source>
        <translation>%1 · %2 %3</translation>
    </message>
    <message>
        <source>Field: %1 · Date: %2 · Furrow %3</source>
        <translation>Нива: %1 · Дата: %2 · Furrow %3</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>This is the last plan that could be made; the current inputs differ from it.</source>
        <translation>Това е последният план, който можа да бъде съставен; текущите входни данни се различават от него.</translation>
    </message>
    <message>
        <source>N</source>
        <comment>north</comment>
        <translation>С</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Входни данни</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Нива</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Geographic reference</source>
        <translation>Географска привръзка</translation>
    </message>
    <message>
        <source>origin at %1° E, %2° N (WGS 84)</source>
        <translation>начало на координатите при %1° и. д., %2° с. ш. (WGS 84)</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Агрегат</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(без име)</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>Агрегатиране</translation>
    </message>
    <message>
        <source>trailed</source>
        <translation>прикачна машина</translation>
    </message>
    <message>
        <source>mounted</source>
        <translation>навесна машина</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Начин на обработка</translation>
    </message>
    <message>
        <source>Zones</source>
        <translation>Зони</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Pass-end turns</source>
        <translation>Завои в края на ходовете</translation>
    </message>
    <message>
        <source>auto: %1</source>
        <translation>автоматично: %1</translation>
    </message>
    <message>
        <source>Corner turns</source>
        <translation>Завои в ъглите</translation>
    </message>
    <message>
        <source>auto: loops all the way in (%1)</source>
        <translation>автоматично: обиколки чак до средата (%1)</translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation>Избор на завой</translation>
    </message>
    <message>
        <source>along the guiding edge (corner 1 → 2)</source>
        <translation>по водещата страна (ъгъл 1 → 2)</translation>
    </message>
    <message>
        <source>the quickest</source>
        <translation>най-бързата</translation>
    </message>
    <message>
        <source>fixed</source>
        <translation>зададена</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Work the strip left by rule 7</source>
        <translation>Обработване на ивицата, оставена от правило 7</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Показатели</translation>
    </message>
    <message>
        <source>Turns and why they were chosen</source>
        <translation>Завои и причини за избора им</translation>
    </message>
    <message>
        <source>Turn</source>
        <translation>Завой</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Причина</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>Брой</translation>
    </message>
    <message>
        <source>This plan makes no turns.</source>
        <translation>Този план няма завои.</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Предупреждения</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>Ходове</translation>
    </message>
    <message>
        <source>This plan has no passes: its loops turn at the corners.</source>
        <translation>Този план няма ходове: обиколките му завиват при ъглите.</translation>
    </message>
    <message>
        <source>Start of the pass</source>
        <translation>Начало на хода</translation>
    </message>
    <message>
        <source>End of the pass</source>
        <translation>Край на хода</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>Ход</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Дължина</translation>
    </message>
    <message>
        <source>α</source>
        <translation>α</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Време</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>none</source>
        <translation>няма</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Диаграми</translation>
    </message>
    <message>
        <source>Scenario comparison</source>
        <translation>Сравнение на сценариите</translation>
    </message>
    <message>
        <source>There is no plan to report.</source>
        <translation>Няма план, за който да се състави отчет.</translation>
    </message>
    <message>
        <source>There is no plan to report: %1</source>
        <translation>Няма план, за който да се състави отчет: %1</translation>
    </message>
    <message>
        <source>Print Preview · %1</source>
        <translation>Преглед преди печат · %1</translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation>Граница на нивата</translation>
    </message>
    <message>
        <source>hard: the whole machine stays inside</source>
        <translation>твърда: целият агрегат остава вътре</translation>
    </message>
    <message>
        <source>soft: passable, turns may cross it</source>
        <translation>мека: проходима, завоите може да я пресичат</translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation>Отстъп от границата</translation>
    </message>
    <message>
        <source>Cells in driving order</source>
        <translation>Клетки по реда на движение</translation>
    </message>
    <message>
        <source>Transit to it</source>
        <translation>Преход до нея</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>Поредност</translation>
    </message>
    <message>
        <source>Cell</source>
        <translation>Клетка</translation>
    </message>
    <message>
        <source>Headland</source>
        <translation>Ивица за завиване</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Площ</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>Завои</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>не е планирана</translation>
    </message>
    <message>
        <source>All cells</source>
        <translation>Всички клетки</translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation>Посоки в клетките</translation>
    </message>
    <message>
        <source>one per cell</source>
        <translation>своя за всяка клетка</translation>
    </message>
    <message>
        <source>one for the whole field</source>
        <translation>една за цялата нива</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Посока</translation>
    </message>
</context>
<context>
    <name>ScenarioText</name>
    <message>
        <source>Headland width</source>
        <translation>Ширина на ивицата за завиване</translation>
    </message>
    <message>
        <source>Band width</source>
        <translation>Ширина на лентата от обиколки</translation>
    </message>
    <message>
        <source>Start node</source>
        <translation>Начален ъгъл</translation>
    </message>
    <message>
        <source>Zones</source>
        <translation>Зони</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Посока</translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation>Избор на завой</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Начин на обработка</translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation>Радиус на завой</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>авто</translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1), or “auto”.</source>
        <translation>Метри, разделени с „;“, диапазони като първо:последно:стъпка (%1) или „авто“.</translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1).</source>
        <translation>Метри, разделени с „;“, диапазони като първо:последно:стъпка (%1).</translation>
    </message>
    <message>
        <source>Corner numbers separated by “;”, or a range such as %1.</source>
        <translation>Номера на ъгли, разделени с „;“, или диапазон, например %1.</translation>
    </message>
    <message>
        <source>Degrees separated by “;”, ranges as first:last:step, “edge” (the guiding edge) or “auto”.</source>
        <translation>Градуси, разделени с „;“, диапазони като първо:последно:стъпка, „страна“ (водещата страна) или „авто“.</translation>
    </message>
    <message>
        <source>Zone plans separated by “;”, each a list of %1, %2 or %3 separated by “,”.</source>
        <translation>Планове на зоните, разделени с „;“; всеки е списък от %1, %2 или %3, разделени с „,“.</translation>
    </message>
    <message>
        <source>%1 and/or %2, separated by “;”.</source>
        <translation>%1 и/или %2, разделени с „;“.</translation>
    </message>
    <message>
        <source>gathering</source>
        <translation>всвал</translation>
    </message>
    <message>
        <source>casting</source>
        <translation>разсвал</translation>
    </message>
    <message>
        <source>sequencing</source>
        <translation>последователно</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>кръгов</translation>
    </message>
    <message>
        <source>return</source>
        <translation>совалков</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>по статията</translation>
    </message>
    <message>
        <source>fastest</source>
        <translation>най-бърз</translation>
    </message>
    <message>
        <source>Shieh 1993 Table 1</source>
        <translation>Shieh 1993, таблица 1</translation>
    </message>
    <message>
        <source>Shieh 1993 Table 2</source>
        <translation>Shieh 1993, таблица 2</translation>
    </message>
    <message>
        <source>guiding edge</source>
        <translation>водеща страна</translation>
    </message>
    <message>
        <source>node %1</source>
        <translation>ъгъл %1</translation>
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
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Example %1 (%2)</source>
        <translation>Пример %1 (%2)</translation>
    </message>
    <message>
        <source>Ex. %1: %2</source>
        <translation>Пр. %1: %2</translation>
    </message>
    <message>
        <source>Example</source>
        <translation>Пример</translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation>%1 [м]</translation>
    </message>
    <message>
        <source>%1 [°]</source>
        <translation>%1 [°]</translation>
    </message>
    <message>
        <source>edge</source>
        <translation>страна</translation>
    </message>
    <message>
        <source>“%1” is not a number or a range first:last:step.</source>
        <translation>„%1“ не е число или диапазон първо:последно:стъпка.</translation>
    </message>
    <message>
        <source>“%1” is not a number.</source>
        <translation>„%1“ не е число.</translation>
    </message>
    <message>
        <source>The range “%1” gives no numbers, or more than %2.</source>
        <translation>Диапазонът „%1“ не дава нито едно число или дава повече от %2.</translation>
    </message>
    <message>
        <source>“%1” is not a corner number.</source>
        <translation>„%1“ не е номер на ъгъл.</translation>
    </message>
    <message>
        <source>“%1” is not a zone method: use %2, %3 or %4.</source>
        <translation>„%1“ не е начин на обработка на зона: използвайте %2, %3 или %4.</translation>
    </message>
    <message>
        <source>“%1” is not a turn policy: use %2 or %3.</source>
        <translation>„%1“ не е начин на избор на завой: използвайте %2 или %3.</translation>
    </message>
    <message>
        <source>“%1” is not a method: use %2 or %3.</source>
        <translation>„%1“ не е начин на обработка: използвайте %2 или %3.</translation>
    </message>
    <message>
        <source>More than %1 values.</source>
        <translation>Повече от %1 стойности.</translation>
    </message>
    <message>
        <source>Type at least one value.</source>
        <translation>Въведете поне една стойност.</translation>
    </message>
</context>
<context>
    <name>furrow::ChartsPanel</name>
    <message>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>Save &amp;Chart…</source>
        <translation>Запазване на &amp;диаграмата…</translation>
    </message>
    <message>
        <source>Save the chart shown as a PNG image or an SVG drawing</source>
        <translation>Запазване на показаната диаграма като изображение PNG или рисунка SVG</translation>
    </message>
    <message>
        <source>Turn lengths</source>
        <translation>Дължини на завоите</translation>
    </message>
    <message>
        <source>Headland widths</source>
        <translation>Ширина на ивицата за завиване</translation>
    </message>
    <message>
        <source>Turn times</source>
        <translation>Време на завоите</translation>
    </message>
    <message>
        <source>Pass ends</source>
        <translation>Краища на ходовете</translation>
    </message>
    <message>
        <source>Time budget</source>
        <translation>Разпределение на времето</translation>
    </message>
    <message>
        <source>&amp;Turn:</source>
        <translation>&amp;Завой:</translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation>Завой:</translation>
    </message>
    <message>
        <source>Save Chart…</source>
        <translation>Запазване на диаграмата…</translation>
    </message>
    <message>
        <source>Save this chart as a PNG image or an SVG drawing</source>
        <translation>Запазване на тази диаграма като изображение PNG или рисунка SVG</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Време [с]</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>Ход</translation>
    </message>
    <message>
        <source>α [°]</source>
        <translation>α [°]</translation>
    </message>
    <message>
        <source>Headland width [m]</source>
        <translation>Ширина на ивицата за завиване [м]</translation>
    </message>
    <message>
        <source>Length [m]</source>
        <translation>Дължина [м]</translation>
    </message>
    <message>
        <source>%1, left</source>
        <translation>%1, ляв</translation>
    </message>
    <message>
        <source>%1, right</source>
        <translation>%1, десен</translation>
    </message>
    <message>
        <source>Work</source>
        <translation>Работа</translation>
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
        <source>Transits</source>
        <translation>Преходи</translation>
    </message>
    <message>
        <source>Pass %1: α = %2° (%3)</source>
        <translation>Ход %1: α = %2° (%3)</translation>
    </message>
    <message>
        <source>%1: %2 at α = %3°</source>
        <translation>%1: %2 при α = %3°</translation>
    </message>
    <message>
        <source>%1: none for this machine: %2</source>
        <translation>%1: невъзможен за този агрегат: %2</translation>
    </message>
    <message>
        <source>%1: none above α = %2°: %3</source>
        <translation>%1: невъзможен при α над %2°: %3</translation>
    </message>
    <message>
        <source>%1: none below α = %2°: %3</source>
        <translation>%1: невъзможен при α под %2°: %3</translation>
    </message>
    <message>
        <source>%1: none at α = %2°: %3</source>
        <translation>%1: невъзможен при α = %2°: %3</translation>
    </message>
    <message>
        <source>total length l_T</source>
        <translation>обща дължина l_T</translation>
    </message>
    <message>
        <source>curved part l_c</source>
        <translation>криволинейна част l_c</translation>
    </message>
    <message>
        <source>straight part l_s</source>
        <translation>праволинейна част l_s</translation>
    </message>
    <message>
        <source>Length of the %1</source>
        <translation>Дължина на %1</translation>
    </message>
    <message>
        <source>Dashed: Shieh&apos;s turns at the same machine, total length.</source>
        <translation>Прекъснати линии: завоите на Shieh при същия агрегат, обща дължина.</translation>
    </message>
    <message>
        <source>%1, E</source>
        <translation>%1, E</translation>
    </message>
    <message>
        <source>%1, k·B</source>
        <translation>%1, k·B</translation>
    </message>
    <message>
        <source>Headland width each turn needs</source>
        <translation>Ширина на ивицата за завиване, необходима за всеки завой</translation>
    </message>
    <message>
        <source>Solid: the least headland width E (Trendafilov 2018, Table 1). Dashed: that headland in whole passes, k·B (eq. 1), in the turn&apos;s colour.</source>
        <translation>Плътни линии: най-малката ширина на ивицата за завиване E (Trendafilov 2018, таблица 1). Прекъснати линии: същата ивица, закръглена до цял брой ходове, k·B (зависимост 1), в цвета на завоя.</translation>
    </message>
    <message>
        <source>Time of a turn</source>
        <translation>Време за извършване на завоя</translation>
    </message>
    <message>
        <source>Curved parts at %1 km/h, straight parts at %2 km/h. Dashed: Shieh&apos;s turns at the same machine.</source>
        <translation>Криволинейни участъци при %1 км/ч, праволинейни участъци при %2 км/ч. Прекъснати линии: завоите на Shieh при същия агрегат.</translation>
    </message>
    <message>
        <source>Of the last plan that could be made: the current inputs cannot be planned.</source>
        <translation>От последния план, който можа да бъде съставен: с текущите данни не може да се планира.</translation>
    </message>
    <message>
        <source>Headland angle α at every pass end</source>
        <translation>Ъгъл α спрямо ивицата за завиване във всеки край на ход</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>Все още няма план.</translation>
    </message>
    <message>
        <source>This plan has no pass ends: its loops turn at corners.</source>
        <translation>Този план няма краища на ходове: обиколките му завиват при ъглите.</translation>
    </message>
    <message>
        <source>α is positive when the boundary&apos;s corner is on the unit&apos;s right as it enters the headland (Trendafilov 2018, Fig. 1).</source>
        <translation>α е положителен, когато ъгълът на границата е от дясната страна на агрегата при влизането му в ивицата за завиване (Trendafilov 2018, фиг. 1).</translation>
    </message>
    <message>
        <source>Where the time goes</source>
        <translation>За какво се изразходва времето</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2, %3 of the total time</source>
        <translation>%1: %2, %3 от общото време</translation>
    </message>
    <message>
        <source>Total time %1. Turns are booked by the turn their pieces belong to; reversing and gear shifts are shown on their own, whichever manoeuvre they are part of.</source>
        <translation>Общо време %1. Всеки участък на завой се отчита към завоя, на който принадлежи; заденият ход и превключванията на предавки са показани отделно, независимо от коя маневра са част.</translation>
    </message>
    <message>
        <source>There is no such chart.</source>
        <translation>Няма такава диаграма.</translation>
    </message>
    <message>
        <source>the file cannot be written</source>
        <translation>файлът не може да бъде записан</translation>
    </message>
    <message>
        <source>Could not save the chart to %1: %2</source>
        <translation>Диаграмата не можа да бъде запазена в %1: %2</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>Изображение PNG (*.png)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>Рисунка SVG (*.svg)</translation>
    </message>
    <message>
        <source>chart</source>
        <translation>диаграма</translation>
    </message>
    <message>
        <source>Save Chart</source>
        <translation>Запазване на диаграмата</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>Запазено в %1.</translation>
    </message>
</context>
<context>
    <name>furrow::CornerTable</name>
    <message>
        <source>Add corner</source>
        <translation>Добавяне на ъгъл</translation>
    </message>
    <message>
        <source>Remove corner</source>
        <translation>Премахване на ъгъл</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Ъгли</translation>
    </message>
    <message>
        <source>Type coordinates in metres. Ctrl+V pastes x/y columns from a spreadsheet over the corners from the current row on; Delete removes the selected corners.</source>
        <translation>Въвеждайте координатите в метри. Ctrl+V поставя колони x/y от електронна таблица върху ъглите от текущия ред нататък; Delete премахва избраните ъгли.</translation>
    </message>
    <message>
        <source>Add a corner after the current one, halfway to the next</source>
        <translation>Добавяне на ъгъл след текущия, по средата до следващия</translation>
    </message>
    <message>
        <source>Remove the selected corners</source>
        <translation>Премахване на избраните ъгли</translation>
    </message>
    <message>
        <source>Line %1 is not a pair of numbers x and y: “%2”. Nothing was pasted.</source>
        <translation>Ред %1 не е двойка числа x и y: „%2“. Нищо не е поставено.</translation>
    </message>
    <message>
        <source>%1 corners are more than the %2 a field can have. Nothing was pasted.</source>
        <translation>%1 ъгъла са повече от %2, колкото може да има една нива. Нищо не е поставено.</translation>
    </message>
    <message>
        <source>The clipboard holds no x and y columns to paste.</source>
        <translation>В буфера няма колони x и y за поставяне.</translation>
    </message>
    <message numerus="yes">
        <source>Paste %n corner(s)</source>
        <translation>
            <numerusform>Поставяне на %n ъгъл</numerusform>
            <numerusform>Поставяне на %n ъгъла</numerusform>
        </translation>
    </message>
    <message>
        <source>Corners &amp;of:</source>
        <translation>Ъгли &amp;на:</translation>
    </message>
    <message>
        <source>Safety &amp;margin:</source>
        <translation>Предпазен &amp;отстъп:</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Име:</translation>
    </message>
    <message>
        <source>Add obstacle</source>
        <translation>Добавяне на препятствие</translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation>Изтриване на препятствие</translation>
    </message>
    <message>
        <source>The boundary&apos;s corners or an obstacle&apos;s</source>
        <translation>Ъглите на границата или на препятствие</translation>
    </message>
    <message>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source>How far the machine keeps from the obstacle</source>
        <translation>На какво разстояние агрегатът стои от препятствието</translation>
    </message>
    <message>
        <source>pond, pylon, tree…</source>
        <translation>езерце, стълб, дърво…</translation>
    </message>
    <message>
        <source>Add a square obstacle in the middle of the field; type its corners or drag them in obstacle mode</source>
        <translation>Добавяне на квадратно препятствие в средата на нивата; въведете ъглите му или ги преместете с влачене в режим на препятствия</translation>
    </message>
    <message>
        <source>Delete the obstacle shown</source>
        <translation>Изтриване на показаното препятствие</translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation>Граница</translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Delete obstacle removes the whole obstacle.</source>
        <translation>Препятствието запазва поне три ъгъла; „Изтриване на препятствие“ премахва цялото препятствие.</translation>
    </message>
</context>
<context>
    <name>furrow::CornerTableModel</name>
    <message>
        <source>Corner %1, x %2 m</source>
        <translation>Ъгъл %1, x %2 м</translation>
    </message>
    <message>
        <source>Corner %1, y %2 m</source>
        <translation>Ъгъл %1, y %2 м</translation>
    </message>
    <message>
        <source>“%1” is not a coordinate; type metres, such as %2.</source>
        <translation>„%1“ не е координата; въведете метри, например %2.</translation>
    </message>
    <message>
        <source>Edit corner %1</source>
        <translation>Редактиране на ъгъл %1</translation>
    </message>
    <message>
        <source>x [m]</source>
        <translation>x [м]</translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation>y [м]</translation>
    </message>
    <message>
        <source>Start node: the plan starts at this corner</source>
        <translation>Начален ъгъл: планът започва от този ъгъл</translation>
    </message>
    <message>
        <source>%1, corner %2, x %3 m</source>
        <translation>%1, ъгъл %2, x %3 м</translation>
    </message>
    <message>
        <source>%1, corner %2, y %3 m</source>
        <translation>%1, ъгъл %2, y %3 м</translation>
    </message>
    <message>
        <source>Edit corner %1 of %2</source>
        <translation>Редактиране на ъгъл %1 на %2</translation>
    </message>
</context>
<context>
    <name>furrow::DisplayUnits</name>
    <message>
        <source>square metres (m²)</source>
        <translation>квадратни метри (м²)</translation>
    </message>
    <message>
        <source>hectares (ha)</source>
        <translation>хектари (ха)</translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation>%1 ха</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 м²</translation>
    </message>
</context>
<context>
    <name>furrow::Exporter</name>
    <message>
        <source>View as &amp;PNG…</source>
        <translation>Изгледът като &amp;PNG…</translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a picture</source>
        <translation>Запазване на нивата и пътя както са показани, като изображение</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>Изображения PNG (*.png)</translation>
    </message>
    <message>
        <source>View as &amp;SVG…</source>
        <translation>Изгледът като &amp;SVG…</translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a vector drawing</source>
        <translation>Запазване на нивата и пътя както са показани, като векторна рисунка</translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation>Рисунки SVG (*.svg)</translation>
    </message>
    <message>
        <source>Plan &amp;Figures as CSV…</source>
        <translation>Показатели на &amp;плана като CSV…</translation>
    </message>
    <message>
        <source>Save the plan&apos;s figures as one CSV row, for a spreadsheet</source>
        <translation>Запазване на показателите на плана като един ред CSV за електронна таблица</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Файлове CSV (*.csv)</translation>
    </message>
    <message>
        <source>P&amp;asses and Turns as CSV…</source>
        <translation>&amp;Ходове и завои като CSV…</translation>
    </message>
    <message>
        <source>Save one row per pass: its length, and at each end α and the turn</source>
        <translation>Запазване на по един ред за всеки ход: дължината му, а за всеки край α и завоя</translation>
    </message>
    <message>
        <source>Pa&amp;th as CSV…</source>
        <translation>Пъ&amp;т като CSV…</translation>
    </message>
    <message>
        <source>Save the path sampled along its length: position, heading, kind and gear</source>
        <translation>Запазване на пътя в точки по цялата му дължина: положение, посока, вид на участъка и предавка</translation>
    </message>
    <message>
        <source>PDF &amp;Report…</source>
        <translation>&amp;Отчет в PDF…</translation>
    </message>
    <message>
        <source>Save the report: map, inputs, figures, every pass and turn, the charts</source>
        <translation>Запазване на отчета: карта, входни данни, показатели, всички ходове и завои, диаграмите</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>Документи PDF (*.pdf)</translation>
    </message>
    <message>
        <source>&amp;ISOXML Task Data…</source>
        <translation>&amp;ISOXML данни за задачата…</translation>
    </message>
    <message>
        <source>Save TASKDATA.XML (ISO 11783-10) with the boundary, headland and guidance lines, for the tractor&apos;s terminal</source>
        <translation>Запазване на TASKDATA.XML (ISO 11783-10) с границата, ивицата за завиване и линиите за насочване за терминала на трактора</translation>
    </message>
    <message>
        <source>&amp;KML for Google Earth…</source>
        <translation>&amp;KML за Google Earth…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as placemarks</source>
        <translation>Запазване на границата, ивицата за завиване, ходовете, завоите и пътя като отметки</translation>
    </message>
    <message>
        <source>KML files (*.kml)</source>
        <translation>Файлове KML (*.kml)</translation>
    </message>
    <message>
        <source>&amp;GeoJSON…</source>
        <translation>&amp;GeoJSON…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoJSON features</source>
        <translation>Запазване на границата, ивицата за завиване, ходовете, завоите и пътя като обекти на GeoJSON</translation>
    </message>
    <message>
        <source>GeoJSON files (*.geojson)</source>
        <translation>Файлове GeoJSON (*.geojson)</translation>
    </message>
    <message>
        <source>S&amp;hapefiles…</source>
        <translation>Файлове S&amp;hapefile…</translation>
    </message>
    <message>
        <source>Save one Shapefile per layer: boundary, headland, passes, turns, path</source>
        <translation>Запазване на по един Shapefile за всеки слой: граница, ивица за завиване, ходове, завои, път</translation>
    </message>
    <message>
        <source>Shapefiles (*.shp)</source>
        <translation>Файлове Shapefile (*.shp)</translation>
    </message>
    <message>
        <source>Geo&amp;Package…</source>
        <translation>GeoP&amp;ackage…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoPackage tables</source>
        <translation>Запазване на границата, ивицата за завиване, ходовете, завоите и пътя като таблици на GeoPackage</translation>
    </message>
    <message>
        <source>GeoPackage files (*.gpkg)</source>
        <translation>Файлове GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation>П&amp;ечат…</translation>
    </message>
    <message>
        <source>Print the report, after a preview of its pages</source>
        <translation>Печат на отчета след преглед на страниците му</translation>
    </message>
    <message>
        <source>There is no plan of the current project to print yet.</source>
        <translation>Все още няма план на текущия проект, който да се отпечата.</translation>
    </message>
    <message>
        <source>Place the Field on Earth</source>
        <translation>Географско положение на нивата</translation>
    </message>
    <message>
        <source>This field was drawn in local metres. KML and ISOXML need longitude and latitude: give the place of the field&apos;s origin (0, 0), in WGS 84 degrees.</source>
        <translation>Тази нива е начертана в местни координати в метри. За KML и ISOXML са нужни географска дължина и ширина: задайте мястото на началото на координатите на нивата (0, 0) в градуси в WGS 84.</translation>
    </message>
    <message>
        <source>&amp;Longitude (east +):</source>
        <translation>Географска &amp;дължина (изток +):</translation>
    </message>
    <message>
        <source>L&amp;atitude (north +):</source>
        <translation>Географска &amp;ширина (север +):</translation>
    </message>
    <message>
        <source>There is no plan of the current project to export yet.</source>
        <translation>Все още няма план на текущия проект, който да се изнесе.</translation>
    </message>
    <message>
        <source>the folder does not exist or cannot be written to</source>
        <translation>папката не съществува или в нея не може да се записва</translation>
    </message>
    <message>
        <source>Customer</source>
        <translation>Клиент</translation>
    </message>
    <message>
        <source>Farm</source>
        <translation>Стопанство</translation>
    </message>
    <message>
        <source>Writing “%1”…</source>
        <translation>Записване на „%1“…</translation>
    </message>
    <message>
        <source>Exporting</source>
        <translation>Изнасяне</translation>
    </message>
    <message>
        <source>&amp;Cells as CSV…</source>
        <translation>&amp;Клетки като CSV…</translation>
    </message>
    <message>
        <source>Save one row per convex cell: its order, area, passes, turns and time, the transit to it and its direction</source>
        <translation>Запазване на по един ред за всяка изпъкнала клетка: редът ѝ, площта, ходовете, завоите и времето, преходът до нея и посоката ѝ</translation>
    </message>
    <message>
        <source>No cells to save: a convex field without obstacles is planned whole, not on cells</source>
        <translation>Няма клетки за запазване: изпъкнала нива без препятствия се планира цяла, а не на клетки</translation>
    </message>
</context>
<context>
    <name>furrow::FieldEditing</name>
    <message>
        <source>Click to place the field&apos;s corners; Enter, a double click or a click on the first corner closes the field; Esc removes the last corner.</source>
        <translation>Щракнете, за да поставите ъглите на нивата; Enter, двукратно щракване или щракване върху първия ъгъл затваря нивата; Esc премахва последния ъгъл.</translation>
    </message>
    <message>
        <source>Drawing cancelled.</source>
        <translation>Чертаенето е отменено.</translation>
    </message>
    <message numerus="yes">
        <source>A field needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>Нивата трябва да има поне три ъгъла; досега е поставен %n.</numerusform>
            <numerusform>Нивата трябва да има поне три ъгъла; досега са поставени %n.</numerusform>
        </translation>
    </message>
    <message>
        <source>Draw field</source>
        <translation>Чертаене на нива</translation>
    </message>
    <message numerus="yes">
        <source>Field drawn with %n corner(s).</source>
        <translation>
            <numerusform>Нивата е начертана с %n ъгъл.</numerusform>
            <numerusform>Нивата е начертана с %n ъгъла.</numerusform>
        </translation>
    </message>
    <message>
        <source>Move corner %1</source>
        <translation>Преместване на ъгъл %1</translation>
    </message>
    <message>
        <source>Close field</source>
        <translation>Затваряне на нивата</translation>
    </message>
    <message>
        <source>Remove last corner</source>
        <translation>Премахване на последния ъгъл</translation>
    </message>
    <message>
        <source>Cancel drawing</source>
        <translation>Отказ от чертаенето</translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation>Изтриване на ъгъл %1</translation>
    </message>
    <message>
        <source>Set corner %1 as start node</source>
        <translation>Задаване на ъгъл %1 като начален</translation>
    </message>
    <message>
        <source>Insert corner here</source>
        <translation>Вмъкване на ъгъл тук</translation>
    </message>
    <message>
        <source>Draw a new field</source>
        <translation>Чертаене на нова нива</translation>
    </message>
    <message>
        <source>Drawing a field: click to place corners; Enter, a double click or a click on the first corner closes it; Esc removes the last corner.</source>
        <translation>Чертаене на нива: щракнете, за да поставите ъгли; Enter, двукратно щракване или щракване върху първия ъгъл я затваря; Esc премахва последния ъгъл.</translation>
    </message>
    <message>
        <source>Grid lines every %1.</source>
        <translation>Линии на мрежата през %1.</translation>
    </message>
    <message>
        <source>Corners snap to a %1 grid.</source>
        <translation>Ъглите се прилепват към мрежа през %1.</translation>
    </message>
    <message>
        <source>&amp;Obstacles</source>
        <translation>П&amp;репятствия</translation>
    </message>
    <message>
        <source>Edit the field&apos;s obstacles (ponds, pylons, trees) instead of its boundary</source>
        <translation>Редактиране на препятствията в нивата (езерца, стълбове, дървета) вместо на границата ѝ</translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners, drag an obstacle&apos;s corner, double-click its edge to insert one</source>
        <translation>Режим на препятствия: щракнете, за да поставите ъглите на ново препятствие, влачете ъгъл на препятствие, щракнете двукратно върху страна, за да вмъкнете ъгъл</translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it, Esc cancels. Drag an obstacle&apos;s corner to move it, double-click its edge to insert one; Delete removes the selected corner or obstacle.</source>
        <translation>Режим на препятствия: щракнете, за да поставите ъглите на ново препятствие; Enter, двукратно щракване или щракване върху първия му ъгъл го затваря, Esc отменя. Влачете ъгъл на препятствие, за да го преместите, щракнете двукратно върху страна, за да вмъкнете ъгъл; Delete премахва избрания ъгъл или препятствие.</translation>
    </message>
    <message>
        <source>Obstacle mode off: the boundary&apos;s corners can be edited.</source>
        <translation>Режимът на препятствия е изключен: могат да се редактират ъглите на границата.</translation>
    </message>
    <message numerus="yes">
        <source>An obstacle needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>Препятствието трябва да има поне три ъгъла; досега е поставен %n.</numerusform>
            <numerusform>Препятствието трябва да има поне три ъгъла; досега са поставени %n.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Obstacle added with %n corner(s).</source>
        <translation>
            <numerusform>Добавено е препятствие с %n ъгъл.</numerusform>
            <numerusform>Добавено е препятствие с %n ъгъла.</numerusform>
        </translation>
    </message>
    <message>
        <source>New obstacle cancelled.</source>
        <translation>Новото препятствие е отменено.</translation>
    </message>
    <message>
        <source>Move corner %1 of %2</source>
        <translation>Преместване на ъгъл %1 на %2</translation>
    </message>
    <message>
        <source>Click to place the obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it; Esc cancels it.</source>
        <translation>Щракнете, за да поставите ъглите на препятствието; Enter, двукратно щракване или щракване върху първия му ъгъл го затваря; Esc го отменя.</translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Shift+Delete deletes the whole obstacle.</source>
        <translation>Препятствието запазва поне три ъгъла; Shift+Delete изтрива цялото препятствие.</translation>
    </message>
    <message>
        <source>Safety Margin</source>
        <translation>Предпазен отстъп</translation>
    </message>
    <message>
        <source>Safety margin of %1 [m]:</source>
        <translation>Предпазен отстъп на %1 [м]:</translation>
    </message>
    <message>
        <source>Rename Obstacle</source>
        <translation>Преименуване на препятствие</translation>
    </message>
    <message>
        <source>Name of %1:</source>
        <translation>Име на %1:</translation>
    </message>
    <message>
        <source>Close obstacle</source>
        <translation>Затваряне на препятствието</translation>
    </message>
    <message>
        <source>Cancel obstacle</source>
        <translation>Отказ от препятствието</translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation>Изтриване на ъгъл %1 на %2</translation>
    </message>
    <message>
        <source>Safety margin of %1…</source>
        <translation>Предпазен отстъп на %1…</translation>
    </message>
    <message>
        <source>Rename %1…</source>
        <translation>Преименуване на %1…</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>Изтриване на %1</translation>
    </message>
    <message>
        <source>Leave obstacle mode</source>
        <translation>Изход от режима на препятствия</translation>
    </message>
    <message>
        <source>Placing an obstacle: click to place its corners; Enter, a double click or a click on its first corner closes it; Backspace removes the last corner, Esc cancels.</source>
        <translation>Поставяне на препятствие: щракнете, за да поставите ъглите му; Enter, двукратно щракване или щракване върху първия му ъгъл го затваря; Backspace премахва последния ъгъл, Esc отменя.</translation>
    </message>
</context>
<context>
    <name>furrow::FieldImportDialog</name>
    <message>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source>&amp;Polygons in the file:</source>
        <translation>&amp;Полигони във файла:</translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation>Внасяне на нива</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>Файл: %1</translation>
    </message>
    <message>
        <source>Import result</source>
        <translation>Резултат от внасянето</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>&amp;Внасяне</translation>
    </message>
    <message>
        <source>&amp;Simplify the boundary within:</source>
        <translation>&amp;Опростяване на границата с допуск:</translation>
    </message>
    <message>
        <source>Plan the convex hull over dents &amp;up to:</source>
        <translation>Изпъкнала обвивка при вдлъбнатини &amp;до:</translation>
    </message>
    <message>
        <source>GPS records thousands of corners; corners closer than this to the line through their neighbours are dropped. 0 keeps every corner.</source>
        <translation>GPS записва хиляди ъгли; ъглите, които са по-близо от това разстояние до правата през съседните им ъгли, се премахват. При 0 се запазват всички ъгли.</translation>
    </message>
    <message>
        <source>A boundary whose dents are no deeper than this is planned as its convex hull; a deeper dent is refused.</source>
        <translation>Граница, чиито вдлъбнатини не са по-дълбоки от това, се планира като изпъкналата си обвивка; по-дълбока вдлъбнатина не се приема.</translation>
    </message>
    <message>
        <source>The field</source>
        <translation>Нивата</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>„%1“</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corners, %2.</source>
        <translation>
            <numerusform>%1: %n ъгъл, %2.</numerusform>
            <numerusform>%1: %n ъгъла, %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing can be imported from this file:</source>
        <translation>От този файл не може да се внесе нищо:</translation>
    </message>
    <message>
        <source>This feature cannot be imported:</source>
        <translation>Този обект не може да бъде внесен:</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Грешка: %1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Предупреждение: %1</translation>
    </message>
    <message>
        <source>Read &amp;holes as obstacles</source>
        <translation>&amp;Четене на дупките като препятствия</translation>
    </message>
    <message>
        <source>A polygon&apos;s holes (ponds, buildings) become the field&apos;s obstacles, which the machine keeps out of; unchecked, a polygon with holes is not imported.</source>
        <translation>Дупките в полигона (езерца, сгради) стават препятствия на нивата, в които агрегатът не навлиза; ако не е отметнато, полигон с дупки не се внася.</translation>
    </message>
    <message>
        <source>&amp;Partfields in the file:</source>
        <translation>&amp;Парцели във файла:</translation>
    </message>
    <message>
        <source>Read &amp;holes and obstacles</source>
        <translation>Четене на &amp;дупки и препятствия</translation>
    </message>
    <message>
        <source>The boundary&apos;s holes (ponds, buildings) and the partfield&apos;s obstacles become the field&apos;s obstacles, which the machine keeps out of; unchecked, a boundary with holes is not imported and obstacles are not read.</source>
        <translation>Дупките в границата (езера, сгради) и препятствията на парцела стават препятствия на нивата, които машината заобикаля; без отметка граница с дупки не се внася, а препятствията не се четат.</translation>
    </message>
    <message>
        <source>This partfield cannot be imported:</source>
        <translation>Този парцел не може да бъде внесен:</translation>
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
    <message>
        <source>Field</source>
        <translation>Нива</translation>
    </message>
    <message>
        <source>Furrow: the field and the plan&apos;s path</source>
        <translation>Furrow: нивата и пътят по плана</translation>
    </message>
</context>
<context>
    <name>furrow::GisFeatureModel</name>
    <message>
        <source>unknown</source>
        <translation>неизвестна</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>Слой</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>Обект</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Име</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Ъгли</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Площ</translation>
    </message>
    <message>
        <source>%1, part %2 of %3</source>
        <translation>%1, част %2 от %3</translation>
    </message>
</context>
<context>
    <name>furrow::IsoxmlPartfieldModel</name>
    <message>
        <source>This partfield has no boundary (a polygon of type 1): it cannot be imported.</source>
        <translation>Този парцел няма граница (полигон от тип 1): не може да бъде внесен.</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>не е посочена</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>none</source>
        <translation>няма</translation>
    </message>
    <message>
        <source>Partfield</source>
        <translation>Парцел</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Идентификатор</translation>
    </message>
    <message>
        <source>Stated area</source>
        <translation>Посочена площ</translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation>Граница</translation>
    </message>
    <message>
        <source>Holes</source>
        <translation>Дупки</translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation>Препятствия</translation>
    </message>
</context>
<context>
    <name>furrow::Language</name>
    <message>
        <source>System language</source>
        <translation>Системен език</translation>
    </message>
</context>
<context>
    <name>furrow::MainWindow</name>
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
    <message>
        <source>&amp;New</source>
        <translation>&amp;Нов</translation>
    </message>
    <message>
        <source>Start a project with an empty field to draw, keeping the machine and the plan settings</source>
        <translation>Започване на проект с празна нива за начертаване, като машината и настройките на плана се запазват</translation>
    </message>
    <message>
        <source>&amp;Import Field…</source>
        <translation>Вн&amp;асяне на нива…</translation>
    </message>
    <message>
        <source>Replace the field of this project by one from a CSV or GeoJSON file (undoable)</source>
        <translation>Замяна на нивата в проекта с нива от файл CSV или GeoJSON (може да се отмени)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Запазване</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Запазване на проекта</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Запазване &amp;като…</translation>
    </message>
    <message>
        <source>Save the project to another file</source>
        <translation>Запазване на проекта в друг файл</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>&amp;Възстановяване</translation>
    </message>
    <message>
        <source>Drop the unsaved changes and read the project&apos;s file again</source>
        <translation>Отхвърляне на незапазените промени и повторно прочитане на файла на проекта</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Възстановяване</translation>
    </message>
    <message>
        <source>Drop every change since the project was saved and read “%1” again?</source>
        <translation>Да се отхвърлят ли всички промени след запазването на проекта и „%1“ да се прочете отново?</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>&amp;Изчистване на списъка</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Отмяна</translation>
    </message>
    <message>
        <source>Undo the last edit</source>
        <translation>Отмяна на последната промяна</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Повтаряне</translation>
    </message>
    <message>
        <source>Redo the edit last undone</source>
        <translation>Повтаряне на последната отменена промяна</translation>
    </message>
    <message>
        <source>&amp;Draw Field</source>
        <translation>&amp;Чертане на нива</translation>
    </message>
    <message>
        <source>Draw a new field corner by corner (the current one is replaced when it is closed)</source>
        <translation>Начертаване на нова нива ъгъл по ъгъл (текущата се заменя, когато контурът се затвори)</translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation>&amp;Изключено</translation>
    </message>
    <message>
        <source>0.1 m</source>
        <translation>0,1 м</translation>
    </message>
    <message>
        <source>&amp;1 m</source>
        <translation>&amp;1 м</translation>
    </message>
    <message>
        <source>10 &amp;m</source>
        <translation>10 &amp;м</translation>
    </message>
    <message>
        <source>Place corners on a %1 m grid</source>
        <translation>Поставяне на ъглите в мрежа през %1 м</translation>
    </message>
    <message>
        <source>Place corners where clicked</source>
        <translation>Поставяне на ъглите точно там, където е щракнато</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Настройки…</translation>
    </message>
    <message>
        <source>Language, units of area, snapping</source>
        <translation>Език, мерни единици за площ, прилепване</translation>
    </message>
    <message>
        <source>Zoom in on the middle of the view</source>
        <translation>Увеличаване около средата на изгледа</translation>
    </message>
    <message>
        <source>Zoom out from the middle of the view</source>
        <translation>Намаляване около средата на изгледа</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Последно о&amp;тваряни</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>Изна&amp;сяне</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Редактиране</translation>
    </message>
    <message>
        <source>&amp;Snap to Grid</source>
        <translation>При&amp;лепване към мрежа</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Основна лента с инструменти</translation>
    </message>
    <message>
        <source>&amp;Toolbar</source>
        <translation>&amp;Лента с инструменти</translation>
    </message>
    <message>
        <source>Show or hide the dock “%1”</source>
        <translation>Показване или скриване на панела „%1“</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>Параметри</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Ъгли</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Диаграми</translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation>Сценарии</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;при отваряне&gt;</translation>
    </message>
    <message>
        <source>Edit history</source>
        <translation>История на промените</translation>
    </message>
    <message>
        <source>History</source>
        <translation>История</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Незапазени промени</translation>
    </message>
    <message>
        <source>“%1” has changes that are not saved.</source>
        <translation>„%1“ има незапазени промени.</translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation>Да се запазят ли преди продължаване?</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Запазен е %1</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Запазване на проекта</translation>
    </message>
    <message>
        <source>Furrow projects (*.furrow)</source>
        <translation>Проекти на Furrow (*.furrow)</translation>
    </message>
    <message>
        <source>Reverted to %1</source>
        <translation>Възстановен е %1</translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation>Внасяне на нива</translation>
    </message>
    <message>
        <source>Import field “%1”</source>
        <translation>Внасяне на нива „%1“</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>Cannot Save</source>
        <translation>Проектът не може да бъде запазен</translation>
    </message>
    <message>
        <source>The project could not be saved to “%1”:</source>
        <translation>Проектът не можа да бъде запазен в „%1“:</translation>
    </message>
    <message>
        <source>Nothing was lost: the project is still open, and the file as it was before.</source>
        <translation>Нищо не е загубено: проектът е все още отворен, а файлът е такъв, какъвто беше преди.</translation>
    </message>
    <message>
        <source>Pass &amp;Numbers</source>
        <translation>Номера на &amp;ходовете</translation>
    </message>
    <message>
        <source>Number the working passes in the order they are driven</source>
        <translation>Номериране на работните ходове в реда, в който се изминават</translation>
    </message>
    <message>
        <source>Driving &amp;Direction Arrows</source>
        <translation>&amp;Стрелки за посоката на движение</translation>
    </message>
    <message>
        <source>Mark each pass with the direction it is driven</source>
        <translation>Отбелязване на посоката на движение при всеки ход</translation>
    </message>
    <message>
        <source>Play&amp;back Bar</source>
        <translation>Лента за &amp;възпроизвеждане</translation>
    </message>
    <message>
        <source>Show the bar that drives the tractor along the path</source>
        <translation>Показване на лентата, която води трактора по пътя</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Изнесено: %1</translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation>Изнасянето е невъзможно</translation>
    </message>
    <message>
        <source>Plan Fi&amp;gures</source>
        <translation>Пока&amp;затели на плана</translation>
    </message>
    <message>
        <source>Use the least headland that fits</source>
        <translation>Най-тясната ивица за завиване, която става</translation>
    </message>
    <message>
        <source>Use a %1 m headland</source>
        <translation>Ивица за завиване от %1 м</translation>
    </message>
    <message>
        <source>The least headland in which every turn fits, as the planner found it</source>
        <translation>Най-тясната ивица за завиване, в която се побира всеки завой, както я намери планирането</translation>
    </message>
    <message>
        <source>The report could not be written to “%1”:</source>
        <translation>Отчетът не можа да бъде записан в „%1“:</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Без име</translation>
    </message>
    <message>
        <source>Restore Unsaved Changes</source>
        <translation>Възстановяване на незапазените промени</translation>
    </message>
    <message>
        <source>Furrow did not close properly. “%1” had changes that were not saved (last kept %2).</source>
        <translation>Furrow не беше затворен правилно. В „%1“ имаше незапазени промени (последно съхранени %2).</translation>
    </message>
    <message>
        <source>Restore them? Otherwise they are deleted.</source>
        <translation>Да бъдат ли възстановени? Иначе ще бъдат изтрити.</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>&amp;Възстановяване</translation>
    </message>
    <message>
        <source>Restored the unsaved changes of “%1”.</source>
        <translation>Незапазените промени в „%1“ са възстановени.</translation>
    </message>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;Furrow projects (*.furrow);;%1;;All files (*)</source>
        <translation>Проекти и ниви (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;Проекти на Furrow (*.furrow);;%1;;Всички файлове (*)</translation>
    </message>
    <message>
        <source>Fields (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)</source>
        <translation>Ниви (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)</translation>
    </message>
    <message>
        <source>;;All files (*)</source>
        <translation>;;Всички файлове (*)</translation>
    </message>
    <message>
        <source>Machine &amp;Envelope</source>
        <translation>&amp;Габарит на агрегата</translation>
    </message>
    <message>
        <source>Draw the ground the whole machine, tractor and implement, sweeps along the path</source>
        <translation>Показване на площта, която целият агрегат (трактор и машина) обхваща по пътя</translation>
    </message>
    <message>
        <source>Use the least band that holds the machine</source>
        <translation>Най-тясната лента от обиколки, която побира агрегата</translation>
    </message>
    <message>
        <source>Use a %1 m band</source>
        <translation>Лента от обиколки от %1 м</translation>
    </message>
    <message>
        <source>The least width with which the whole machine stays inside the boundary, as the planner found it</source>
        <translation>Най-малката ширина, при която целият агрегат остава в границата, както я намери планирането</translation>
    </message>
    <message>
        <source>&amp;Cells</source>
        <translation>&amp;Клетки</translation>
    </message>
    <message>
        <source>Outline the convex cells a field that is not convex or holds obstacles is planned on, with their driving order</source>
        <translation>Очертаване на изпъкналите клетки, на които се планира нива, която не е изпъкнала или съдържа препятствия, с реда на движение по тях</translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;hexagon</source>
        <translation>Shieh (1993): &amp;шестоъгълникът</translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;rectangle</source>
        <translation>Shieh (1993): &amp;правоъгълникът</translation>
    </message>
    <message>
        <source>Open the rectangular field of Shieh (1993), Table 1</source>
        <translation>Отваряне на правоъгълната нива от Shieh (1993), таблица 1</translation>
    </message>
    <message>
        <source>A &amp;parcel with a notch and a pond</source>
        <translation>&amp;Парцел с вдлъбнатина и езеро</translation>
    </message>
    <message>
        <source>Open a field that is not convex and holds a pond: planned on convex cells joined by transits</source>
        <translation>Отваряне на неизпъкнала нива с езеро: планира се на изпъкнали клетки, свързани с преходи</translation>
    </message>
</context>
<context>
    <name>furrow::PlaybackBar</name>
    <message>
        <source>Play</source>
        <translation>Възпроизвеждане</translation>
    </message>
    <message>
        <source>Play the plan (Space)</source>
        <translation>Възпроизвеждане на плана (Интервал)</translation>
    </message>
    <message>
        <source>&amp;Speed</source>
        <translation>&amp;Скорост</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорост</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Time in the plan</source>
        <translation>Време в плана</translation>
    </message>
    <message>
        <source>Elapsed time</source>
        <translation>Изминало време</translation>
    </message>
    <message>
        <source>What the tractor does</source>
        <translation>Какво прави тракторът</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 от %2</translation>
    </message>
    <message>
        <source>No plan to play</source>
        <translation>Няма план за възпроизвеждане</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Пауза</translation>
    </message>
    <message>
        <source>Pause the plan (Space)</source>
        <translation>Пауза на възпроизвеждането (Интервал)</translation>
    </message>
</context>
<context>
    <name>furrow::PreferencesDialog</name>
    <message>
        <source>The language changes when Furrow is restarted.</source>
        <translation>Езикът се сменя след рестартиране на Furrow.</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Настройки</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Изключено</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Език:</translation>
    </message>
    <message>
        <source>&amp;Area unit:</source>
        <translation>Мерна &amp;единица за площ:</translation>
    </message>
    <message>
        <source>&amp;Snap corners to:</source>
        <translation>&amp;Прилепване на ъглите:</translation>
    </message>
</context>
<context>
    <name>furrow::PresetStore</name>
    <message>
        <source>Give the preset a name.</source>
        <translation>Дайте име на шаблона.</translation>
    </message>
    <message>
        <source>“%1” is the name of a built-in preset; choose another name.</source>
        <translation>„%1“ е име на вграден шаблон; изберете друго име.</translation>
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
    <name>furrow::ScenarioPanel</name>
    <message>
        <source>Run</source>
        <translation>Изпълнение</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отказ</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Експортиране в CSV…</translation>
    </message>
    <message>
        <source>Parameters of the current setup</source>
        <translation>Параметри на текущата настройка</translation>
    </message>
    <message>
        <source>Scenarios planned</source>
        <translation>Планирани сценарии</translation>
    </message>
    <message>
        <source>%v of %m</source>
        <translation>%v от %m</translation>
    </message>
    <message>
        <source>Scenario figures</source>
        <translation>Показатели на сценариите</translation>
    </message>
    <message>
        <source>Scenario chart</source>
        <translation>Диаграма на сценариите</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Сравнение</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Параметър</translation>
    </message>
    <message>
        <source>Values</source>
        <translation>Стойности</translation>
    </message>
    <message>
        <source>Grid with</source>
        <translation>Комбиниране с</translation>
    </message>
    <message>
        <source>Grid values</source>
        <translation>Стойности за комбиниране</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>Диаграма</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Няма</translation>
    </message>
    <message>
        <source>The paper&apos;s examples, planned on “%1”. Selecting a row loads its machine and settings onto your field.</source>
        <translation>Примерите от статията, планирани за „%1“. Избирането на ред зарежда агрегата и настройките на примера за вашата нива.</translation>
    </message>
    <message>
        <source>With the current method (%1) this changes nothing.</source>
        <translation>При текущия начин на обработка (%1) това не променя нищо.</translation>
    </message>
    <message>
        <source>Values: %1</source>
        <translation>Стойности: %1</translation>
    </message>
    <message>
        <source>Grid values: %1</source>
        <translation>Стойности за комбиниране: %1</translation>
    </message>
    <message>
        <source>A grid needs two different parameters.</source>
        <translation>За комбиниране са нужни два различни параметъра.</translation>
    </message>
    <message>
        <source>More than %1 scenarios: use fewer values.</source>
        <translation>Повече от %1 сценария: използвайте по-малко стойности.</translation>
    </message>
    <message>
        <source>These values do not fit the parameter.</source>
        <translation>Тези стойности не са подходящи за параметъра.</translation>
    </message>
    <message>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <source>%1 on “%2”</source>
        <translation>%1 за „%2“</translation>
    </message>
    <message>
        <source>Planning %1…</source>
        <translation>Планиране: %1…</translation>
    </message>
    <message>
        <source>%1: cancelled after %2 of %3 scenarios.</source>
        <translation>%1: отменено след %2 от %3 сценария.</translation>
    </message>
    <message>
        <source>%1: scenarios planned: %2.</source>
        <translation>%1: планирани сценарии: %2.</translation>
    </message>
    <message>
        <source>Not plannable: %1 (see the row&apos;s tooltip).</source>
        <translation>Не могат да се планират: %1 (вижте подсказката на реда).</translation>
    </message>
    <message>
        <source>Load scenario “%1”</source>
        <translation>Зареждане на сценарий „%1“</translation>
    </message>
    <message>
        <source>Loaded “%1”. It was planned on “%2”; your field is kept.</source>
        <translation>Зареден е сценарий „%1“. Той е планиран за „%2“; нивата ви остава непроменена.</translation>
    </message>
    <message>
        <source>Loaded “%1”.</source>
        <translation>Зареден е сценарий „%1“.</translation>
    </message>
    <message>
        <source>%1 (not plannable)</source>
        <translation>%1 (не може да се планира)</translation>
    </message>
    <message>
        <source>No scenarios yet</source>
        <translation>Все още няма сценарии</translation>
    </message>
    <message>
        <source>Export scenarios as CSV</source>
        <translation>Експортиране на сценариите в CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Файлове CSV (*.csv)</translation>
    </message>
    <message>
        <source>Could not write “%1”: %2</source>
        <translation>„%1“ не можа да бъде записан: %2</translation>
    </message>
    <message>
        <source>Exported to “%1”.</source>
        <translation>Експортирано в „%1“.</translation>
    </message>
</context>
<context>
    <name>furrow::ScenarioTableModel</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1
Not plannable: %2</source>
        <translation>%1
Не може да се планира: %2</translation>
    </message>
    <message>
        <source>%1
Warnings: %2</source>
        <translation>%1
Предупреждения: %2</translation>
    </message>
    <message>
        <source>Not plannable: %1</source>
        <translation>Не може да се планира: %1</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>Ходове</translation>
    </message>
    <message>
        <source>Loops</source>
        <translation>Обиколки</translation>
    </message>
    <message>
        <source>Net path</source>
        <translation>Чист път</translation>
    </message>
    <message>
        <source>Net time</source>
        <translation>Чисто време</translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation>Път при завиване</translation>
    </message>
    <message>
        <source>Turning time</source>
        <translation>Време за завиване</translation>
    </message>
    <message>
        <source>Total time</source>
        <translation>Общо време</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>Покритие</translation>
    </message>
    <message>
        <source>Efficiency</source>
        <translation>Ефективност</translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation>%1 [м]</translation>
    </message>
    <message>
        <source>%1 [s]</source>
        <translation>%1 [с]</translation>
    </message>
    <message>
        <source>%1 [%]</source>
        <translation>%1 [%]</translation>
    </message>
</context>
<context>
    <name>furrow::SetupPanel</name>
    <message>
        <source>Tractor</source>
        <translation>Трактор</translation>
    </message>
    <message>
        <source>Implement</source>
        <translation>Машина</translation>
    </message>
    <message>
        <source>Speeds</source>
        <translation>Скорости</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>План</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>Завои</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Посока</translation>
    </message>
    <message>
        <source>Presets</source>
        <translation>Шаблони</translation>
    </message>
    <message>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> км/ч</translation>
    </message>
    <message>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <source>Tractor length</source>
        <translation>Дължина на трактора</translation>
    </message>
    <message>
        <source>Change tractor length</source>
        <translation>Промяна на дължината на трактора</translation>
    </message>
    <message>
        <source>Tractor width</source>
        <translation>Ширина на трактора</translation>
    </message>
    <message>
        <source>Change tractor width</source>
        <translation>Промяна на ширината на трактора</translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation>Радиус на завой</translation>
    </message>
    <message>
        <source>Change turning radius</source>
        <translation>Промяна на радиуса на завой</translation>
    </message>
    <message>
        <source>Gear-shift time</source>
        <translation>Време за превключване на предавка</translation>
    </message>
    <message>
        <source>Change gear-shift time</source>
        <translation>Промяна на времето за превключване на предавка</translation>
    </message>
    <message>
        <source>Implement width</source>
        <translation>Работна ширина</translation>
    </message>
    <message>
        <source>Change implement width</source>
        <translation>Промяна на работната ширина</translation>
    </message>
    <message>
        <source>Pass spacing</source>
        <translation>Разстояние между ходовете</translation>
    </message>
    <message>
        <source>Change pass spacing</source>
        <translation>Промяна на разстоянието между ходовете</translation>
    </message>
    <message>
        <source>Implement-to-tractor distance</source>
        <translation>Разстояние от машината до трактора</translation>
    </message>
    <message>
        <source>Change implement-to-tractor distance</source>
        <translation>Промяна на разстоянието от машината до трактора</translation>
    </message>
    <message>
        <source>Mounted</source>
        <translation>Навесна машина</translation>
    </message>
    <message>
        <source>Trailed</source>
        <translation>Прикачна машина</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>Агрегатиране</translation>
    </message>
    <message>
        <source>Change hitch</source>
        <translation>Промяна на агрегатирането</translation>
    </message>
    <message>
        <source>Kinematic length</source>
        <translation>Кинематична дължина</translation>
    </message>
    <message>
        <source>Change kinematic length</source>
        <translation>Промяна на кинематичната дължина</translation>
    </message>
    <message>
        <source>Trailed units: the distance l_a from the tractor&apos;s rear axle to the implement&apos;s working point (Trendafilov 2018).</source>
        <translation>При прикачни агрегати: разстоянието l_a от задния мост на трактора до работната точка на машината (Trendafilov 2018).</translation>
    </message>
    <message>
        <source>Forward speed</source>
        <translation>Работна скорост</translation>
    </message>
    <message>
        <source>Change forward speed</source>
        <translation>Промяна на работната скорост</translation>
    </message>
    <message>
        <source>Reverse speed</source>
        <translation>Скорост на заден ход</translation>
    </message>
    <message>
        <source>Change reverse speed</source>
        <translation>Промяна на скоростта на заден ход</translation>
    </message>
    <message>
        <source>Turning speed</source>
        <translation>Скорост при завиване</translation>
    </message>
    <message>
        <source>Change turning speed</source>
        <translation>Промяна на скоростта при завиване</translation>
    </message>
    <message>
        <source>Speed on turn curves</source>
        <translation>Скорост по криволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>Same as turning speed</source>
        <translation>Като скоростта при завиване</translation>
    </message>
    <message>
        <source>Change speed on turn curves</source>
        <translation>Промяна на скоростта по криволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>Speed on turn straights</source>
        <translation>Скорост по праволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>Same as forward speed</source>
        <translation>Като работната скорост</translation>
    </message>
    <message>
        <source>Change speed on turn straights</source>
        <translation>Промяна на скоростта по праволинейните участъци на завоя</translation>
    </message>
    <message>
        <source>Continuous plowing</source>
        <translation>Кръгова обработка</translation>
    </message>
    <message>
        <source>Return plowing</source>
        <translation>Совалкова обработка</translation>
    </message>
    <message>
        <source>Tillage method</source>
        <translation>Начин на обработка</translation>
    </message>
    <message>
        <source>Change tillage method</source>
        <translation>Промяна на начина на обработка</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Автоматично</translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation>Ширина на ивицата за завиване</translation>
    </message>
    <message>
        <source>Change headland width</source>
        <translation>Промяна на ширината на ивицата за завиване</translation>
    </message>
    <message>
        <source>Band width</source>
        <translation>Ширина на лентата от обиколки</translation>
    </message>
    <message>
        <source>Change band width</source>
        <translation>Промяна на ширината на лентата от обиколки</translation>
    </message>
    <message>
        <source>The least headland width in which every turn fits</source>
        <translation>Най-малката ширина на ивицата за завиване, в която се побира всеки завой</translation>
    </message>
    <message>
        <source>Loops all the way in</source>
        <translation>Обиколки чак до средата</translation>
    </message>
    <message>
        <source>Number of zones</source>
        <translation>Брой зони</translation>
    </message>
    <message>
        <source>Strips of equal width parallel to the guiding edge, numbered from it (Shieh 1993).</source>
        <translation>Ивици с еднаква ширина, успоредни на водещата страна и номерирани от нея (Shieh 1993).</translation>
    </message>
    <message>
        <source>Change number of zones</source>
        <translation>Промяна на броя зони</translation>
    </message>
    <message>
        <source>Start node</source>
        <translation>Начален ъгъл</translation>
    </message>
    <message>
        <source>The field corner where the rotation starts and which edge guides the passes.</source>
        <translation>Ъгълът на нивата, от който започва обикалянето и чиято страна задава посоката на ходовете.</translation>
    </message>
    <message>
        <source>Change start node</source>
        <translation>Промяна на началния ъгъл</translation>
    </message>
    <message>
        <source>Work the last strip with an overlapping pass</source>
        <translation>Обработване на последната ивица с припокриващ се ход</translation>
    </message>
    <message>
        <source>Change working of the last strip</source>
        <translation>Промяна на обработването на последната ивица</translation>
    </message>
    <message>
        <source>Gathering</source>
        <translation>Всвал</translation>
    </message>
    <message>
        <source>From the zone&apos;s centre outwards</source>
        <translation>От средата на зоната навън</translation>
    </message>
    <message>
        <source>Casting</source>
        <translation>Разсвал</translation>
    </message>
    <message>
        <source>From the outside towards the zone&apos;s centre</source>
        <translation>От краищата към средата на зоната</translation>
    </message>
    <message>
        <source>Sequencing</source>
        <translation>Последователно</translation>
    </message>
    <message>
        <source>From one side of the zone to the other</source>
        <translation>От едната страна на зоната до другата</translation>
    </message>
    <message>
        <source>Zone %1</source>
        <translation>Зона %1</translation>
    </message>
    <message>
        <source>Change method of zone %1</source>
        <translation>Промяна на начина на обработка на зона %1</translation>
    </message>
    <message>
        <source>Any</source>
        <translation>Всеки подходящ</translation>
    </message>
    <message>
        <source>L turn (leaves the corner unworked)</source>
        <translation>L-образен завой (оставя ъгъла необработен)</translation>
    </message>
    <message>
        <source>Δ turn (with reversing)</source>
        <translation>Δ-образен завой (със заден ход)</translation>
    </message>
    <message>
        <source>α turn (forward loop)</source>
        <translation>α-образен завой (примка само напред)</translation>
    </message>
    <message>
        <source>Corner turns (continuous)</source>
        <translation>Завои в ъглите (кръгова обработка)</translation>
    </message>
    <message>
        <source>Change corner turns</source>
        <translation>Промяна на завоите в ъглите</translation>
    </message>
    <message>
        <source>U turn</source>
        <translation>U-образен завой</translation>
    </message>
    <message>
        <source>▽ turn (with reversing)</source>
        <translation>▽-образен завой (със заден ход)</translation>
    </message>
    <message>
        <source>Figure-8 turn</source>
        <translation>Завой във форма на осмица</translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation>Ω-образен завой</translation>
    </message>
    <message>
        <source>Oblong pear-shaped turn (trailed)</source>
        <translation>Удължен крушовиден завой (прикачни агрегати)</translation>
    </message>
    <message>
        <source>Shortened pear-shaped turn (trailed)</source>
        <translation>Скъсен крушовиден завой (прикачни агрегати)</translation>
    </message>
    <message>
        <source>Eight-shaped turn (trailed)</source>
        <translation>Осморкообразен завой (прикачни агрегати)</translation>
    </message>
    <message>
        <source>Pass-end turns (return)</source>
        <translation>Завои в края на ходовете (совалкова обработка)</translation>
    </message>
    <message>
        <source>Change pass-end turns</source>
        <translation>Промяна на завоите в края на ходовете</translation>
    </message>
    <message>
        <source>Shieh&apos;s rules</source>
        <translation>Правилата на Shieh</translation>
    </message>
    <message>
        <source>Fastest turn that fits</source>
        <translation>Най-бързият завой, който се побира</translation>
    </message>
    <message>
        <source>Turn choice</source>
        <translation>Избор на завой</translation>
    </message>
    <message>
        <source>Change turn choice</source>
        <translation>Промяна на избора на завой</translation>
    </message>
    <message>
        <source>Along the guiding edge</source>
        <translation>По водещата страна</translation>
    </message>
    <message>
        <source>At an angle</source>
        <translation>Под ъгъл</translation>
    </message>
    <message>
        <source>Automatic (fastest plan)</source>
        <translation>Автоматично (най-бърз план)</translation>
    </message>
    <message>
        <source>Driving direction</source>
        <translation>Посока на движение</translation>
    </message>
    <message>
        <source>Change driving direction</source>
        <translation>Промяна на посоката на движение</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Counter-clockwise from the field&apos;s x axis (east).</source>
        <translation>Обратно на часовниковата стрелка от оста x на нивата (изток).</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Ъгъл</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Шаблон</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Прилагане</translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation>Запазване като…</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Преименуване…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Изтриване</translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation>%1 (вграден)</translation>
    </message>
    <message>
        <source>Apply preset “%1”</source>
        <translation>Прилагане на шаблона „%1“</translation>
    </message>
    <message>
        <source>Applied preset “%1”.</source>
        <translation>Приложен е шаблонът „%1“.</translation>
    </message>
    <message>
        <source>Save Preset</source>
        <translation>Запазване на шаблон</translation>
    </message>
    <message>
        <source>Name of the preset:</source>
        <translation>Име на шаблона:</translation>
    </message>
    <message>
        <source>Replace Preset</source>
        <translation>Замяна на шаблон</translation>
    </message>
    <message>
        <source>A preset named “%1” exists. Replace it?</source>
        <translation>Вече има шаблон с име „%1“. Да бъде ли заменен?</translation>
    </message>
    <message>
        <source>Saved preset “%1”.</source>
        <translation>Запазен е шаблонът „%1“.</translation>
    </message>
    <message>
        <source>Rename Preset</source>
        <translation>Преименуване на шаблон</translation>
    </message>
    <message>
        <source>New name of the preset:</source>
        <translation>Ново име на шаблона:</translation>
    </message>
    <message>
        <source>A preset named “%1” exists already; choose another name.</source>
        <translation>Вече има шаблон с име „%1“; изберете друго име.</translation>
    </message>
    <message>
        <source>Renamed preset “%1” to “%2”.</source>
        <translation>Шаблонът „%1“ е преименуван на „%2“.</translation>
    </message>
    <message>
        <source>Delete Preset</source>
        <translation>Изтриване на шаблон</translation>
    </message>
    <message>
        <source>Delete the preset “%1”?</source>
        <translation>Да бъде ли изтрит шаблонът „%1“?</translation>
    </message>
    <message>
        <source>Deleted preset “%1”.</source>
        <translation>Изтрит е шаблонът „%1“.</translation>
    </message>
    <message>
        <source>Set-up time per unworked place</source>
        <translation>Време за подготовка на необработено място</translation>
    </message>
    <message>
        <source>Change set-up time per unworked place</source>
        <translation>Промяна на времето за подготовка на необработено място</translation>
    </message>
    <message>
        <source>Coming back to one place the plan leaves unworked and setting up to work it: the automatic direction and headland add it for every such place to the time to work the unworked land</source>
        <translation>Връщане до едно място, което планът оставя необработено, и подготовка за обработката му: автоматичният избор на посока и ивица за завиване го добавя за всяко такова място към времето за обработка на необработената площ</translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation>Граница на нивата</translation>
    </message>
    <message>
        <source>Hard: the whole machine stays inside</source>
        <translation>Твърда: целият агрегат остава вътре</translation>
    </message>
    <message>
        <source>Soft: passable (a farm road), turns may cross it</source>
        <translation>Мека: проходима (полски път), завоите може да я пресичат</translation>
    </message>
    <message>
        <source>Change field boundary</source>
        <translation>Промяна на границата на нивата</translation>
    </message>
    <message>
        <source>Hard: the tractor&apos;s and the implement&apos;s outlines never leave the field. Soft: only the path is kept inside; the machine may swing over the edge in turns.</source>
        <translation>Твърда: очертанията на трактора и на машината никога не излизат от нивата. Мека: вътре се запазва само пътят; при завоите агрегатът може да излиза отвъд края.</translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation>Отстъп от границата</translation>
    </message>
    <message>
        <source>A strip along the boundary that the machine keeps clear of.</source>
        <translation>Ивица покрай границата, в която агрегатът не навлиза.</translation>
    </message>
    <message>
        <source>Change boundary margin</source>
        <translation>Промяна на отстъпа от границата</translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation>Посоки в клетките</translation>
    </message>
    <message>
        <source>One for the whole field</source>
        <translation>Една за цялата нива</translation>
    </message>
    <message>
        <source>One per cell</source>
        <translation>Своя за всяка клетка</translation>
    </message>
    <message>
        <source>Change cell directions</source>
        <translation>Промяна на посоките в клетките</translation>
    </message>
    <message>
        <source>Fields that are not convex or hold obstacles are planned on convex cells: their passes all run in the plan&apos;s direction, or each cell&apos;s in the direction that plans it best. A convex field without obstacles is planned whole, and this changes nothing.</source>
        <translation>Ниви, които не са изпъкнали или имат препятствия, се планират на изпъкнали клетки: ходовете им вървят всички в посоката на плана или тези на всяка клетка в посоката, която я планира най-добре. Изпъкнала нива без препятствия се планира цяла и това не променя нищо.</translation>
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
    <message>
        <source>Pass or turn</source>
        <translation>Ход или завой</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Дължина</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Време</translation>
    </message>
    <message>
        <source>Passes and turns</source>
        <translation>Ходове и завои</translation>
    </message>
    <message>
        <source>The plan settings restrict the turns to this one.</source>
        <translation>Настройките на плана ограничават завоите до този.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: the turning radius is at most half the pass spacing, so a U turn.</source>
        <translation>Правило 4 на Shieh: радиусът на завой е най-много половината от разстоянието между ходовете, затова U-образен завой.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is wide enough for an Ω turn.</source>
        <translation>Правило 4 на Shieh: U-образен завой не се побира между ходовете, а ивицата за завиване е достатъчно широка за Ω-образен завой.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is too narrow for an Ω turn, so a reverse turn.</source>
        <translation>Правило 4 на Shieh: U-образен завой не се побира между ходовете, а ивицата за завиване е твърде тясна за Ω-образен завой, затова завой със заден ход.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: there is room for the α turn&apos;s loop on both sides of the corner.</source>
        <translation>Правило 3 на Shieh: от двете страни на ъгъла има място за примката на α-образния завой.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: no room for the α turn&apos;s loop, so a Δ turn.</source>
        <translation>Правило 3 на Shieh: няма място за примката на α-образния завой, затова Δ-образен завой.</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: the corners of the outermost loop use the sequence of Fig. 1.</source>
        <translation>Правило 3 на Shieh: ъглите на най-външната обиколка използват последователността от фиг. 1.</translation>
    </message>
    <message>
        <source>The fastest of the turns that fit (turn policy “fastest”).</source>
        <translation>Най-бързият от завоите, които се побират (избор на завой „най-бърз“).</translation>
    </message>
    <message>
        <source>The rule&apos;s turn leaves the field here; this is the quickest turn that stays inside.</source>
        <translation>Завоят по правилото излиза от нивата тук; това е най-бързият завой, който остава в нея.</translation>
    </message>
    <message>
        <source>A corner under 3°: a plain curve; the sliver it leaves is reported as unworked.</source>
        <translation>Ъгъл под 3°: обикновена дъга; тясната ивица, която остава, се отчита като необработена.</translation>
    </message>
    <message>
        <source>Turn %1: %2 at the end of pass %3</source>
        <translation>Завой %1: %2 в края на ход %3</translation>
    </message>
    <message>
        <source>Turn %1: %2 on loop %3</source>
        <translation>Завой %1: %2 на обиколка %3</translation>
    </message>
    <message>
        <source>Turn %1: %2</source>
        <translation>Завой %1: %2</translation>
    </message>
    <message>
        <source>Pass %1 of %2</source>
        <translation>Ход %1 от %2</translation>
    </message>
    <message>
        <source>Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond the last pass is left (see “Work the last strip with an overlapping pass” in the setup).</source>
        <translation>Правило 7 завършва ходовете до едно разстояние между ходовете преди най-далечния ъгъл; ивицата след последния ход остава необработена (вижте „Обработване на последната ивица с припокриващ се ход“ в параметрите).</translation>
    </message>
    <message>
        <source>Beside a trailed implement off the tractor&apos;s line</source>
        <translation>Встрани от прикачна машина, отклонена от следата на трактора</translation>
    </message>
    <message>
        <source>A trailed implement follows its hitch: after a turn it swings in behind the tractor for a few kinematic lengths, and on a curve it cuts inside, so it misses land beside its pass.</source>
        <translation>Прикачната машина следва точката на прикачване: след завой тя се изравнява зад трактора в продължение на няколко кинематични дължини, а по крива минава навътре, затова пропуска площ встрани от хода си.</translation>
    </message>
    <message>
        <source>Working the unworked land afterwards</source>
        <translation>Последваща обработка на необработената площ</translation>
    </message>
    <message numerus="yes">
        <source>The unworked area at the implement&apos;s width and the working speed, and %1 to come back and set up at each of the %n unworked place(s)</source>
        <translation>
            <numerusform>Необработената площ при работната ширина и работната скорост и %1 за връщане и подготовка на %n необработено място</numerusform>
            <numerusform>Необработената площ при работната ширина и работната скорост и %1 за връщане и подготовка на всяко от %n необработени места</numerusform>
        </translation>
    </message>
    <message>
        <source>Total time with the unworked land</source>
        <translation>Общо време с необработената площ</translation>
    </message>
    <message>
        <source>What the automatic direction and headland minimise: the total time and the time to work the unworked land afterwards</source>
        <translation>Това, което автоматичният избор на посока и ивица за завиване свежда до минимум: общото време и времето за последваща обработка на необработената площ</translation>
    </message>
    <message>
        <source>Machine past the boundary (hard)</source>
        <translation>Агрегат извън границата (твърда)</translation>
    </message>
    <message>
        <source>Machine past the boundary (soft)</source>
        <translation>Агрегат извън границата (мека)</translation>
    </message>
    <message>
        <source>the implement</source>
        <translation>машината</translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation>тракторът</translation>
    </message>
    <message>
        <source>the path</source>
        <translation>по пътя</translation>
    </message>
    <message>
        <source>Farthest out: %1 in %2, at (%3 m, %4 m)</source>
        <translation>Най-далеч навън: %1 (%2), при (%3 м, %4 м)</translation>
    </message>
    <message>
        <source>Nearest to the boundary: %1 in %2, %3 inside</source>
        <translation>Най-близо до границата: %1 (%2), на %3 навътре</translation>
    </message>
    <message>
        <source>A trailed implement runs its kinematic length behind the tractor: the turn drives on past the corner and back onto the next edge before it, far enough for the implement to work the corner, as far as the field allows.</source>
        <translation>Прикачната машина се движи на кинематичната си дължина зад трактора: завоят продължава след ъгъла и се връща на следващата страна преди него толкова далеч, че машината да обработи ъгъла, доколкото нивата позволява.</translation>
    </message>
    <message>
        <source>Within obstacles&apos; safety margins</source>
        <translation>В предпазните отстъпи на препятствията</translation>
    </message>
    <message>
        <source>Cells not planned</source>
        <translation>Непланирани клетки</translation>
    </message>
    <message>
        <source>Land within an obstacle&apos;s safety margin, which the whole machine keeps clear of.</source>
        <translation>Площ в предпазния отстъп на препятствие, в която целият агрегат не навлиза.</translation>
    </message>
    <message>
        <source>A part (cell) of the field too small or too narrow for any plan of this machine.</source>
        <translation>Част (клетка) от нивата, твърде малка или твърде тясна за какъвто и да е план с този агрегат.</translation>
    </message>
    <message>
        <source>Cells</source>
        <translation>Клетки</translation>
    </message>
    <message>
        <source>Cells planned</source>
        <translation>Планирани клетки</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 от %2</translation>
    </message>
    <message>
        <source>The field is not convex or holds obstacles: it is cut into convex cells along the driving direction, each planned on its own and joined to the next by a transit</source>
        <translation>Нивата не е изпъкнала или съдържа препятствия: тя е разделена на изпъкнали клетки по посоката на движение, всяка се планира отделно и се свързва със следващата чрез преход</translation>
    </message>
    <message>
        <source>Transits between cells</source>
        <translation>Преходи между клетките</translation>
    </message>
    <message>
        <source>Transit time (with gear shifts)</source>
        <translation>Време за преходи (с превключванията)</translation>
    </message>
    <message>
        <source>Inside the boundary %1, less the obstacles</source>
        <translation>В границата %1, без препятствията</translation>
    </message>
    <message>
        <source>Cell %1</source>
        <translation>Клетка %1</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>не е планирана</translation>
    </message>
    <message numerus="yes">
        <source>Driven %1 of %2: %n pass(es) at %3°, %4, reached by a transit of %5</source>
        <translation>
            <numerusform>№ %1 от %2 по ред на движение: %n ход под %3°, %4, преход до нея %5</numerusform>
            <numerusform>№ %1 от %2 по ред на движение: %n хода под %3°, %4, преход до нея %5</numerusform>
        </translation>
    </message>
    <message>
        <source>Not planned (%1): too small or too narrow for any plan of this machine</source>
        <translation>Не е планирана (%1): твърде малка или тясна за какъвто и да е план с тази машина</translation>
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
