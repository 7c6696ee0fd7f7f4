<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>FieldPainter</name>
    <message>
        <source>Unnamed field</source>
        <translation>未命名田區</translation>
    </message>
    <message numerus="yes">
        <source>Area %1 · %n corner(s)</source>
        <translation>
            <numerusform>面積 %1 · %n 個節點</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n corner(s)</source>
        <translation>
            <numerusform>%n 個節點</numerusform>
        </translation>
    </message>
    <message>
        <source>guiding edge (corner 1 → 2)</source>
        <translation>基準邊（節點 1 → 2）</translation>
    </message>
    <message>
        <source>%1 ha (%2 m²)</source>
        <translation>%1 公頃（%2 平方公尺）</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 平方公尺</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 公里</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>working path</source>
        <translation>作業路徑</translation>
    </message>
    <message>
        <source>turn</source>
        <translation>轉彎</translation>
    </message>
    <message>
        <source>reversing (dashed)</source>
        <translation>倒車（虛線）</translation>
    </message>
    <message>
        <source>transit between parts</source>
        <translation>區段間移動</translation>
    </message>
    <message>
        <source>unworked</source>
        <translation>未作業</translation>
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
        <translation>%1 公里/小時</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>tractor length</source>
        <translation>曳引機長度</translation>
    </message>
    <message>
        <source>tractor width</source>
        <translation>曳引機寬度</translation>
    </message>
    <message>
        <source>forward (working) speed</source>
        <translation>前進（作業）速度</translation>
    </message>
    <message>
        <source>reverse speed</source>
        <translation>倒車速度</translation>
    </message>
    <message>
        <source>turning speed</source>
        <translation>迴轉速度</translation>
    </message>
    <message>
        <source>gear-shift time</source>
        <translation>換檔時間</translation>
    </message>
    <message>
        <source>turning radius</source>
        <translation>迴轉半徑</translation>
    </message>
    <message>
        <source>implement width</source>
        <translation>作業機寬度</translation>
    </message>
    <message>
        <source>pass spacing</source>
        <translation>迴路間距</translation>
    </message>
    <message>
        <source>implement-to-tractor distance</source>
        <translation>作業機與曳引機距離</translation>
    </message>
    <message>
        <source>kinematic length</source>
        <translation>運動學長度</translation>
    </message>
    <message>
        <source>speed on the curved parts of a turn</source>
        <translation>轉彎曲線段速度</translation>
    </message>
    <message>
        <source>speed on the straight parts of a turn</source>
        <translation>轉彎直線段速度</translation>
    </message>
    <message>
        <source>headland width</source>
        <translation>頭地寬度</translation>
    </message>
    <message>
        <source>band width</source>
        <translation>迴路帶寬度</translation>
    </message>
    <message>
        <source>driving direction</source>
        <translation>行駛方向</translation>
    </message>
    <message>
        <source>start node</source>
        <translation>起始節點</translation>
    </message>
    <message>
        <source>zones</source>
        <translation>分區</translation>
    </message>
    <message>
        <source>headland angle α</source>
        <translation>頭地夾角 α</translation>
    </message>
    <message numerus="yes">
        <source>The field boundary needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>田區邊界至少需要 3 個不同的節點；目前只有 %n 個。</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of the field has a coordinate that is not a number.</source>
        <translation>田區節點 %1 的座標不是數字。</translation>
    </message>
    <message>
        <source>Corner %1 of the field is the same point as corner %2; remove one of them.</source>
        <translation>田區節點 %1 與節點 %2 是同一點；請刪除其中一個。</translation>
    </message>
    <message>
        <source>The field boundary crosses itself: the edge from corner %1 meets the edge from corner %2.</source>
        <translation>田區邊界自我相交：從節點 %1 出發的邊與從節點 %2 出發的邊相交。</translation>
    </message>
    <message>
        <source>The field has no area to work (%1 m²): its corners lie on one line or too close together.</source>
        <translation>田區沒有可作業的面積（%1 平方公尺）：節點位於同一直線上或彼此太近。</translation>
    </message>
    <message>
        <source>The field is not convex: the boundary turns the wrong way at corner %1. Only convex fields can be planned for now.</source>
        <translation>田區不是凸多邊形：邊界在節點 %1 處轉向錯誤。目前只能規劃凸多邊形田區。</translation>
    </message>
    <message>
        <source>The field is %1 km across, more than the %2 km a field can be; are the coordinates in metres?</source>
        <translation>田區寬達 %1 公里，超過田區可能的 %2 公里；座標單位是公尺嗎？</translation>
    </message>
    <message>
        <source>The %1 is not a number.</source>
        <translation>「%1」不是數字。</translation>
    </message>
    <message>
        <source>The %1 must be greater than zero; it is %2.</source>
        <translation>「%1」必須大於零；目前為 %2。</translation>
    </message>
    <message>
        <source>The %1 cannot be negative; it is %2.</source>
        <translation>「%1」不能為負值；目前為 %2。</translation>
    </message>
    <message>
        <source>The %1 of %2 is more than the largest sensible value, %3.</source>
        <translation>「%1」為 %2，超過合理的最大值 %3。</translation>
    </message>
    <message>
        <source>The pass spacing (%1) is wider than the implement (%2): strips between the passes would stay unworked.</source>
        <translation>迴路間距（%1）大於作業機寬度（%2）：迴路之間會留下未作業的條帶。</translation>
    </message>
    <message>
        <source>A trailed implement needs a kinematic length greater than zero.</source>
        <translation>拖曳式作業機的運動學長度必須大於零。</translation>
    </message>
    <message>
        <source>The plan needs at least one zone.</source>
        <translation>規劃至少需要一個分區。</translation>
    </message>
    <message>
        <source>The start node must be 1 or more; it is %1.</source>
        <translation>起始節點必須大於或等於 1；目前為 %1。</translation>
    </message>
    <message>
        <source>The start node is %1, but the field has only %2 corners.</source>
        <translation>起始節點為 %1，但田區只有 %2 個節點。</translation>
    </message>
    <message>
        <source>The file cannot be read: %1.</source>
        <translation>無法讀取檔案：%1。</translation>
    </message>
    <message>
        <source>The file cannot be written: %1.</source>
        <translation>無法寫入檔案：%1。</translation>
    </message>
    <message>
        <source>The file is empty.</source>
        <translation>檔案是空的。</translation>
    </message>
    <message>
        <source>The file is %1 MB, more than the %2 MB a field or project file can be.</source>
        <translation>檔案大小為 %1 MB，超過田區或專案檔案的上限 %2 MB。</translation>
    </message>
    <message>
        <source>Furrow does not know files of type “%1”; use .furrow, .csv or .geojson.</source>
        <translation>Furrow 不認識「%1」類型的檔案；請使用 .furrow、.csv 或 .geojson。</translation>
    </message>
    <message>
        <source>This is not valid JSON: %1.</source>
        <translation>這不是有效的 JSON：%1。</translation>
    </message>
    <message>
        <source>Expected %1 here.</source>
        <translation>此處應為 %1。</translation>
    </message>
    <message>
        <source>The key “%1” is missing.</source>
        <translation>缺少鍵「%1」。</translation>
    </message>
    <message>
        <source>“%1” is not allowed here; use one of: %2.</source>
        <translation>此處不允許「%1」；請使用下列之一：%2。</translation>
    </message>
    <message>
        <source>The file does not say which version of the Furrow format it uses (key “schema_version”).</source>
        <translation>檔案未註明所用的 Furrow 格式版本（鍵「schema_version」）。</translation>
    </message>
    <message>
        <source>The file uses version %1 of the Furrow format; this Furrow reads up to version %2. Open it with a newer Furrow.</source>
        <translation>檔案使用 Furrow 格式第 %1 版；此 Furrow 最多只能讀取第 %2 版。請以較新的 Furrow 開啟。</translation>
    </message>
    <message>
        <source>“%1” is not a number; expected x and y in metres.</source>
        <translation>「%1」不是數字；應為以公尺為單位的 x 與 y。</translation>
    </message>
    <message numerus="yes">
        <source>Expected 2 values (x,y in metres); found %n.</source>
        <translation>
            <numerusform>應有 2 個值（x,y，單位公尺）；找到 %n 個。</numerusform>
        </translation>
    </message>
    <message>
        <source>The file holds no corners; expected lines of x,y in metres.</source>
        <translation>檔案中沒有節點；每行應為以公尺為單位的 x,y。</translation>
    </message>
    <message>
        <source>GeoJSON type “%1” cannot be a field; expected a Polygon, a Feature or a FeatureCollection.</source>
        <translation>GeoJSON 類型「%1」無法作為田區；應為 Polygon、Feature 或 FeatureCollection。</translation>
    </message>
    <message>
        <source>Longitude %1, latitude %2 is not a place on Earth; expected WGS 84 degrees, longitude first.</source>
        <translation>經度 %1、緯度 %2 不是地球上的位置；應為 WGS 84 度數，經度在前。</translation>
    </message>
    <message>
        <source>The polygon has holes; Furrow plans the outer boundary only, for now.</source>
        <translation>多邊形含有孔洞；Furrow 目前只規劃外邊界。</translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; the first one was taken as the field.</source>
        <translation>
            <numerusform>檔案含有 %n 個多邊形；已採用第一個作為田區。</numerusform>
        </translation>
    </message>
    <message>
        <source>The coordinates could not be projected to a local plane: %1.</source>
        <translation>無法將座標投影到局部平面：%1。</translation>
    </message>
    <message>
        <source>The key “%1” appears twice; keep one of them.</source>
        <translation>鍵「%1」出現兩次；請只保留一個。</translation>
    </message>
    <message>
        <source>The key “%1” is not known here and was ignored; check its spelling.</source>
        <translation>此處不認識鍵「%1」，已略過；請檢查拼字。</translation>
    </message>
    <message>
        <source>The number %1 is too large or too small to use.</source>
        <translation>數值 %1 太大或太小，無法使用。</translation>
    </message>
    <message>
        <source>The file nests deeper than %1 levels; it is not a field or project file.</source>
        <translation>檔案巢狀層數超過 %1 層；這不是田區或專案檔案。</translation>
    </message>
    <message>
        <source>The file holds more than %1 values; it is too large to be a field or project file.</source>
        <translation>檔案含有超過 %1 個值；太大，不可能是田區或專案檔案。</translation>
    </message>
    <message>
        <source>The file says it uses version %1 of the Furrow format, which does not exist; expected a whole number from 1.</source>
        <translation>檔案註明使用 Furrow 格式第 %1 版，但此版本不存在；應為從 1 起的整數。</translation>
    </message>
    <message>
        <source>The field has %1 corners, more than the %2 Furrow can plan; simplify the boundary.</source>
        <translation>田區有 %1 個節點，超過 Furrow 可規劃的 %2 個；請簡化邊界。</translation>
    </message>
    <message numerus="yes">
        <source>Reading stopped after %n problems.</source>
        <translation>
            <numerusform>發現 %n 個問題後停止讀取。</numerusform>
        </translation>
    </message>
    <message>
        <source>The GeoJSON file holds no polygon; a field needs a Polygon or MultiPolygon.</source>
        <translation>GeoJSON 檔案中沒有多邊形；田區需要 Polygon 或 MultiPolygon。</translation>
    </message>
    <message>
        <source>Unknown problem.</source>
        <translation>未知的問題。</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 的 %2</translation>
    </message>
    <message>
        <source>error</source>
        <translation>錯誤</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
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
        <translation>U 形轉彎</translation>
    </message>
    <message>
        <source>reverse (▽) turn</source>
        <translation>倒車（▽）轉彎</translation>
    </message>
    <message>
        <source>figure-8 turn</source>
        <translation>8 字形轉彎</translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation>Ω 形轉彎</translation>
    </message>
    <message>
        <source>L turn</source>
        <translation>L 形轉彎</translation>
    </message>
    <message>
        <source>Δ turn</source>
        <translation>Δ 形轉彎</translation>
    </message>
    <message>
        <source>α turn</source>
        <translation>α 形轉彎</translation>
    </message>
    <message>
        <source>outer-corner turn</source>
        <translation>外角轉彎</translation>
    </message>
    <message>
        <source>oblong pear-shaped turn</source>
        <translation>長梨形轉彎</translation>
    </message>
    <message>
        <source>shortened pear-shaped turn</source>
        <translation>短梨形轉彎</translation>
    </message>
    <message>
        <source>eight-shaped turn</source>
        <translation>拖曳式 8 字形轉彎</translation>
    </message>
    <message>
        <source>“%1” turn</source>
        <translation>「%1」轉彎</translation>
    </message>
    <message>
        <source>exterior angle of the corner</source>
        <translation>節點外角</translation>
    </message>
    <message>
        <source>offset between the pass ends</source>
        <translation>迴路端點偏移</translation>
    </message>
    <message>
        <source>The %1 needs a pass spacing of at least %2; it is %3.</source>
        <translation>%1需要至少 %2 的迴路間距；目前為 %3。</translation>
    </message>
    <message>
        <source>The %1 works only with a pass spacing of at most %2; it is %3.</source>
        <translation>%1只適用於不超過 %2 的迴路間距；目前為 %3。</translation>
    </message>
    <message>
        <source>At a headland angle of %1 the %2 works only with a kinematic length of at most %3; it is %4.</source>
        <translation>頭地夾角為 %1 時，%2只適用於不超過 %3 的運動學長度；目前為 %4。</translation>
    </message>
    <message>
        <source>The %1 needs a turning radius of at least the kinematic length, %2; the radius is %3.</source>
        <translation>%1的迴轉半徑至少須等於運動學長度 %2；目前半徑為 %3。</translation>
    </message>
    <message>
        <source>The %1 is not built by the %2 turn builder.</source>
        <translation>「%2」轉彎產生器無法產生%1。</translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and at most %3.</source>
        <translation>「%1」為 %2；必須大於 0° 且不超過 %3。</translation>
    </message>
    <message>
        <source>The %1 is %2; its size must be more than 0° and less than %3.</source>
        <translation>「%1」為 %2；必須大於 0° 且小於 %3。</translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes.</source>
        <translation>「%1」為 %2 時，田區中沒有剩餘部分可用迴路作業。</translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); make the headland wider.</source>
        <translation>在第 %2 條迴路末端，%1 的頭地容納不下任何轉彎（已嘗試：%3）；請加寬頭地。</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven at turn %2 inside the field; used %3 there.</source>
        <translation type="vanished">所選轉彎（%1）無法在田區內完成第 %2 次轉彎；該處改用%3。</translation>
    </message>
    <message>
        <source>A move between two parts of the plan leaves the field by %1.</source>
        <translation type="vanished">規劃中兩部分之間的移動超出田區 %1。</translation>
    </message>
    <message>
        <source>No headland up to %1 fits every turn of this plan; choose the turns or the headland by hand.</source>
        <translation>寬度在 %1 以內的頭地都無法容納此規劃的所有轉彎；請手動選擇轉彎方式或頭地寬度。</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven at some pass ends (it does not fit or the passes are too far apart for it); %2 is used there.</source>
        <translation>所選的轉彎（%1）在部分迴路末端無法執行（容納不下，或迴路間距太大）；這些地方改用%2。</translation>
    </message>
    <message>
        <source>The chosen turn (%1) cannot be driven inside the field at a corner of loop %2; %3 is used there.</source>
        <translation>所選的轉彎（%1）在第 %2 圈的一個角落無法在田區內執行；該處改用%3。</translation>
    </message>
    <message>
        <source>The machine cannot move between two parts of the plan without leaving the field (its turning radius is too large for the room there); try another start node, direction or headland.</source>
        <translation>機具無法在不離開田區的情況下於規劃的兩個區段之間移動（迴轉半徑對該處空間而言太大）；請嘗試其他起始節點、方向或頭地。</translation>
    </message>
    <message>
        <source>Loop %1 turns by %2 at one corner, too sharp for a turning radius of %3: no turn stays inside the field there.</source>
        <translation>第 %1 圈在一個角落轉向 %2，對迴轉半徑 %3 而言太急：該處沒有任何轉彎能留在田區內。</translation>
    </message>
    <message>
        <source>Internal planner error (%1, by %2); please report it with this field.</source>
        <translation>規劃器內部錯誤（%1，差 %2）；請連同此田區一併回報。</translation>
    </message>
</context>
<context>
    <name>furrow::FieldView</name>
    <message>
        <source>Field view</source>
        <translation>田區檢視</translation>
    </message>
    <message>
        <source>No field yet.
Open a field (.csv, .geojson) or a project (.furrow) with File ▸ Open.</source>
        <translation>尚無田區。
請用「檔案 ▸ 開啟」開啟田區（.csv、.geojson）或專案（.furrow）。</translation>
    </message>
</context>
<context>
    <name>furrow::MainWindow</name>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json);;Furrow projects (*.furrow);;Fields (*.csv *.geojson *.json);;All files (*)</source>
        <translation>專案與田區 (*.furrow *.csv *.geojson *.json);;Furrow 專案 (*.furrow);;田區 (*.csv *.geojson *.json);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>開啟(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a project (.furrow) or a field (.csv, .geojson)</source>
        <translation>開啟專案（.furrow）或田區（.csv、.geojson）</translation>
    </message>
    <message>
        <source>Open &amp;Example</source>
        <translation>開啟範例(&amp;E)</translation>
    </message>
    <message>
        <source>Open the hexagonal field of Shieh (1993), Table 1</source>
        <translation>開啟謝志誠（1993）表 1 的六邊形田區</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>結束(&amp;Q)</translation>
    </message>
    <message>
        <source>Quit Furrow</source>
        <translation>結束 Furrow</translation>
    </message>
    <message>
        <source>&amp;Fit Field</source>
        <translation>顯示整個田區(&amp;F)</translation>
    </message>
    <message>
        <source>Show the whole field (or double-click the field)</source>
        <translation>顯示整個田區（或在田區上按兩下）</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>縮小(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;About Furrow</source>
        <translation>關於 Furrow(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>關於 &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>檔案(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>檢視(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>說明(&amp;H)</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 公尺，y %2 公尺</translation>
    </message>
    <message>
        <source>Open Project or Field</source>
        <translation>開啟專案或田區</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已開啟 %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (see the details).</source>
        <translation>
            <numerusform>…還有 %n 項（請見詳細資訊）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Opened with Warnings</source>
        <translation>已開啟，但有警告</translation>
    </message>
    <message>
        <source>“%1” was opened, but:</source>
        <translation>已開啟「%1」，但是：</translation>
    </message>
    <message>
        <source>Cannot Open File</source>
        <translation>無法開啟檔案</translation>
    </message>
    <message>
        <source>“%1” cannot be opened.</source>
        <translation>無法開啟「%1」。</translation>
    </message>
    <message>
        <source>“%1” cannot be opened:</source>
        <translation>無法開啟「%1」：</translation>
    </message>
    <message>
        <source>The current project was kept.</source>
        <translation>目前的專案保持不變。</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Furrow %1&lt;/h3&gt;&lt;p&gt;Tillage path planning for tractors: headlands, passes and turns.&lt;/p&gt;&lt;p&gt;Furrow builds on two papers:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;%2&lt;/li&gt;&lt;li&gt;%3&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Furrow is free software: you can redistribute it and/or modify it under the terms of the GNU General Public License as published by the Free Software Foundation, either version 3 of the License, or (at your option) any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Furrow %1&lt;/h3&gt;&lt;p&gt;曳引機整地作業路徑規劃：頭地、迴路與調頭轉彎。&lt;/p&gt;&lt;p&gt;Furrow 以兩篇論文為基礎：&lt;/p&gt;&lt;ul&gt;&lt;li&gt;%2&lt;/li&gt;&lt;li&gt;%3&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Furrow 是自由軟體：您可以依照自由軟體基金會發布的 GNU 通用公共授權條款第 3 版，或（依您的選擇）任何更新的版本（GPL-3.0-or-later），重新散布及／或修改本程式。本程式不提供任何擔保。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About Furrow</source>
        <translation>關於 Furrow</translation>
    </message>
    <message>
        <source>%1[*] — Furrow</source>
        <translation>%1[*] — Furrow</translation>
    </message>
    <message>
        <source>Wheel: zoom around the cursor · drag: pan · double-click: whole field</source>
        <translation>滾輪：以游標為中心縮放 · 拖曳：平移 · 按兩下：顯示整個田區</translation>
    </message>
    <message>
        <source>Show &amp;Path</source>
        <translation>顯示路徑(&amp;P)</translation>
    </message>
    <message>
        <source>Draw the planned path and the unworked areas on the field</source>
        <translation>在田區上繪製規劃路徑與未作業區域</translation>
    </message>
    <message>
        <source>Plan &amp;Figures</source>
        <translation>規劃數據(&amp;F)</translation>
    </message>
    <message>
        <source>Show or hide the plan&apos;s figures</source>
        <translation>顯示或隱藏規劃數據</translation>
    </message>
    <message>
        <source>Plan Figures</source>
        <translation>規劃數據</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>規劃中…</translation>
    </message>
    <message>
        <source>This project cannot be planned; the plan&apos;s figures say why.</source>
        <translation>此專案無法規劃；原因請見規劃數據。</translation>
    </message>
</context>
<context>
    <name>furrow::ProjectDocument</name>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
</context>
<context>
    <name>furrow::StatisticsPanel</name>
    <message>
        <source>Figure</source>
        <translation>項目</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>數值</translation>
    </message>
    <message>
        <source>Plan figures</source>
        <translation>規劃數據</translation>
    </message>
    <message>
        <source>%1 m (%2 km)</source>
        <translation>%1 公尺（%2 公里）</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1（%2 秒）</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>Corners cut by L turns</source>
        <translation>L 形轉彎切過的角落</translation>
    </message>
    <message>
        <source>Corner tips</source>
        <translation>角落尖端</translation>
    </message>
    <message>
        <source>Corner slivers</source>
        <translation>角落狹條</translation>
    </message>
    <message>
        <source>Strip past the last pass</source>
        <translation>最後一條迴路外的條帶</translation>
    </message>
    <message>
        <source>Centre too tight for loops</source>
        <translation>中央太窄無法再繞圈</translation>
    </message>
    <message>
        <source>Unexplained gaps</source>
        <translation>無法解釋的缺口</translation>
    </message>
    <message>
        <source>Other gaps</source>
        <translation>其他缺口</translation>
    </message>
    <message>
        <source>An L turn cuts the corner of the field (Shieh 1993 uses it only when asked for).</source>
        <translation>L 形轉彎切過田區角落（Shieh 1993 僅在指定時使用）。</translation>
    </message>
    <message>
        <source>The tip of a field corner that the outermost loop&apos;s corner turns do not reach.</source>
        <translation>最外圈的角落轉彎到不了的田區角落尖端。</translation>
    </message>
    <message>
        <source>The outer corner of a swath that the overshoot of an α or Δ turn does not reach.</source>
        <translation>α 或 Δ 形轉彎的前衝到不了的作業帶外角。</translation>
    </message>
    <message>
        <source>Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond the last pass is left (see “cover remainder” in the plan settings).</source>
        <translation>規則 7 讓迴路在距最遠節點不到一個間距處結束；最後一條迴路外的條帶未作業（見規劃設定中的「作業剩餘部分」）。</translation>
    </message>
    <message>
        <source>Inside the innermost loop the machine can turn in.</source>
        <translation>機具能轉彎的最內圈以內的區域。</translation>
    </message>
    <message>
        <source>A gap the planner did not mean to leave; please report it with this field.</source>
        <translation>規劃器不應留下的缺口；請連同此田區一併回報。</translation>
    </message>
    <message>
        <source>Path and time (Shieh 1993)</source>
        <translation>路徑與時間（Shieh 1993）</translation>
    </message>
    <message>
        <source>Net working path</source>
        <translation>淨作業路徑</translation>
    </message>
    <message>
        <source>Net working time</source>
        <translation>淨作業時間</translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation>轉彎路徑</translation>
    </message>
    <message>
        <source>Turning time (with gear shifts)</source>
        <translation>轉彎時間（含換檔）</translation>
    </message>
    <message>
        <source>Total time</source>
        <translation>總時間</translation>
    </message>
    <message>
        <source>Field efficiency (net / total time)</source>
        <translation>田間效率（淨作業／總時間）</translation>
    </message>
    <message>
        <source>Driving</source>
        <translation>行駛</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>迴路數</translation>
    </message>
    <message>
        <source>Headland loops</source>
        <translation>繞圈數</translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation>頭地寬度</translation>
    </message>
    <message>
        <source>Band of loops</source>
        <translation>繞圈帶寬度</translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation>倒車</translation>
    </message>
    <message>
        <source>Gear shifts</source>
        <translation>換檔次數</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>轉彎數</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面積</translation>
    </message>
    <message>
        <source>Field area</source>
        <translation>田區面積</translation>
    </message>
    <message>
        <source>Worked area</source>
        <translation>已作業面積</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>覆蓋率</translation>
    </message>
    <message>
        <source>Worked twice or more</source>
        <translation>重複作業面積</translation>
    </message>
    <message>
        <source>Unworked area</source>
        <translation>未作業面積</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n place(s))</source>
        <translation>
            <numerusform>%1（%n 處）</numerusform>
        </translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Planning… The figures below are of the previous plan.</source>
        <translation>規劃中…下列數據屬於先前的規劃。</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>規劃中…</translation>
    </message>
    <message>
        <source>This project cannot be planned: %1</source>
        <translation>此專案無法規劃：%1</translation>
    </message>
    <message>
        <source>The figures below are of the last plan that could be made.</source>
        <translation>下列數據屬於最後一次成功的規劃。</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>尚無規劃。</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Furrow plans the tillage path of a tractor in a field.</source>
        <translation>Furrow 規劃曳引機在田區中的整地作業路徑。</translation>
    </message>
    <message>
        <source>A project (.furrow) or a field (.csv, .geojson) to open.</source>
        <translation>要開啟的專案（.furrow）或田區（.csv、.geojson）。</translation>
    </message>
</context>
</TS>
