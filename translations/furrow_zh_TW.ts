<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>CornerEdits</name>
    <message>
        <source>Insert corner %1</source>
        <translation>插入節點 %1</translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation>刪除節點 %1</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s)</source>
        <translation>
            <numerusform>刪除 %n 個節點</numerusform>
        </translation>
    </message>
    <message>
        <source>Start at corner %1</source>
        <translation>從節點 %1 開始</translation>
    </message>
</context>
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
    <message>
        <source>machine&apos;s swept envelope</source>
        <translation>機具掃掠範圍</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>障礙物 %1</translation>
    </message>
    <message>
        <source>obstacle (not worked)</source>
        <translation>障礙物（不作業）</translation>
    </message>
    <message>
        <source>obstacle&apos;s safety margin</source>
        <translation>障礙物的安全距離</translation>
    </message>
    <message numerus="yes">
        <source>%1 net, %n obstacle(s)</source>
        <translation>
            <numerusform>淨面積 %1，%n 個障礙物</numerusform>
        </translation>
    </message>
    <message>
        <source>convex cell (its number: the driving order)</source>
        <translation>凸區塊（編號：行駛順序）</translation>
    </message>
</context>
<context>
    <name>FurrowCli</name>
    <message>
        <source>unknown command “%1”; try furrow-cli --help</source>
        <translation>未知的命令「%1」；請試試 furrow-cli --help</translation>
    </message>
    <message>
        <source>%1 takes no value</source>
        <translation>%1 不接受值</translation>
    </message>
    <message>
        <source>%1 needs a value</source>
        <translation>%1 需要一個值</translation>
    </message>
    <message>
        <source>unknown option %1</source>
        <translation>未知的選項 %1</translation>
    </message>
    <message>
        <source>%1 expects a number (with a decimal point), not “%2”</source>
        <translation>%1 需要數字（小數請用小數點），而非「%2」</translation>
    </message>
    <message>
        <source>%1 expects a whole number, not “%2”</source>
        <translation>%1 需要整數，而非「%2」</translation>
    </message>
    <message>
        <source>unknown preset “%1”; known presets: %2</source>
        <translation>未知的預設集「%1」；已知的預設集：%2</translation>
    </message>
    <message>
        <source>--hitch expects one of %1, not “%2”</source>
        <translation>--hitch 需要 %1 其中之一，而非「%2」</translation>
    </message>
    <message>
        <source>validate needs at least one file; try furrow-cli validate --help</source>
        <translation>validate 至少需要一個檔案；請試試 furrow-cli validate --help</translation>
    </message>
    <message>
        <source>without a name</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1: OK (field %2, %3 corners, %4 ha)</source>
        <translation>%1: OK（田區：%2，%3 個節點，%4 公頃）</translation>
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
        <translation>用法：furrow-cli turns [OPTIONS] --alpha FROM:TO:STEP

輸出 CSV：每個頭地夾角 α 與轉彎庫中的每一種轉彎各佔一列，內容包括曲線段、
直線段與倒車段、長度、換檔次數、所需的最小頭地、迴路數 k（使 k·B ≥ 該最小值
的最小整數）、實際頭地 k·B 與時間。無法以此機具產生的轉彎，feasible=0 且數值
留空；原因每種轉彎只輸出一次到 stderr。

  --alpha FROM:TO:STEP  頭地夾角（度），例如 20:90:10（或單一角度，60）；
                        每個角度都須在 [-90, 90] 之內且不為 0。α 為頭地邊界
                        與迴路之間的夾角（矩形田區為 90）；α 為負值時轉彎
                        左右鏡射。
  --preset NAME         以預設集為起點（shieh1993、trendafilov2018）；
                        預設為 trendafilov2018
  --implement-width M   作業寬度 B
  --kinematic-length M  拖曳式機組的運動學長度 l_a
  --radius M            迴轉半徑 R
  --spacing M           相鄰迴路的間距 s
  --curve-speed KMH     轉彎圓弧段的速度
  --straight-speed KMH  轉彎前進直線段的速度
  --reverse-speed KMH   倒車速度
  --shift-time S        前進與倒車之間一次換檔的時間
  另有：--tractor-length M、--tractor-width M、--forward-speed KMH、--turn-speed KMH、
        --implement-offset M、--hitch mounted|trailed
  --help                顯示此說明

各種轉彎如何使用 α：
  u、reverse、figure8、omega（迴路端轉彎，Shieh 1993）：兩條迴路與傾斜 α 的
    邊界相交，因此兩端相距 s/tan α；較短的一邊以這段直線延長（規則 5）。
    α 為 90 時即為直角的轉彎。
  l、delta、alpha、outer_corner（角落轉彎，Shieh 1993）：以繞圈角落的外角
    φ = α 建構；α 為 90 時即為 Shieh 的 90 度角落。
  oblong_pear、shortened_pear、eight（拖曳式機組，Trendafilov 2018）：在 α 下
    計算兩個方向（左與右）；其餘轉彎左右互為鏡像，方向欄為 &apos;any&apos;。

欄位：alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,
headland_min_m,passes,headland_m,time_s,feasible（長度單位 m，時間單位 s，C 地區設定）。

結束狀態：0 成功，2 選項或機具無效。
</translation>
    </message>
    <message>
        <source>--alpha expects FROM:TO:STEP in degrees (for example 20:90:10) or one angle, not “%1”</source>
        <translation>--alpha 需要以度為單位的 FROM:TO:STEP（例如 20:90:10）或單一角度，而非「%1」</translation>
    </message>
    <message>
        <source>--alpha: the step must be greater than 0; it is %1</source>
        <translation>--alpha：STEP 必須大於 0；目前為 %1</translation>
    </message>
    <message>
        <source>--alpha: FROM (%1) is greater than TO (%2)</source>
        <translation>--alpha：FROM（%1）大於 TO（%2）</translation>
    </message>
    <message>
        <source>--alpha: headland angles lie between -90 and 90 degrees; %1:%2 goes beyond</source>
        <translation>--alpha：頭地夾角介於 -90 與 90 度之間；%1:%2 超出此範圍</translation>
    </message>
    <message>
        <source>--alpha: %1 gives %2 angles; at most %3 are allowed</source>
        <translation>--alpha：%1 產生 %2 個角度；最多只允許 %3 個</translation>
    </message>
    <message>
        <source>--alpha: %1 includes 0, which is not a headland angle (the passes would run along the boundary); leave it out, e.g. -90:-10:10 and 10:90:10</source>
        <translation>--alpha：%1 包含 0，但 0 不是頭地夾角（迴路會沿著邊界行進）；請排除 0，例如分成 -90:-10:10 與 10:90:10</translation>
    </message>
    <message>
        <source>turns takes no file or other argument: “%1”; try furrow-cli turns --help</source>
        <translation>turns 不接受檔案或其他引數：「%1」；請試試 furrow-cli turns --help</translation>
    </message>
    <message>
        <source>turns needs --alpha FROM:TO:STEP (degrees); try furrow-cli turns --help</source>
        <translation>turns 需要 --alpha FROM:TO:STEP（度）；請試試 furrow-cli turns --help</translation>
    </message>
    <message>
        <source>%1 %2 is not feasible (first at α = %3°): %4</source>
        <translation>%1 %2 無法執行（最早於 α = %3°）：%4</translation>
    </message>
    <message>
        <source>%1 expects one of %2, not “%3”</source>
        <translation>%1 需要 %2 其中之一，而非「%3」</translation>
    </message>
    <message>
        <source>%1 expects metres or “auto”, not “%2”</source>
        <translation>%1 需要公尺數或「auto」，而非「%2」</translation>
    </message>
    <message>
        <source>plan takes one project file; got %1 files</source>
        <translation>plan 只接受一個專案檔案；卻收到 %1 個檔案</translation>
    </message>
    <message>
        <source>plan needs a field: give a project file or --field FILE</source>
        <translation>plan 需要田區：請提供專案檔案或 --field FILE</translation>
    </message>
    <message>
        <source>--direction expects edge, auto or an angle in degrees, not “%1”</source>
        <translation>--direction 需要 edge、auto 或以度為單位的角度，而非「%1」</translation>
    </message>
    <message>
        <source>--cover-remainder expects yes or no, not “%1”</source>
        <translation>--cover-remainder 需要 yes 或 no，而非「%1」</translation>
    </message>
    <message>
        <source>--summary expects json, not “%1”</source>
        <translation>--summary 需要 json，而非「%1」</translation>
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
        <translation>用法：furrow-cli COMMAND [OPTIONS]

規劃曳引機在田區中的整地作業路徑（Shieh 1993、Trendafilov 2018）。

命令：
  validate FILE...   檢查田區（.csv .geojson .shp .gpkg .kml .gml .xml）與專案
                     （.furrow）；列出每個問題，任一檔案有錯誤時以 2 結束
  turns              以 CSV 列出一段頭地夾角範圍內的每一種頭地轉彎
                     （furrow-cli turns --help）
  plan               規劃田區上的路徑（furrow-cli plan --help）
  import FILE        將 GIS 檔案（Shapefile、GeoPackage、KML、GML、GeoJSON）中的
                     田區匯入為專案（furrow-cli import --help）
  batch FILE...      一次規劃多個專案或田區，並輸出成一個摘要 CSV
                     （furrow-cli batch --help）

選項：
  --help             顯示此說明
  --version          顯示版本

結束狀態：0 成功，2 輸入無效，1 其他失敗。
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
        <translation>用法：furrow-cli validate FILE...

檢查田區檔案（.csv：x,y 以公尺為單位；.geojson 或 .json：WGS 84 經度／
緯度；.shp、.gpkg、.kml、.gml：含一個多邊形；ISOXML TASKDATA.XML）與專案
（.furrow）。每個問題都輸出到標準錯誤，格式為
FILE:LINE:COLUMN 的 JSON-PATH: 錯誤|警告: MESSAGE；有效的檔案則在標準輸出
印出一行 FILE: OK（田區：NAME，N 個節點，AREA 公頃）。

選項：
  --help   顯示此說明

結束狀態：所有檔案都有效時（可有警告）為 0，任一檔案有錯誤時為 2。
</translation>
    </message>
    <message>
        <source>--reference expects LONGITUDE,LATITUDE in degrees, not “%1”</source>
        <translation>--reference 需要以度為單位的 LONGITUDE,LATITUDE（經度,緯度），而非「%1」</translation>
    </message>
    <message>
        <source>%1 expects a length of 0 m or more, not %2</source>
        <translation>%1 需要 0 公尺以上的長度，而非 %2</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>「%1」</translation>
    </message>
    <message>
        <source>no coordinate reference system</source>
        <translation>無座標參考系統</translation>
    </message>
    <message numerus="yes">
        <source>layer “%1” (%2): %n polygons</source>
        <translation>
            <numerusform>圖層「%1」（%2）：%n 個多邊形</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation>%1 公頃</translation>
    </message>
    <message>
        <source>area unknown</source>
        <translation>面積未知</translation>
    </message>
    <message>
        <source>  feature %1: %2, %3, %4 corners, %5</source>
        <translation>  圖徵 %1：%2，%3，%4 個節點，%5</translation>
    </message>
    <message>
        <source>(only the first %1 polygons are listed)</source>
        <translation>（僅列出前 %1 個多邊形）</translation>
    </message>
    <message>
        <source>import needs one GIS file; try furrow-cli import --help</source>
        <translation>import 需要一個 GIS 檔案；請試試 furrow-cli import --help</translation>
    </message>
    <message>
        <source>import needs the project to write: -o FIELD.furrow</source>
        <translation>import 需要指定要寫入的專案：-o FIELD.furrow</translation>
    </message>
    <message>
        <source>--feature counts from 1, not %1</source>
        <translation>--feature 從 1 起算，而非 %1</translation>
    </message>
    <message>
        <source>%1, layer “%2”, feature %3 (%4)</source>
        <translation>%1，圖層「%2」，圖徵 %3（%4）</translation>
    </message>
    <message>
        <source>furrow-cli: %1: not imported</source>
        <translation>furrow-cli: %1: 未匯入</translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3 (%4): %5 corners, %6 ha written to %7</source>
        <translation>%1: 圖層「%2」，圖徵 %3（%4）：%5 個節點，%6 公頃，已寫入 %7</translation>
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
        <translation>用法：furrow-cli batch PROJECT_OR_FIELD... --summary-csv FILE [OPTIONS]

同時規劃所給的每個專案（.furrow）或田區檔案（validate 可開啟的檔案，以
shieh1993 的機具與規劃進行規劃），並寫出一個摘要 CSV，依所給順序每個輸入一列：
檔案（name）、plan --summary json 的各鍵、轉彎次數 turns_&lt;name&gt;，以及最後一欄
problem，說明該輸入未能規劃的原因。無法讀取或規劃的輸入不會中斷其他輸入。
進度輸出到標準錯誤，接著列出發現的每個問題。

  --summary-csv FILE  摘要（RFC 4180、CRLF、C 地區設定）；必要
  --threads N         同時規劃的輸入數目（預設：每個處理器一個）
  --report-dir DIR    另將每個已規劃輸入的 PDF 報表寫到此處，依其檔名存為
                      STEM.pdf（同一 STEM 的第二個為 STEM-2.pdf）；資料夾不存在
                      時會自動建立（需要桌面程式庫）
  --paper a4|letter   報表的紙張（預設 a4）
  --help              顯示此說明

結束狀態：所有輸入都已規劃時為 0；任一輸入未能規劃（CSV 仍會寫出），或 CSV
或報表無法寫入時為 2。
</translation>
    </message>
    <message>
        <source>the report %1 could not be written</source>
        <translation>無法寫入報表 %1</translation>
    </message>
    <message>
        <source>reports %1 / %2</source>
        <translation>報表 %1 / %2</translation>
    </message>
    <message>
        <source>batch needs at least one project or field file; try furrow-cli batch --help</source>
        <translation>batch 至少需要一個專案或田區檔案；請試試 furrow-cli batch --help</translation>
    </message>
    <message>
        <source>batch needs --summary-csv FILE for its results</source>
        <translation>batch 需要 --summary-csv FILE 來存放結果</translation>
    </message>
    <message>
        <source>--paper expects a4 or letter, not “%1”</source>
        <translation>--paper 需要 a4 或 letter，而非「%1」</translation>
    </message>
    <message>
        <source>--report-dir needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation>--report-dir 需要以桌面程式庫建置的 furrow-cli（FURROW_BUILD_GUI）</translation>
    </message>
    <message>
        <source>%1: error: the report folder cannot be made: %2</source>
        <translation>%1: 錯誤: 無法建立報表資料夾：%2</translation>
    </message>
    <message>
        <source>--threads expects at least 1, not %1</source>
        <translation>--threads 至少需要 1，而非 %1</translation>
    </message>
    <message>
        <source>planned %1 / %2</source>
        <translation>已規劃 %1 / %2</translation>
    </message>
    <message>
        <source>--report-pdf needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)</source>
        <translation>--report-pdf 需要以桌面程式庫建置的 furrow-cli（FURROW_BUILD_GUI）</translation>
    </message>
    <message>
        <source>--holes expects obstacles or refuse, not “%1”</source>
        <translation>--holes 需要 obstacles 或 refuse，而非「%1」</translation>
    </message>
    <message>
        <source>--part counts from 1, not %1</source>
        <translation>--part 從 1 起算，不是 %1</translation>
    </message>
    <message>
        <source>furrow-cli: --partfield expects a position from 1 to %1 or a partfield&apos;s designator</source>
        <translation>furrow-cli：--partfield 需要 1 到 %1 的位置或田塊代號</translation>
    </message>
    <message>
        <source>furrow-cli: choose the part to plan with --part N, from 1 to %1</source>
        <translation>furrow-cli：請以 --part N 選擇要規劃的部分，從 1 到 %1</translation>
    </message>
    <message>
        <source>furrow-cli: --part expects a part from 1 to %1</source>
        <translation>furrow-cli：--part 需要 1 到 %1 的部分</translation>
    </message>
    <message>
        <source>--partfield expects a position from 1 or a partfield&apos;s designator</source>
        <translation>--partfield 需要從 1 起算的位置或田塊代號</translation>
    </message>
    <message>
        <source>--partfield counts from 1, not %1</source>
        <translation>--partfield 從 1 起算，不是 %1</translation>
    </message>
    <message>
        <source>%1 chooses within the --field file; give --field FILE</source>
        <translation>%1 是在 --field 檔案中選擇；請指定 --field FILE</translation>
    </message>
    <message>
        <source>--part chooses a part of a multipolygon in a GeoJSON or GIS file; an ISOXML file&apos;s partfield is chosen with --partfield</source>
        <translation>--part 選擇 GeoJSON 或 GIS 檔案中多重多邊形的部分；ISOXML 檔案的田塊以 --partfield 選擇</translation>
    </message>
    <message>
        <source>--partfield chooses a partfield of an ISOXML file (.xml)</source>
        <translation>--partfield 選擇 ISOXML 檔案（.xml）中的田塊</translation>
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
        <translation>用法：furrow-cli import FILE [OPTIONS] -o FIELD.furrow

透過 GDAL/OGR 從 GIS 向量檔讀取田區：Shapefile（.shp）、GeoPackage（.gpkg）、
KML、GML 或 GeoJSON，可為任何座標參考系統，並以預設的機具與規劃（Shieh 1993
預設集）寫成專案。未註明座標參考系統的圖層會被拒絕。以 GPS 記錄的邊界會經過
簡化；凹陷在凸包容許值以內時，改為規劃其凸包，並回報因此增加的面積；更深的
凹陷則視為田區本身的形狀而保留（非凸的田區會分成多個凸區塊規劃）。多邊形的
孔洞即為其障礙物。多重多邊形的每個部分都是獨立的田區：以 --part 選擇
其一（未指定時，含多個部分的多重多邊形會被拒絕）。

  --list                 列出各圖層及其多邊形圖徵；不寫出任何檔案
  --layer NAME           含有該田區的圖層
  --feature N            該圖層中的圖徵，依 --list 所示從 1 起算
                         （預設：該圖層或檔案中唯一的多邊形）
  --part N               多重多邊形圖徵的部分，依 --list 所示從 1 起算
  --simplify M           在 M 公尺的容許誤差內簡化邊界（預設 0.1；0 保留
                         所有節點）
  --convex-tolerance M   凹陷深度不超過 M 公尺時規劃凸包
                         （預設 0.5；0 保留所有凹陷）
  --holes obstacles|refuse  多邊形的孔洞成為田區的障礙物，規劃時繞過（預設），
                         或拒絕該圖徵
  -o, --output FILE      要寫入的專案（以原子方式寫入）
  --help                 顯示此說明

結束狀態：0 成功；檔案、圖徵或選項被拒絕時為 2。
</translation>
    </message>
    <message>
        <source>    part %1 of %2: %3 corners, %4</source>
        <translation>    第 %1 部分（共 %2 個）：%3 個節點，%4</translation>
    </message>
    <message>
        <source>%1: layer “%2”, feature %3, part %4 of %5 (%6): %7 corners, %8 ha written to %9</source>
        <translation>%1：圖層「%2」，圖徵 %3，第 %4 部分（共 %5 個）（%6）：%7 個節點，%8 公頃，已寫入 %9</translation>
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
        <translation>用法：furrow-cli plan [PROJECT.furrow] [OPTIONS]

規劃曳引機在田區上的路徑：頭地繞圈、迴路與每一次轉彎
（Shieh 1993；Trendafilov 2018 的拖曳式轉彎依各迴路末端自身的夾角）。
非凸或含障礙物的田區，會分成多個凸區塊規劃，並以區塊間移動相連。
未指定專案時，機具與規劃取自 --preset（預設為 shieh1993）。

  --field FILE               田區：.csv（x,y 以公尺為單位）、.geojson、含一個
                             多邊形的 GIS 檔案（.shp .gpkg .kml .gml；多個時請用
                             furrow-cli import）或 ISOXML TASKDATA.XML（取其第一個
                             田塊，或 --partfield 指定的田塊）
  --part N                   田區檔案中多重多邊形的部分，從 1 起算：每個部分
                             都是獨立的田區，單獨規劃
  --partfield N|NAME         要規劃的 ISOXML 田塊：在檔案中的位置（從 1 起算）
                             或其代號
  --holes obstacles|refuse   田區檔案中的孔洞成為其障礙物（預設），或拒絕該檔案
  --preset NAME              shieh1993 或 trendafilov2018：機具與規劃設定
  --method continuous|return
  --headland M|auto          來回耕法：頭地寬度；auto = 能容納所有選定轉彎的最小
                             k·B；連續耕法：環繞中央來回耕區域的繞圈帶寬度
                             （auto：只繞圈）
  --zones LIST               每個區塊一種耕法：gathering,casting,sequencing
  --start-node N             繞行起始的節點（從 1 起算）
  --continuous-turns any|l|delta|alpha
  --return-turns any|u|reverse|figure8|omega|oblong_pear|shortened_pear|eight
  --policy paper|fastest     Shieh 的規則，或可容納的最快轉彎
  --direction edge|auto|DEG  迴路沿節點 1→2、最快的方向，或指定角度
  --cell-directions field|per_cell
                             在切成凸區塊規劃的田區（非凸或有障礙物）：每個區塊的
                             作業行程都沿計畫的方向（預設），或各區塊沿最適合它的
                             方向；對沒有障礙物的凸田區沒有影響
                             （摘要：cell_directions）
  --cover-remainder yes|no   以多一條迴路作業 Shieh 規則 7 留下的條帶
                             （預設 yes；shieh1993 預設集：no，同表 1）
  --boundary hard|soft       hard：轉彎時整部機具（曳引機與作業機）都留在田區內
                             （無法做到時會以警告指出位置）；soft（預設）：
                             可通行的邊界（如農路），只有路徑保持在田區內，
                             轉彎時可越過邊界
  --boundary-margin M        沿邊界保持淨空的條帶寬度，公尺（預設 0）
                             （摘要：boundary、boundary_margin_m，以及
                             boundary_excursion_m，即機具超出邊界的距離）
  --summary json             將規劃數據輸出為一個 JSON 物件
  --path-csv FILE            寫出路徑：x_m,y_m,heading_deg,kind,gear,piece
  --summary-csv FILE         將摘要寫成 CSV：一個 name 欄、--summary json 的各鍵，
                             以及轉彎次數 turns_&lt;name&gt;
  --pass-csv FILE            每條迴路寫出一列：長度，以及兩端的頭地夾角、轉彎
                             與其長度、時間及原因；分區塊規劃時另含迴路所屬區塊
  --cells-csv FILE           分區塊規劃的田區，每個凸區塊寫出一列：順序、方法、
                             頭地、面積、迴路、轉彎、環繞圈、長度、時間、通往
                             它的區塊間移動及其方向（整塊規劃的田區：只有標題列）
                             （CSV 檔案：RFC 4180、CRLF、C 地區設定）
  --report-pdf FILE          將規劃報表寫成 PDF：地圖、輸入參數、數據、各迴路
                             表格與圖表（--paper a4|letter）
  --isoxml DIR               寫出 DIR/TASKDATA.XML（ISO 11783-10 v4.3）供曳引機
                             終端使用：邊界、頭地，每條迴路一條導引線
  --kml FILE                 將邊界、頭地、迴路、轉彎與路徑寫成具樣式的地標，
                             供 Google Earth 使用（以局部公尺座標繪製的田區需要
                             --reference）
  --geojson FILE             同上，寫成含屬性的 GeoJSON FeatureCollection
                             （kind、pass、turn、length_m、time_s；WGS 84，或在
                             局部 CRS 下使用田區本身的公尺座標）
  --shapefile DIR|FILE.shp   同上，每個圖層一個 Shapefile：DIR/boundary.shp、
                             headland、passes、turns、path；或 FILE_boundary.shp、...
  --gpkg FILE                同上，寫成 GeoPackage，每種類型一個圖層
  --reference LON,LAT        以局部公尺座標繪製的田區在地球上的位置：其 (0,0)
                             的 WGS 84 度數，供需要經緯度的匯出使用
                             （具地理參考的田區會忽略此選項）
  機具：--implement-width M、--kinematic-length M、--radius M、--spacing M、
    --curve-speed KMH、--straight-speed KMH、--reverse-speed KMH、--shift-time S、
    --tractor-length M、--tractor-width M、--forward-speed KMH、--turn-speed KMH、
    --implement-offset M、--hitch mounted|trailed、
    --setup-time S（返回一處未作業區並準備作業的時間，預設 60）
  自動選擇（--direction auto、自動頭地）會最小化總時間加上事後補作未作業土地的
  時間：其面積 / （作業機寬度 x 前進速度）+ 每處未作業區的準備時間（摘要：
  cleanup_time_s、objective_s）。自動頭地會比較可行的最小 k x 寬度及其後兩個；
  --direction auto 則完整規劃其搜尋的每個方向。

結束狀態：0 已規劃；2 田區、機具、選項或檔案無效，輸出檔案無法寫入，或無法
進行任何規劃。
</translation>
    </message>
    <message>
        <source>furrow-cli: %1: the field is convex and has no obstacles, so it is planned whole, without cells: the file holds the header only</source>
        <translation>furrow-cli：%1：田區為凸形且沒有障礙物，因此整塊規劃，不切分區塊：檔案只有標題列</translation>
    </message>
</context>
<context>
    <name>ObstacleEdits</name>
    <message>
        <source>Add obstacle %1</source>
        <translation>新增障礙物 %1</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>刪除 %1</translation>
    </message>
    <message>
        <source>Insert corner %1 of %2</source>
        <translation>插入 %2 的節點 %1</translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation>刪除 %2 的節點 %1</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n corner(s) of %1</source>
        <translation>
            <numerusform>刪除 %1 的 %n 個節點</numerusform>
        </translation>
    </message>
    <message>
        <source>Safety margin of %1</source>
        <translation>%1 的安全距離</translation>
    </message>
    <message>
        <source>Rename %1</source>
        <translation>重新命名 %1</translation>
    </message>
</context>
<context>
    <name>PathOverlay</name>
    <message>
        <source>Working: %1</source>
        <translation>作業中：%1</translation>
    </message>
    <message>
        <source>Working: headland loop %1</source>
        <translation>作業中：頭地第 %1 圈</translation>
    </message>
    <message>
        <source>Working</source>
        <translation>作業中</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>原因：%1</translation>
    </message>
    <message>
        <source>The whole turn: %1, %2 (with gear shifts)</source>
        <translation>整個轉彎：%1，%2（含換檔）</translation>
    </message>
    <message>
        <source>Turning</source>
        <translation>轉彎中</translation>
    </message>
    <message>
        <source>Transit between parts of the field</source>
        <translation>在田區各區段之間移動</translation>
    </message>
    <message>
        <source>arc of radius %1</source>
        <translation>半徑 %1 的圓弧</translation>
    </message>
    <message>
        <source>straight</source>
        <translation>直線</translation>
    </message>
    <message>
        <source>reversing</source>
        <translation>倒車</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>前進</translation>
    </message>
    <message>
        <source>This piece: %1, %2, %3 long, %4 to drive</source>
        <translation>此段：%1，%2，長 %3，行駛 %4</translation>
    </message>
    <message>
        <source>Driven from %1 to %2 after the start</source>
        <translation>於開始後 %1 至 %2 行駛</translation>
    </message>
    <message>
        <source>No plan</source>
        <translation>無規劃</translation>
    </message>
    <message>
        <source>Shifting into reverse</source>
        <translation>正在換入倒檔</translation>
    </message>
    <message>
        <source>Shifting into forward</source>
        <translation>正在換入前進檔</translation>
    </message>
    <message>
        <source>Working %1</source>
        <translation>正在作業%1</translation>
    </message>
    <message>
        <source>Working headland loop %1</source>
        <translation>正在作業頭地第 %1 圈</translation>
    </message>
    <message>
        <source>Moving to the next part of the field</source>
        <translation>正在移往田區的下一個區段</translation>
    </message>
    <message>
        <source>%1, reversing</source>
        <translation>%1，倒車中</translation>
    </message>
    <message>
        <source>—</source>
        <comment>a cell not planned</comment>
        <translation>—</translation>
    </message>
    <message>
        <source>Cell not planned
%1</source>
        <translation>未規劃的區塊
%1</translation>
    </message>
    <message>
        <source>Cell %1 of %2 in the driving order</source>
        <translation>行駛順序中的第 %1 個區塊（共 %2 個）</translation>
    </message>
    <message>
        <source>Return plowing, headland %1</source>
        <translation>來回耕法，頭地 %1</translation>
    </message>
    <message>
        <source>Continuous plowing, band of loops %1</source>
        <translation>連續耕法，繞圈帶 %1</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <comment>a cell&apos;s passes, turns and loops</comment>
        <translation>%1，%2，%3</translation>
    </message>
    <message numerus="yes">
        <source>%n pass(es)</source>
        <translation>
            <numerusform>%n 條迴路</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n turn(s)</source>
        <translation>
            <numerusform>%n 次轉彎</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n loop(s)</source>
        <translation>
            <numerusform>%n 圈</numerusform>
        </translation>
    </message>
    <message>
        <source>Transit from cell %1 to cell %2 in the driving order</source>
        <translation>依行駛順序從區塊 %1 移往區塊 %2</translation>
    </message>
    <message>
        <source>Moving to cell %1</source>
        <translation>正在移往區塊 %1</translation>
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
    <message>
        <source>At some pass ends no turn of the papers fits the %1 headland; the passes are joined by a plain move there. A wider headland (or “auto”) gives proper turns.</source>
        <translation>在部分迴路末端，%1 的頭地容納不下論文中的任何轉彎；這些地方改以一般移動連接迴路。加寬頭地（或選「自動」）即可得到正規的轉彎。</translation>
    </message>
    <message>
        <source>Internal planner error (%1); please report it with this field.</source>
        <translation>規劃器內部錯誤（%1）；請連同此田區一併回報。</translation>
    </message>
    <message>
        <source>A %1 of %2 leaves nothing of the field to work with passes; the least headland that fits is %3.</source>
        <translation>「%1」為 %2 時，田區中沒有剩餘部分可用迴路作業；可行的最窄頭地為 %3。</translation>
    </message>
    <message>
        <source>No turn fits in the %1 headland at the end of pass %2 (tried: %3); the least headland that fits is %4.</source>
        <translation>在第 %2 條迴路末端，%1 的頭地容納不下任何轉彎（已嘗試：%3）；每個轉彎都容納得下的最窄頭地為 %4。</translation>
    </message>
    <message>
        <source>Furrow does not know files of type “%1”; use .furrow, .csv, .geojson, a GIS file (.shp, .gpkg, .kml, .gml) or ISOXML (.xml).</source>
        <translation>Furrow 不認識「%1」類型的檔案；請使用 .furrow、.csv、.geojson、GIS 檔案（.shp、.gpkg、.kml、.gml）或 ISOXML（.xml）。</translation>
    </message>
    <message>
        <source>This is not valid XML: %1.</source>
        <translation>這不是有效的 XML：%1。</translation>
    </message>
    <message>
        <source>The XML file holds “%1”, not ISOXML task data (ISO11783_TaskData).</source>
        <translation>XML 檔案含有的是「%1」，而非 ISOXML 作業資料（ISO11783_TaskData）。</translation>
    </message>
    <message>
        <source>The ISOXML task data holds no partfield (PFD).</source>
        <translation>ISOXML 作業資料中沒有田塊（PFD）。</translation>
    </message>
    <message numerus="yes">
        <source>No partfield is called “%1”; the file holds %n partfields.</source>
        <translation>
            <numerusform>沒有名為「%1」的田塊；檔案中有 %n 個田塊。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no partfield %1; the file holds %n partfields.</source>
        <translation>
            <numerusform>沒有第 %1 個田塊；檔案中有 %n 個田塊。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n partfields; the first one, “%1”, was taken as the field.</source>
        <translation>
            <numerusform>檔案含有 %n 個田塊；已採用第一個「%1」作為田區。</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield “%1” has no boundary (a PLN of type 1 with an outer line string).</source>
        <translation>田塊「%1」沒有邊界（類型 1 且含外環線串的 PLN）。</translation>
    </message>
    <message numerus="yes">
        <source>The partfield&apos;s boundary has %n separate parts; Furrow plans a field of one part only.</source>
        <translation>
            <numerusform>田塊的邊界有 %n 個分開的部分；Furrow 只能規劃由單一部分構成的田區。</numerusform>
        </translation>
    </message>
    <message>
        <source>The attribute %1 is missing.</source>
        <translation>缺少屬性 %1。</translation>
    </message>
    <message>
        <source>The attribute %1 is “%2”, not a valid value; a point needs its latitude (C) and longitude (D) in degrees.</source>
        <translation>屬性 %1 為「%2」，不是有效的值；點需要以度為單位的緯度（C）與經度（D）。</translation>
    </message>
    <message>
        <source>%1 needs longitude and latitude, but this field is drawn in local metres; give a reference point (longitude, latitude) for its origin.</source>
        <translation>%1 需要經度與緯度，但此田區是以局部公尺座標繪製的；請為其原點指定參考點（經度、緯度）。</translation>
    </message>
    <message>
        <source>The file cannot be read as a GIS vector file (Shapefile, GeoPackage, KML, GML, GeoJSON): %1.</source>
        <translation>無法將檔案讀取為 GIS 向量檔（Shapefile、GeoPackage、KML、GML、GeoJSON）：%1。</translation>
    </message>
    <message>
        <source>The layer “%1” holds no polygon; a field needs one.</source>
        <translation>圖層「%1」中沒有多邊形；田區需要一個多邊形。</translation>
    </message>
    <message>
        <source>The file holds no polygon; a field needs one.</source>
        <translation>檔案中沒有多邊形；田區需要一個多邊形。</translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” holds %n polygons; choose the feature to import.</source>
        <translation>
            <numerusform>圖層「%1」含有 %n 個多邊形；請選擇要匯入的圖徵。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The file holds %n polygons; choose the layer and feature to import.</source>
        <translation>
            <numerusform>檔案含有 %n 個多邊形；請選擇要匯入的圖層與圖徵。</numerusform>
        </translation>
    </message>
    <message>
        <source>The file has no layer “%1”; its layers are: %2.</source>
        <translation>檔案中沒有圖層「%1」；其圖層為：%2。</translation>
    </message>
    <message numerus="yes">
        <source>The file has %n layers (%1); say which layer the feature is in.</source>
        <translation>
            <numerusform>檔案有 %n 個圖層（%1）；請指定圖徵所在的圖層。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The layer “%1” has no feature %2; it has %n features.</source>
        <translation>
            <numerusform>圖層「%1」中沒有圖徵 %2；該圖層有 %n 個圖徵。</numerusform>
        </translation>
    </message>
    <message>
        <source>Feature %1 of the layer “%2” is a %3, not a polygon; a field needs a polygon.</source>
        <translation>圖層「%2」的圖徵 %1 是 %3，不是多邊形；田區需要多邊形。</translation>
    </message>
    <message>
        <source>The layer “%1” does not say which coordinate reference system it is in (a Shapefile&apos;s .prj may be missing), so its size and place are unknown; give it one, or import the field as a CSV in metres.</source>
        <translation>圖層「%1」未註明所用的座標參考系統（可能缺少 Shapefile 的 .prj），因此無法得知其大小與位置；請為其指定座標參考系統，或將田區改以公尺為單位的 CSV 匯入。</translation>
    </message>
    <message>
        <source>The boundary&apos;s %1 corners were simplified to %2 (within %3).</source>
        <translation>邊界的 %1 個節點已簡化為 %2 個（容許誤差 %3）。</translation>
    </message>
    <message>
        <source>The boundary has dents of up to %1; its convex hull is planned, which adds %2 m² to the %3 m² read.</source>
        <translation>邊界有深達 %1 的凹陷；已改為規劃其凸包，使讀入的 %3 平方公尺增加了 %2 平方公尺。</translation>
    </message>
    <message>
        <source>set-up time per unworked place</source>
        <translation>每處未作業區的準備時間</translation>
    </message>
    <message>
        <source>boundary margin</source>
        <translation>邊界緩衝距離</translation>
    </message>
    <message>
        <source>boundary (hard or soft)</source>
        <translation>邊界類型（硬或軟）</translation>
    </message>
    <message>
        <source>the implement</source>
        <translation>作業機</translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation>曳引機</translation>
    </message>
    <message>
        <source>in turn %1</source>
        <translation>在第 %1 次轉彎中</translation>
    </message>
    <message>
        <source>on the path</source>
        <translation>在路徑上</translation>
    </message>
    <message>
        <source>With a hard boundary and a margin of %1, no manoeuvre keeps %2 inside: it would come %3 too close to the boundary %4 at (%5, %6).</source>
        <translation>在硬邊界且緩衝距離為 %1 時，沒有任何操作能讓%2留在田區內：%4 (%5, %6) 處會侵入緩衝區 %3。</translation>
    </message>
    <message>
        <source>With a hard boundary, no manoeuvre keeps %1 inside: it would get %2 past the boundary %3 at (%4, %5).</source>
        <translation>在硬邊界下，沒有任何操作能讓%1留在田區內：%3 (%4, %5) 處會越出邊界 %2。</translation>
    </message>
    <message>
        <source>%1 The least band that keeps the machine inside is %2.</source>
        <translation>%1 能讓機具留在田區內的最窄迴路帶為 %2。</translation>
    </message>
    <message>
        <source>%1 The least headland that keeps the machine inside is %2.</source>
        <translation>%1 能讓機具留在田區內的最窄頭地為 %2。</translation>
    </message>
    <message>
        <source>%1 Widen the headland or the band, or make the boundary soft.</source>
        <translation>%1 請加寬頭地或迴路帶，或將邊界設為軟邊界。</translation>
    </message>
    <message>
        <source>keyhole turn</source>
        <translation>鑰匙孔形轉彎</translation>
    </message>
    <message numerus="yes">
        <source>Obstacle %1 needs at least 3 different corners; it has %n.</source>
        <translation>
            <numerusform>障礙物 %1 至少需要 3 個不同的節點；目前有 %n 個。</numerusform>
        </translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 has a coordinate that is not a number.</source>
        <translation>障礙物 %2 的節點 %1 的座標不是數字。</translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is the same point as the corner before it; remove one of them.</source>
        <translation>障礙物 %2 的節點 %1 與前一個節點是同一點；請刪除其中一個。</translation>
    </message>
    <message>
        <source>Obstacle %1 crosses itself: the edge from its corner %2 meets the edge from its corner %3.</source>
        <translation>障礙物 %1 自我相交：從其節點 %2 出發的邊與從其節點 %3 出發的邊相交。</translation>
    </message>
    <message>
        <source>Obstacle %1 has no area (%2 m²): its corners lie on one line or too close together.</source>
        <translation>障礙物 %1 沒有面積（%2 平方公尺）：節點位於同一直線上或彼此太近。</translation>
    </message>
    <message>
        <source>Corner %1 of obstacle %2 is not inside the field; an obstacle must lie inside the boundary without touching it.</source>
        <translation>障礙物 %2 的節點 %1 不在田區內；障礙物必須位於邊界內且不得接觸邊界。</translation>
    </message>
    <message>
        <source>Obstacle %1 crosses or touches the field boundary; an obstacle must lie inside the boundary without touching it (an obstacle at the edge is a dent in the boundary).</source>
        <translation>障礙物 %1 穿過或接觸田區邊界；障礙物必須位於邊界內且不得接觸邊界（位於邊緣的障礙物應視為邊界的凹口）。</translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 are %3 apart, closer than their safety margins together (%4): the machine cannot pass between them. Join them into one obstacle or narrow the margins.</source>
        <translation>障礙物 %1 與 %2 相距 %3，小於兩者安全距離之和（%4）：機具無法從中間通過。請將它們合併為一個障礙物，或縮小安全距離。</translation>
    </message>
    <message>
        <source>Obstacles %1 and %2 overlap or touch; join them into one obstacle.</source>
        <translation>障礙物 %1 與 %2 重疊或相接；請將它們合併為一個障礙物。</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is not a number.</source>
        <translation>障礙物 %1 的安全距離不是數字。</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 cannot be negative; it is %2.</source>
        <translation>障礙物 %1 的安全距離不能為負；目前為 %2。</translation>
    </message>
    <message>
        <source>The safety margin of obstacle %1 is %2, more than the largest sensible margin, %3.</source>
        <translation>障礙物 %1 的安全距離為 %2，超過合理的最大值 %3。</translation>
    </message>
    <message>
        <source>The field has %1 obstacles, more than the %2 a field can hold.</source>
        <translation>田區有 %1 個障礙物，超過一塊田區可容納的 %2 個。</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n obstacles, and Furrow cannot plan around obstacles yet: the field is not planned rather than planned through them.</source>
        <translation>
            <numerusform>田區有 %n 個障礙物，而 Furrow 目前尚無法繞過障礙物規劃：因此不規劃此田區，而不是穿過障礙物規劃。</numerusform>
        </translation>
    </message>
    <message>
        <source>The field is not convex: the boundary turns the wrong way at corner %1. It is planned on convex cells joined by transits.</source>
        <translation>田區不是凸多邊形：邊界在節點 %1 處朝反方向轉折。將分成多個凸區塊規劃，並以區塊間移動相連。</translation>
    </message>
    <message>
        <source>The field is not convex: at corner %1 (x %2 m, y %3 m) the boundary dents %4 inside its convex hull, more than the %5 the hull may span. The boundary is kept as it is and planned on convex cells.</source>
        <translation>田區不是凸多邊形：在節點 %1（x %2 公尺，y %3 公尺）處，邊界凹入其凸包內 %4，超過凸包可涵蓋的 %5。邊界保持原狀，並分成多個凸區塊規劃。</translation>
    </message>
    <message>
        <source>Cell %1 of the field (%2 m²) is too small or too narrow for any plan of this machine; it is left unworked.</source>
        <translation>田區的區塊 %1（%2 平方公尺）太小或太窄，此機具無法進行任何規劃；該區塊不作業。</translation>
    </message>
    <message numerus="yes">
        <source>The feature is a multipolygon of %n separate parts; a plan covers one part: choose the part (1 to %n) to read as the field.</source>
        <translation>
            <numerusform>此圖徵是由 %n 個分離部分組成的多重多邊形；一個計畫只涵蓋一個部分：請選擇要讀作田區的部分（1 到 %n）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>There is no part %1: the feature has %n parts.</source>
        <translation>
            <numerusform>沒有第 %1 部分：此圖徵只有 %n 個部分。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.</source>
        <translation>
            <numerusform>多邊形有 %n 個孔洞，未被讀取：將孔洞讀為障礙物，即可繞過它們規劃。</numerusform>
        </translation>
    </message>
    <message>
        <source>The partfield&apos;s boundary has a hole (a line string of type 2), which was not to be read: read holes and obstacles to plan around it as an obstacle.</source>
        <translation>田塊邊界有一個孔洞（類型 2 的線串），未被讀取：讀取孔洞與障礙物，即可將其當作障礙物繞過規劃。</translation>
    </message>
</context>
<context>
    <name>ReportPainter</name>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>%1 km/h</source>
        <translation>%1 公里/小時</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>any (Shieh&apos;s rules choose)</source>
        <translation>不限（依 Shieh 的規則選擇）</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>第 %1 頁</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 頁，共 %2 頁</translation>
    </message>
    <message>
        <source>Unnamed field</source>
        <translation>未命名田區</translation>
    </message>
    <message>
        <source>Furrow plan report · %1</source>
        <translation>Furrow 規劃報表 · %1</translation>
    </message>
    <message>
        <source>%1 · %2 %3</source>
        <translation>%1 · %2 %3</translation>
    </message>
    <message>
        <source>Field: %1 · Date: %2 · Furrow %3</source>
        <translation>田區：%1 · 日期：%2 · Furrow %3</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>This is the last plan that could be made; the current inputs differ from it.</source>
        <translation>此為最後一次成功的規劃；目前的輸入已與其不同。</translation>
    </message>
    <message>
        <source>N</source>
        <comment>north</comment>
        <translation>北</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>輸入參數</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>田區</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Geographic reference</source>
        <translation>地理參考</translation>
    </message>
    <message>
        <source>origin at %1° E, %2° N (WGS 84)</source>
        <translation>原點：經度 %1°、緯度 %2°（WGS 84）</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>機具</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>（未命名）</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>附掛方式</translation>
    </message>
    <message>
        <source>trailed</source>
        <translation>拖曳式</translation>
    </message>
    <message>
        <source>mounted</source>
        <translation>懸掛式</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>耕犁工作法</translation>
    </message>
    <message>
        <source>Zones</source>
        <translation>分區</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <source>Pass-end turns</source>
        <translation>迴路端轉彎</translation>
    </message>
    <message>
        <source>auto: %1</source>
        <translation>自動：%1</translation>
    </message>
    <message>
        <source>Corner turns</source>
        <translation>角落轉彎</translation>
    </message>
    <message>
        <source>auto: loops all the way in (%1)</source>
        <translation>自動：一路繞圈到中央（%1）</translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation>轉彎策略</translation>
    </message>
    <message>
        <source>along the guiding edge (corner 1 → 2)</source>
        <translation>沿基準邊（節點 1 → 2）</translation>
    </message>
    <message>
        <source>the quickest</source>
        <translation>最快的方向</translation>
    </message>
    <message>
        <source>fixed</source>
        <translation>指定角度</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Work the strip left by rule 7</source>
        <translation>作業規則 7 留下的條帶</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>規劃數據</translation>
    </message>
    <message>
        <source>Turns and why they were chosen</source>
        <translation>轉彎及其選用原因</translation>
    </message>
    <message>
        <source>Turn</source>
        <translation>轉彎</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>原因</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>次數</translation>
    </message>
    <message>
        <source>This plan makes no turns.</source>
        <translation>此規劃沒有任何轉彎。</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>迴路</translation>
    </message>
    <message>
        <source>This plan has no passes: its loops turn at the corners.</source>
        <translation>此規劃沒有迴路：各圈都在角落轉彎。</translation>
    </message>
    <message>
        <source>Start of the pass</source>
        <translation>迴路起點</translation>
    </message>
    <message>
        <source>End of the pass</source>
        <translation>迴路終點</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>迴路</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>長度</translation>
    </message>
    <message>
        <source>α</source>
        <translation>α</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>時間</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>圖表</translation>
    </message>
    <message>
        <source>Scenario comparison</source>
        <translation>情境比較</translation>
    </message>
    <message>
        <source>There is no plan to report.</source>
        <translation>沒有可製作報表的規劃。</translation>
    </message>
    <message>
        <source>There is no plan to report: %1</source>
        <translation>沒有可製作報表的規劃：%1</translation>
    </message>
    <message>
        <source>Print Preview · %1</source>
        <translation>預覽列印 · %1</translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation>田區邊界</translation>
    </message>
    <message>
        <source>hard: the whole machine stays inside</source>
        <translation>硬：整部機具留在田區內</translation>
    </message>
    <message>
        <source>soft: passable, turns may cross it</source>
        <translation>軟：可通行，轉彎時可越過</translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation>邊界緩衝距離</translation>
    </message>
    <message>
        <source>Cells in driving order</source>
        <translation>依行駛順序排列的區塊</translation>
    </message>
    <message>
        <source>Transit to it</source>
        <translation>移往此區塊</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>順序</translation>
    </message>
    <message>
        <source>Cell</source>
        <translation>區塊</translation>
    </message>
    <message>
        <source>Headland</source>
        <translation>頭地</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面積</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>轉彎數</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>未規劃</translation>
    </message>
    <message>
        <source>All cells</source>
        <translation>所有區塊</translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation>區塊方向</translation>
    </message>
    <message>
        <source>one per cell</source>
        <translation>每個區塊各自一個</translation>
    </message>
    <message>
        <source>one for the whole field</source>
        <translation>整個田區同一個</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>行駛方向</translation>
    </message>
</context>
<context>
    <name>ScenarioText</name>
    <message>
        <source>Headland width</source>
        <translation>頭地寬度</translation>
    </message>
    <message>
        <source>Band width</source>
        <translation>迴路帶寬度</translation>
    </message>
    <message>
        <source>Start node</source>
        <translation>起始節點</translation>
    </message>
    <message>
        <source>Zones</source>
        <translation>分區</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>行駛方向</translation>
    </message>
    <message>
        <source>Turn policy</source>
        <translation>轉彎策略</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>耕犁工作法</translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation>迴轉半徑</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自動</translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1), or “auto”.</source>
        <translation>以「;」分隔的公尺數，範圍寫成 起:迄:間隔（%1），或「自動」。</translation>
    </message>
    <message>
        <source>Metres separated by “;”, ranges as first:last:step (%1).</source>
        <translation>以「;」分隔的公尺數，範圍寫成 起:迄:間隔（%1）。</translation>
    </message>
    <message>
        <source>Corner numbers separated by “;”, or a range such as %1.</source>
        <translation>以「;」分隔的節點編號，或像 %1 這樣的範圍。</translation>
    </message>
    <message>
        <source>Degrees separated by “;”, ranges as first:last:step, “edge” (the guiding edge) or “auto”.</source>
        <translation>以「;」分隔的度數，範圍寫成 起:迄:間隔，「邊」（基準邊）或「自動」。</translation>
    </message>
    <message>
        <source>Zone plans separated by “;”, each a list of %1, %2 or %3 separated by “,”.</source>
        <translation>以「;」分隔的分區方案，每個方案是以「,」分隔的 %1、%2 或 %3 清單。</translation>
    </message>
    <message>
        <source>%1 and/or %2, separated by “;”.</source>
        <translation>%1 和／或 %2，以「;」分隔。</translation>
    </message>
    <message>
        <source>gathering</source>
        <translation>內轉耕法</translation>
    </message>
    <message>
        <source>casting</source>
        <translation>外轉耕法</translation>
    </message>
    <message>
        <source>sequencing</source>
        <translation>單向耕法</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>連續耕法</translation>
    </message>
    <message>
        <source>return</source>
        <translation>來回耕法</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>Shieh 規則</translation>
    </message>
    <message>
        <source>fastest</source>
        <translation>最快</translation>
    </message>
    <message>
        <source>Shieh 1993 Table 1</source>
        <translation>Shieh 1993 表 1</translation>
    </message>
    <message>
        <source>Shieh 1993 Table 2</source>
        <translation>Shieh 1993 表 2</translation>
    </message>
    <message>
        <source>guiding edge</source>
        <translation>基準邊</translation>
    </message>
    <message>
        <source>node %1</source>
        <translation>節點 %1</translation>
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
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Example %1 (%2)</source>
        <translation>範例 %1（%2）</translation>
    </message>
    <message>
        <source>Ex. %1: %2</source>
        <translation>例 %1：%2</translation>
    </message>
    <message>
        <source>Example</source>
        <translation>範例</translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation>%1（公尺）</translation>
    </message>
    <message>
        <source>%1 [°]</source>
        <translation>%1（°）</translation>
    </message>
    <message>
        <source>edge</source>
        <translation>邊</translation>
    </message>
    <message>
        <source>“%1” is not a number or a range first:last:step.</source>
        <translation>「%1」不是數字，也不是 起:迄:間隔 形式的範圍。</translation>
    </message>
    <message>
        <source>“%1” is not a number.</source>
        <translation>「%1」不是數字。</translation>
    </message>
    <message>
        <source>The range “%1” gives no numbers, or more than %2.</source>
        <translation>範圍「%1」沒有產生任何數值，或超過 %2 個。</translation>
    </message>
    <message>
        <source>“%1” is not a corner number.</source>
        <translation>「%1」不是節點編號。</translation>
    </message>
    <message>
        <source>“%1” is not a zone method: use %2, %3 or %4.</source>
        <translation>「%1」不是分區耕法：請使用 %2、%3 或 %4。</translation>
    </message>
    <message>
        <source>“%1” is not a turn policy: use %2 or %3.</source>
        <translation>「%1」不是轉彎策略：請使用 %2 或 %3。</translation>
    </message>
    <message>
        <source>“%1” is not a method: use %2 or %3.</source>
        <translation>「%1」不是耕犁工作法：請使用 %2 或 %3。</translation>
    </message>
    <message>
        <source>More than %1 values.</source>
        <translation>超過 %1 個值。</translation>
    </message>
    <message>
        <source>Type at least one value.</source>
        <translation>請輸入至少一個值。</translation>
    </message>
</context>
<context>
    <name>furrow::ChartsPanel</name>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>Save &amp;Chart…</source>
        <translation>儲存圖表(&amp;C)…</translation>
    </message>
    <message>
        <source>Save the chart shown as a PNG image or an SVG drawing</source>
        <translation>將目前顯示的圖表儲存為 PNG 影像或 SVG 向量圖</translation>
    </message>
    <message>
        <source>Turn lengths</source>
        <translation>轉彎長度</translation>
    </message>
    <message>
        <source>Headland widths</source>
        <translation>頭地寬度</translation>
    </message>
    <message>
        <source>Turn times</source>
        <translation>轉彎時間</translation>
    </message>
    <message>
        <source>Pass ends</source>
        <translation>迴路末端</translation>
    </message>
    <message>
        <source>Time budget</source>
        <translation>時間分配</translation>
    </message>
    <message>
        <source>&amp;Turn:</source>
        <translation>轉彎(&amp;T)：</translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation>轉彎：</translation>
    </message>
    <message>
        <source>Save Chart…</source>
        <translation>儲存圖表…</translation>
    </message>
    <message>
        <source>Save this chart as a PNG image or an SVG drawing</source>
        <translation>將此圖表儲存為 PNG 影像或 SVG 向量圖</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>時間（秒）</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>迴路</translation>
    </message>
    <message>
        <source>α [°]</source>
        <translation>α（°）</translation>
    </message>
    <message>
        <source>Headland width [m]</source>
        <translation>頭地寬度（公尺）</translation>
    </message>
    <message>
        <source>Length [m]</source>
        <translation>長度（公尺）</translation>
    </message>
    <message>
        <source>%1, left</source>
        <translation>%1，向左</translation>
    </message>
    <message>
        <source>%1, right</source>
        <translation>%1，向右</translation>
    </message>
    <message>
        <source>Work</source>
        <translation>作業</translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation>倒車</translation>
    </message>
    <message>
        <source>Gear shifts</source>
        <translation>換檔</translation>
    </message>
    <message>
        <source>Transits</source>
        <translation>區段間移動</translation>
    </message>
    <message>
        <source>Pass %1: α = %2° (%3)</source>
        <translation>第 %1 條迴路：α = %2°（%3）</translation>
    </message>
    <message>
        <source>%1: %2 at α = %3°</source>
        <translation>%1：α = %3° 時為 %2</translation>
    </message>
    <message>
        <source>%1: none for this machine: %2</source>
        <translation>%1：此機具無法使用：%2</translation>
    </message>
    <message>
        <source>%1: none above α = %2°: %3</source>
        <translation>%1：α 大於 %2° 時無法使用：%3</translation>
    </message>
    <message>
        <source>%1: none below α = %2°: %3</source>
        <translation>%1：α 小於 %2° 時無法使用：%3</translation>
    </message>
    <message>
        <source>%1: none at α = %2°: %3</source>
        <translation>%1：α = %2° 時無法使用：%3</translation>
    </message>
    <message>
        <source>total length l_T</source>
        <translation>總長度 l_T</translation>
    </message>
    <message>
        <source>curved part l_c</source>
        <translation>曲線段 l_c</translation>
    </message>
    <message>
        <source>straight part l_s</source>
        <translation>直線段 l_s</translation>
    </message>
    <message>
        <source>Length of the %1</source>
        <translation>%1的長度</translation>
    </message>
    <message>
        <source>Dashed: Shieh&apos;s turns at the same machine, total length.</source>
        <translation>虛線：相同機具下 Shieh 的各種轉彎，總長度。</translation>
    </message>
    <message>
        <source>%1, E</source>
        <translation>%1，E</translation>
    </message>
    <message>
        <source>%1, k·B</source>
        <translation>%1，k·B</translation>
    </message>
    <message>
        <source>Headland width each turn needs</source>
        <translation>各轉彎所需的頭地寬度</translation>
    </message>
    <message>
        <source>Solid: the least headland width E (Trendafilov 2018, Table 1). Dashed: that headland in whole passes, k·B (eq. 1), in the turn&apos;s colour.</source>
        <translation>實線：最小頭地寬度 E（Trendafilov 2018，表 1）。虛線：以整數條迴路計的該頭地寬度 k·B（式 1），顏色與該轉彎相同。</translation>
    </message>
    <message>
        <source>Time of a turn</source>
        <translation>一次轉彎的時間</translation>
    </message>
    <message>
        <source>Curved parts at %1 km/h, straight parts at %2 km/h. Dashed: Shieh&apos;s turns at the same machine.</source>
        <translation>曲線段以 %1 公里/小時、直線段以 %2 公里/小時行駛。虛線：相同機具下 Shieh 的各種轉彎。</translation>
    </message>
    <message>
        <source>Of the last plan that could be made: the current inputs cannot be planned.</source>
        <translation>此為最後一次成功的規劃：目前的輸入無法規劃。</translation>
    </message>
    <message>
        <source>Headland angle α at every pass end</source>
        <translation>各迴路末端的頭地夾角 α</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>尚無規劃。</translation>
    </message>
    <message>
        <source>This plan has no pass ends: its loops turn at corners.</source>
        <translation>此規劃沒有迴路末端：各圈都在角落轉彎。</translation>
    </message>
    <message>
        <source>α is positive when the boundary&apos;s corner is on the unit&apos;s right as it enters the headland (Trendafilov 2018, Fig. 1).</source>
        <translation>機組進入頭地時，若邊界的角落位於其右側，則 α 為正值（Trendafilov 2018，圖 1）。</translation>
    </message>
    <message>
        <source>Where the time goes</source>
        <translation>時間花在哪裡</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: %2, %3 of the total time</source>
        <translation>%1：%2，占總時間的 %3</translation>
    </message>
    <message>
        <source>Total time %1. Turns are booked by the turn their pieces belong to; reversing and gear shifts are shown on their own, whichever manoeuvre they are part of.</source>
        <translation>總時間 %1。轉彎時間依各段所屬的轉彎方式歸類；倒車與換檔則不論屬於哪種操作，都單獨列出。</translation>
    </message>
    <message>
        <source>There is no such chart.</source>
        <translation>沒有這個圖表。</translation>
    </message>
    <message>
        <source>the file cannot be written</source>
        <translation>無法寫入檔案</translation>
    </message>
    <message>
        <source>Could not save the chart to %1: %2</source>
        <translation>無法將圖表儲存到 %1：%2</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 影像 (*.png)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG 向量圖 (*.svg)</translation>
    </message>
    <message>
        <source>chart</source>
        <translation>圖表</translation>
    </message>
    <message>
        <source>Save Chart</source>
        <translation>儲存圖表</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>已儲存到 %1。</translation>
    </message>
</context>
<context>
    <name>furrow::CornerTable</name>
    <message>
        <source>Add corner</source>
        <translation>新增節點</translation>
    </message>
    <message>
        <source>Remove corner</source>
        <translation>移除節點</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>節點</translation>
    </message>
    <message>
        <source>Type coordinates in metres. Ctrl+V pastes x/y columns from a spreadsheet over the corners from the current row on; Delete removes the selected corners.</source>
        <translation>以公尺為單位輸入座標。Ctrl+V 會將試算表中的 x/y 欄從目前這一列起貼上並覆蓋節點；Delete 會移除選取的節點。</translation>
    </message>
    <message>
        <source>Add a corner after the current one, halfway to the next</source>
        <translation>在目前節點之後新增一個節點，位於與下一個節點的中點</translation>
    </message>
    <message>
        <source>Remove the selected corners</source>
        <translation>移除選取的節點</translation>
    </message>
    <message>
        <source>Line %1 is not a pair of numbers x and y: “%2”. Nothing was pasted.</source>
        <translation>第 %1 行不是一對 x 與 y 數值：「%2」。未貼上任何內容。</translation>
    </message>
    <message>
        <source>%1 corners are more than the %2 a field can have. Nothing was pasted.</source>
        <translation>%1 個節點超過田區可有的 %2 個。未貼上任何內容。</translation>
    </message>
    <message>
        <source>The clipboard holds no x and y columns to paste.</source>
        <translation>剪貼簿中沒有可貼上的 x 與 y 欄。</translation>
    </message>
    <message numerus="yes">
        <source>Paste %n corner(s)</source>
        <translation>
            <numerusform>貼上 %n 個節點</numerusform>
        </translation>
    </message>
    <message>
        <source>Corners &amp;of:</source>
        <translation>節點所屬(&amp;O)：</translation>
    </message>
    <message>
        <source>Safety &amp;margin:</source>
        <translation>安全距離(&amp;M)：</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>名稱(&amp;N)：</translation>
    </message>
    <message>
        <source>Add obstacle</source>
        <translation>新增障礙物</translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation>刪除障礙物</translation>
    </message>
    <message>
        <source>The boundary&apos;s corners or an obstacle&apos;s</source>
        <translation>邊界的節點或某個障礙物的節點</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 公尺</translation>
    </message>
    <message>
        <source>How far the machine keeps from the obstacle</source>
        <translation>機具與障礙物保持的距離</translation>
    </message>
    <message>
        <source>pond, pylon, tree…</source>
        <translation>池塘、電塔、樹木…</translation>
    </message>
    <message>
        <source>Add a square obstacle in the middle of the field; type its corners or drag them in obstacle mode</source>
        <translation>在田區中央新增一個正方形障礙物；可輸入其節點座標，或在障礙物模式中拖曳節點</translation>
    </message>
    <message>
        <source>Delete the obstacle shown</source>
        <translation>刪除目前顯示的障礙物</translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation>邊界</translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Delete obstacle removes the whole obstacle.</source>
        <translation>障礙物至少保留三個節點；「刪除障礙物」會移除整個障礙物。</translation>
    </message>
</context>
<context>
    <name>furrow::CornerTableModel</name>
    <message>
        <source>Corner %1, x %2 m</source>
        <translation>節點 %1，x %2 公尺</translation>
    </message>
    <message>
        <source>Corner %1, y %2 m</source>
        <translation>節點 %1，y %2 公尺</translation>
    </message>
    <message>
        <source>“%1” is not a coordinate; type metres, such as %2.</source>
        <translation>「%1」不是座標；請輸入公尺數，例如 %2。</translation>
    </message>
    <message>
        <source>Edit corner %1</source>
        <translation>編輯節點 %1</translation>
    </message>
    <message>
        <source>x [m]</source>
        <translation>x（公尺）</translation>
    </message>
    <message>
        <source>y [m]</source>
        <translation>y（公尺）</translation>
    </message>
    <message>
        <source>Start node: the plan starts at this corner</source>
        <translation>起始節點：規劃從此節點開始</translation>
    </message>
    <message>
        <source>%1, corner %2, x %3 m</source>
        <translation>%1，節點 %2，x %3 公尺</translation>
    </message>
    <message>
        <source>%1, corner %2, y %3 m</source>
        <translation>%1，節點 %2，y %3 公尺</translation>
    </message>
    <message>
        <source>Edit corner %1 of %2</source>
        <translation>編輯 %2 的節點 %1</translation>
    </message>
</context>
<context>
    <name>furrow::DisplayUnits</name>
    <message>
        <source>square metres (m²)</source>
        <translation>平方公尺（m²）</translation>
    </message>
    <message>
        <source>hectares (ha)</source>
        <translation>公頃（ha）</translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation>%1 公頃</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 平方公尺</translation>
    </message>
</context>
<context>
    <name>furrow::Exporter</name>
    <message>
        <source>View as &amp;PNG…</source>
        <translation>檢視畫面存為 PNG(&amp;P)…</translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a picture</source>
        <translation>將目前顯示的田區與路徑存為圖片</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>PNG 圖片 (*.png)</translation>
    </message>
    <message>
        <source>View as &amp;SVG…</source>
        <translation>檢視畫面存為 SVG(&amp;S)…</translation>
    </message>
    <message>
        <source>Save the field and its path as shown, as a vector drawing</source>
        <translation>將目前顯示的田區與路徑存為向量圖</translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation>SVG 向量圖 (*.svg)</translation>
    </message>
    <message>
        <source>Plan &amp;Figures as CSV…</source>
        <translation>規劃數據存為 CSV(&amp;F)…</translation>
    </message>
    <message>
        <source>Save the plan&apos;s figures as one CSV row, for a spreadsheet</source>
        <translation>將規劃數據存為一列 CSV，供試算表使用</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 檔案 (*.csv)</translation>
    </message>
    <message>
        <source>P&amp;asses and Turns as CSV…</source>
        <translation>迴路與轉彎存為 CSV(&amp;A)…</translation>
    </message>
    <message>
        <source>Save one row per pass: its length, and at each end α and the turn</source>
        <translation>每條迴路存為一列：長度，以及兩端的 α 與轉彎</translation>
    </message>
    <message>
        <source>Pa&amp;th as CSV…</source>
        <translation>路徑存為 CSV(&amp;T)…</translation>
    </message>
    <message>
        <source>Save the path sampled along its length: position, heading, kind and gear</source>
        <translation>儲存沿路徑長度取樣的路徑：位置、航向、類型與檔位</translation>
    </message>
    <message>
        <source>PDF &amp;Report…</source>
        <translation>PDF 報表(&amp;R)…</translation>
    </message>
    <message>
        <source>Save the report: map, inputs, figures, every pass and turn, the charts</source>
        <translation>儲存報表：地圖、輸入參數、數據、每條迴路與轉彎，以及圖表</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <source>&amp;ISOXML Task Data…</source>
        <translation>ISOXML 作業資料(&amp;I)…</translation>
    </message>
    <message>
        <source>Save TASKDATA.XML (ISO 11783-10) with the boundary, headland and guidance lines, for the tractor&apos;s terminal</source>
        <translation>儲存含邊界、頭地與導引線的 TASKDATA.XML（ISO 11783-10），供曳引機終端使用</translation>
    </message>
    <message>
        <source>&amp;KML for Google Earth…</source>
        <translation>Google Earth 用 KML(&amp;K)…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as placemarks</source>
        <translation>將邊界、頭地、迴路、轉彎與路徑存為地標</translation>
    </message>
    <message>
        <source>KML files (*.kml)</source>
        <translation>KML 檔案 (*.kml)</translation>
    </message>
    <message>
        <source>&amp;GeoJSON…</source>
        <translation>GeoJSON(&amp;G)…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoJSON features</source>
        <translation>將邊界、頭地、迴路、轉彎與路徑存為 GeoJSON 圖徵</translation>
    </message>
    <message>
        <source>GeoJSON files (*.geojson)</source>
        <translation>GeoJSON 檔案 (*.geojson)</translation>
    </message>
    <message>
        <source>S&amp;hapefiles…</source>
        <translation>Shapefile(&amp;H)…</translation>
    </message>
    <message>
        <source>Save one Shapefile per layer: boundary, headland, passes, turns, path</source>
        <translation>每個圖層存為一個 Shapefile：邊界、頭地、迴路、轉彎、路徑</translation>
    </message>
    <message>
        <source>Shapefiles (*.shp)</source>
        <translation>Shapefile 檔案 (*.shp)</translation>
    </message>
    <message>
        <source>Geo&amp;Package…</source>
        <translation>GeoPackage(&amp;P)…</translation>
    </message>
    <message>
        <source>Save the boundary, headland, passes, turns and path as GeoPackage tables</source>
        <translation>將邊界、頭地、迴路、轉彎與路徑存為 GeoPackage 資料表</translation>
    </message>
    <message>
        <source>GeoPackage files (*.gpkg)</source>
        <translation>GeoPackage 檔案 (*.gpkg)</translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation>列印(&amp;P)…</translation>
    </message>
    <message>
        <source>Print the report, after a preview of its pages</source>
        <translation>先預覽報表的頁面，再列印報表</translation>
    </message>
    <message>
        <source>There is no plan of the current project to print yet.</source>
        <translation>目前的專案尚無可列印的規劃。</translation>
    </message>
    <message>
        <source>Place the Field on Earth</source>
        <translation>指定田區的地理位置</translation>
    </message>
    <message>
        <source>This field was drawn in local metres. KML and ISOXML need longitude and latitude: give the place of the field&apos;s origin (0, 0), in WGS 84 degrees.</source>
        <translation>此田區是以局部公尺座標繪製的。KML 與 ISOXML 需要經度與緯度：請以 WGS 84 度數指定田區原點 (0, 0) 的位置。</translation>
    </message>
    <message>
        <source>&amp;Longitude (east +):</source>
        <translation>經度（東為正）(&amp;L)：</translation>
    </message>
    <message>
        <source>L&amp;atitude (north +):</source>
        <translation>緯度（北為正）(&amp;A)：</translation>
    </message>
    <message>
        <source>There is no plan of the current project to export yet.</source>
        <translation>目前的專案尚無可匯出的規劃。</translation>
    </message>
    <message>
        <source>the folder does not exist or cannot be written to</source>
        <translation>資料夾不存在或無法寫入</translation>
    </message>
    <message>
        <source>Customer</source>
        <translation>客戶</translation>
    </message>
    <message>
        <source>Farm</source>
        <translation>農場</translation>
    </message>
    <message>
        <source>Writing “%1”…</source>
        <translation>正在寫入「%1」…</translation>
    </message>
    <message>
        <source>Exporting</source>
        <translation>匯出中</translation>
    </message>
    <message>
        <source>&amp;Cells as CSV…</source>
        <translation>區塊存為 CSV(&amp;C)…</translation>
    </message>
    <message>
        <source>Save one row per convex cell: its order, area, passes, turns and time, the transit to it and its direction</source>
        <translation>每個凸區塊存為一列：順序、面積、迴路、轉彎與時間、通往它的區塊間移動及其方向</translation>
    </message>
    <message>
        <source>No cells to save: a convex field without obstacles is planned whole, not on cells</source>
        <translation>沒有可儲存的區塊：沒有障礙物的凸田區整塊規劃，不切分區塊</translation>
    </message>
</context>
<context>
    <name>furrow::FieldEditing</name>
    <message>
        <source>Click to place the field&apos;s corners; Enter, a double click or a click on the first corner closes the field; Esc removes the last corner.</source>
        <translation>按一下以放置田區節點；按 Enter、按兩下或按一下第一個節點即可封閉田區；按 Esc 移除最後一個節點。</translation>
    </message>
    <message>
        <source>Drawing cancelled.</source>
        <translation>已取消繪製。</translation>
    </message>
    <message numerus="yes">
        <source>A field needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>田區至少需要三個節點；目前已放置 %n 個。</numerusform>
        </translation>
    </message>
    <message>
        <source>Draw field</source>
        <translation>繪製田區</translation>
    </message>
    <message numerus="yes">
        <source>Field drawn with %n corner(s).</source>
        <translation>
            <numerusform>已繪製含 %n 個節點的田區。</numerusform>
        </translation>
    </message>
    <message>
        <source>Move corner %1</source>
        <translation>移動節點 %1</translation>
    </message>
    <message>
        <source>Close field</source>
        <translation>封閉田區</translation>
    </message>
    <message>
        <source>Remove last corner</source>
        <translation>移除最後一個節點</translation>
    </message>
    <message>
        <source>Cancel drawing</source>
        <translation>取消繪製</translation>
    </message>
    <message>
        <source>Delete corner %1</source>
        <translation>刪除節點 %1</translation>
    </message>
    <message>
        <source>Set corner %1 as start node</source>
        <translation>將節點 %1 設為起始節點</translation>
    </message>
    <message>
        <source>Insert corner here</source>
        <translation>在此插入節點</translation>
    </message>
    <message>
        <source>Draw a new field</source>
        <translation>繪製新田區</translation>
    </message>
    <message>
        <source>Drawing a field: click to place corners; Enter, a double click or a click on the first corner closes it; Esc removes the last corner.</source>
        <translation>正在繪製田區：按一下以放置節點；按 Enter、按兩下或按一下第一個節點即可封閉田區；按 Esc 移除最後一個節點。</translation>
    </message>
    <message>
        <source>Grid lines every %1.</source>
        <translation>格線間距 %1。</translation>
    </message>
    <message>
        <source>Corners snap to a %1 grid.</source>
        <translation>節點會貼齊 %1 的格線。</translation>
    </message>
    <message>
        <source>&amp;Obstacles</source>
        <translation>障礙物(&amp;O)</translation>
    </message>
    <message>
        <source>Edit the field&apos;s obstacles (ponds, pylons, trees) instead of its boundary</source>
        <translation>編輯田區的障礙物（池塘、電塔、樹木），而非其邊界</translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners, drag an obstacle&apos;s corner, double-click its edge to insert one</source>
        <translation>障礙物模式：按一下以放置新障礙物的節點，拖曳障礙物的節點，在其邊上按兩下以插入節點</translation>
    </message>
    <message>
        <source>Obstacle mode: click to place a new obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it, Esc cancels. Drag an obstacle&apos;s corner to move it, double-click its edge to insert one; Delete removes the selected corner or obstacle.</source>
        <translation>障礙物模式：按一下以放置新障礙物的節點；按 Enter、按兩下或按一下其第一個節點即可封閉障礙物，按 Esc 取消。拖曳障礙物的節點可移動節點，在其邊上按兩下可插入節點；按 Delete 移除選取的節點或障礙物。</translation>
    </message>
    <message>
        <source>Obstacle mode off: the boundary&apos;s corners can be edited.</source>
        <translation>已關閉障礙物模式：可編輯邊界的節點。</translation>
    </message>
    <message numerus="yes">
        <source>An obstacle needs at least three corners; %n placed so far.</source>
        <translation>
            <numerusform>障礙物至少需要三個節點；目前已放置 %n 個。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Obstacle added with %n corner(s).</source>
        <translation>
            <numerusform>已新增含 %n 個節點的障礙物。</numerusform>
        </translation>
    </message>
    <message>
        <source>New obstacle cancelled.</source>
        <translation>已取消新增障礙物。</translation>
    </message>
    <message>
        <source>Move corner %1 of %2</source>
        <translation>移動 %2 的節點 %1</translation>
    </message>
    <message>
        <source>Click to place the obstacle&apos;s corners; Enter, a double click or a click on its first corner closes it; Esc cancels it.</source>
        <translation>按一下以放置障礙物的節點；按 Enter、按兩下或按一下其第一個節點即可封閉障礙物；按 Esc 取消。</translation>
    </message>
    <message>
        <source>An obstacle keeps at least three corners; Shift+Delete deletes the whole obstacle.</source>
        <translation>障礙物至少保留三個節點；按 Shift+Delete 刪除整個障礙物。</translation>
    </message>
    <message>
        <source>Safety Margin</source>
        <translation>安全距離</translation>
    </message>
    <message>
        <source>Safety margin of %1 [m]:</source>
        <translation>%1 的安全距離（公尺）：</translation>
    </message>
    <message>
        <source>Rename Obstacle</source>
        <translation>重新命名障礙物</translation>
    </message>
    <message>
        <source>Name of %1:</source>
        <translation>%1 的名稱：</translation>
    </message>
    <message>
        <source>Close obstacle</source>
        <translation>封閉障礙物</translation>
    </message>
    <message>
        <source>Cancel obstacle</source>
        <translation>取消障礙物</translation>
    </message>
    <message>
        <source>Delete corner %1 of %2</source>
        <translation>刪除 %2 的節點 %1</translation>
    </message>
    <message>
        <source>Safety margin of %1…</source>
        <translation>%1 的安全距離…</translation>
    </message>
    <message>
        <source>Rename %1…</source>
        <translation>重新命名 %1…</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>刪除 %1</translation>
    </message>
    <message>
        <source>Leave obstacle mode</source>
        <translation>離開障礙物模式</translation>
    </message>
    <message>
        <source>Placing an obstacle: click to place its corners; Enter, a double click or a click on its first corner closes it; Backspace removes the last corner, Esc cancels.</source>
        <translation>正在放置障礙物：按一下以放置節點；按 Enter、按兩下或按一下第一個節點即可封閉障礙物；按 Backspace 移除最後一個節點，按 Esc 取消。</translation>
    </message>
</context>
<context>
    <name>furrow::FieldImportDialog</name>
    <message>
        <source> m</source>
        <translation> 公尺</translation>
    </message>
    <message>
        <source>&amp;Polygons in the file:</source>
        <translation>檔案中的多邊形(&amp;P)：</translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation>匯入田區</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>檔案：%1</translation>
    </message>
    <message>
        <source>Import result</source>
        <translation>匯入結果</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>匯入(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Simplify the boundary within:</source>
        <translation>簡化邊界的容許誤差(&amp;S)：</translation>
    </message>
    <message>
        <source>Plan the convex hull over dents &amp;up to:</source>
        <translation>凹陷不超過此深度時規劃凸包(&amp;U)：</translation>
    </message>
    <message>
        <source>GPS records thousands of corners; corners closer than this to the line through their neighbours are dropped. 0 keeps every corner.</source>
        <translation>GPS 會記錄數以千計的節點；與相鄰兩節點連線的距離小於此值的節點會被捨去。0 保留所有節點。</translation>
    </message>
    <message>
        <source>A boundary whose dents are no deeper than this is planned as its convex hull; a deeper dent is refused.</source>
        <translation>凹陷深度不超過此值的邊界會以其凸包規劃；更深的凹陷則會被拒絕。</translation>
    </message>
    <message>
        <source>The field</source>
        <translation>此田區</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>「%1」</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corners, %2.</source>
        <translation>
            <numerusform>%1：%n 個節點，%2。</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing can be imported from this file:</source>
        <translation>此檔案中沒有可匯入的內容：</translation>
    </message>
    <message>
        <source>This feature cannot be imported:</source>
        <translation>此圖徵無法匯入：</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>錯誤：%1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>Read &amp;holes as obstacles</source>
        <translation>將孔洞讀取為障礙物(&amp;H)</translation>
    </message>
    <message>
        <source>A polygon&apos;s holes (ponds, buildings) become the field&apos;s obstacles, which the machine keeps out of; unchecked, a polygon with holes is not imported.</source>
        <translation>多邊形的孔洞（池塘、建築物）會成為田區的障礙物，機具不會進入；若不勾選，含孔洞的多邊形將不會匯入。</translation>
    </message>
    <message>
        <source>&amp;Partfields in the file:</source>
        <translation>檔案中的田塊(&amp;P)：</translation>
    </message>
    <message>
        <source>Read &amp;holes and obstacles</source>
        <translation>讀取孔洞與障礙物(&amp;H)</translation>
    </message>
    <message>
        <source>The boundary&apos;s holes (ponds, buildings) and the partfield&apos;s obstacles become the field&apos;s obstacles, which the machine keeps out of; unchecked, a boundary with holes is not imported and obstacles are not read.</source>
        <translation>邊界的孔洞（池塘、建物）與田塊的障礙物會成為田區的障礙物，機具會避開；不勾選時，有孔洞的邊界不會匯入，障礙物也不會讀取。</translation>
    </message>
    <message>
        <source>This partfield cannot be imported:</source>
        <translation>此田塊無法匯入：</translation>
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
    <message>
        <source>Field</source>
        <translation>田區</translation>
    </message>
    <message>
        <source>Furrow: the field and the plan&apos;s path</source>
        <translation>Furrow：田區與規劃路徑</translation>
    </message>
</context>
<context>
    <name>furrow::GisFeatureModel</name>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>圖層</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>圖徵</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名稱</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>節點數</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面積</translation>
    </message>
    <message>
        <source>%1, part %2 of %3</source>
        <translation>%1，第 %2 部分（共 %3 個）</translation>
    </message>
</context>
<context>
    <name>furrow::IsoxmlPartfieldModel</name>
    <message>
        <source>This partfield has no boundary (a polygon of type 1): it cannot be imported.</source>
        <translation>此田塊沒有邊界（類型 1 的多邊形）：無法匯入。</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>未註明</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <source>Partfield</source>
        <translation>田塊</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>識別碼</translation>
    </message>
    <message>
        <source>Stated area</source>
        <translation>註明面積</translation>
    </message>
    <message>
        <source>Boundary</source>
        <translation>邊界</translation>
    </message>
    <message>
        <source>Holes</source>
        <translation>孔洞</translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation>障礙物</translation>
    </message>
</context>
<context>
    <name>furrow::Language</name>
    <message>
        <source>System language</source>
        <translation>系統語言</translation>
    </message>
</context>
<context>
    <name>furrow::MainWindow</name>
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
    <message>
        <source>&amp;New</source>
        <translation>新增(&amp;N)</translation>
    </message>
    <message>
        <source>Start a project with an empty field to draw, keeping the machine and the plan settings</source>
        <translation>以空白田區開始新專案以便繪製，並保留機具與規劃設定</translation>
    </message>
    <message>
        <source>&amp;Import Field…</source>
        <translation>匯入田區(&amp;I)…</translation>
    </message>
    <message>
        <source>Replace the field of this project by one from a CSV or GeoJSON file (undoable)</source>
        <translation>以 CSV 或 GeoJSON 檔案中的田區取代此專案的田區（可復原）</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>儲存(&amp;S)</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>儲存專案</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存新檔(&amp;A)…</translation>
    </message>
    <message>
        <source>Save the project to another file</source>
        <translation>將專案儲存至其他檔案</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>還原(&amp;V)</translation>
    </message>
    <message>
        <source>Drop the unsaved changes and read the project&apos;s file again</source>
        <translation>捨棄未儲存的變更，重新讀取專案檔案</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>還原</translation>
    </message>
    <message>
        <source>Drop every change since the project was saved and read “%1” again?</source>
        <translation>要捨棄專案上次儲存後的所有變更，並重新讀取「%1」嗎？</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>清除清單(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>復原(&amp;U)</translation>
    </message>
    <message>
        <source>Undo the last edit</source>
        <translation>復原上一次編輯</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>Redo the edit last undone</source>
        <translation>重做上一次復原的編輯</translation>
    </message>
    <message>
        <source>&amp;Draw Field</source>
        <translation>繪製田區(&amp;D)</translation>
    </message>
    <message>
        <source>Draw a new field corner by corner (the current one is replaced when it is closed)</source>
        <translation>逐一點出節點繪製新田區（封閉後即取代目前的田區）</translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation>關閉(&amp;O)</translation>
    </message>
    <message>
        <source>0.1 m</source>
        <translation>0.1 公尺</translation>
    </message>
    <message>
        <source>&amp;1 m</source>
        <translation>1 公尺(&amp;1)</translation>
    </message>
    <message>
        <source>10 &amp;m</source>
        <translation>10 公尺(&amp;M)</translation>
    </message>
    <message>
        <source>Place corners on a %1 m grid</source>
        <translation>將節點放在 %1 公尺的格線上</translation>
    </message>
    <message>
        <source>Place corners where clicked</source>
        <translation>將節點放在點按的位置</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>偏好設定(&amp;P)…</translation>
    </message>
    <message>
        <source>Language, units of area, snapping</source>
        <translation>語言、面積單位、貼齊格線</translation>
    </message>
    <message>
        <source>Zoom in on the middle of the view</source>
        <translation>以檢視中央為中心放大</translation>
    </message>
    <message>
        <source>Zoom out from the middle of the view</source>
        <translation>以檢視中央為中心縮小</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>開啟最近的檔案(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>匯出(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編輯(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Snap to Grid</source>
        <translation>貼齊格線(&amp;S)</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>主工具列</translation>
    </message>
    <message>
        <source>&amp;Toolbar</source>
        <translation>工具列(&amp;T)</translation>
    </message>
    <message>
        <source>Show or hide the dock “%1”</source>
        <translation>顯示或隱藏「%1」面板</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>節點</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>圖表</translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation>情境</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;開啟時&gt;</translation>
    </message>
    <message>
        <source>Edit history</source>
        <translation>編輯記錄</translation>
    </message>
    <message>
        <source>History</source>
        <translation>記錄</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>未儲存的變更</translation>
    </message>
    <message>
        <source>“%1” has changes that are not saved.</source>
        <translation>「%1」有尚未儲存的變更。</translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation>要先儲存再繼續嗎？</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已儲存 %1</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>儲存專案</translation>
    </message>
    <message>
        <source>Furrow projects (*.furrow)</source>
        <translation>Furrow 專案 (*.furrow)</translation>
    </message>
    <message>
        <source>Reverted to %1</source>
        <translation>已還原為 %1</translation>
    </message>
    <message>
        <source>Import Field</source>
        <translation>匯入田區</translation>
    </message>
    <message>
        <source>Import field “%1”</source>
        <translation>匯入田區「%1」</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>Cannot Save</source>
        <translation>無法儲存</translation>
    </message>
    <message>
        <source>The project could not be saved to “%1”:</source>
        <translation>無法將專案儲存至「%1」：</translation>
    </message>
    <message>
        <source>Nothing was lost: the project is still open, and the file as it was before.</source>
        <translation>沒有任何資料遺失：專案仍然開啟，檔案也維持原狀。</translation>
    </message>
    <message>
        <source>Pass &amp;Numbers</source>
        <translation>迴路編號(&amp;N)</translation>
    </message>
    <message>
        <source>Number the working passes in the order they are driven</source>
        <translation>依行駛順序為作業迴路編號</translation>
    </message>
    <message>
        <source>Driving &amp;Direction Arrows</source>
        <translation>行駛方向箭頭(&amp;D)</translation>
    </message>
    <message>
        <source>Mark each pass with the direction it is driven</source>
        <translation>在每條迴路上標示行駛方向</translation>
    </message>
    <message>
        <source>Play&amp;back Bar</source>
        <translation>播放列(&amp;B)</translation>
    </message>
    <message>
        <source>Show the bar that drives the tractor along the path</source>
        <translation>顯示讓曳引機沿路徑行駛的播放列</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已匯出 %1</translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation>無法匯出</translation>
    </message>
    <message>
        <source>Plan Fi&amp;gures</source>
        <translation>規劃數據(&amp;G)</translation>
    </message>
    <message>
        <source>Use the least headland that fits</source>
        <translation>使用可行的最窄頭地</translation>
    </message>
    <message>
        <source>Use a %1 m headland</source>
        <translation>使用 %1 公尺的頭地</translation>
    </message>
    <message>
        <source>The least headland in which every turn fits, as the planner found it</source>
        <translation>規劃程式找到的、每個轉彎都容納得下的最窄頭地</translation>
    </message>
    <message>
        <source>The report could not be written to “%1”:</source>
        <translation>無法將報表寫入「%1」：</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>Restore Unsaved Changes</source>
        <translation>還原未儲存的變更</translation>
    </message>
    <message>
        <source>Furrow did not close properly. “%1” had changes that were not saved (last kept %2).</source>
        <translation>Furrow 未正常關閉。「%1」有尚未儲存的變更（最後保留於 %2）。</translation>
    </message>
    <message>
        <source>Restore them? Otherwise they are deleted.</source>
        <translation>要還原這些變更嗎？否則將會刪除。</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>還原(&amp;R)</translation>
    </message>
    <message>
        <source>Restored the unsaved changes of “%1”.</source>
        <translation>已還原「%1」未儲存的變更。</translation>
    </message>
    <message>
        <source>Projects and fields (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;Furrow projects (*.furrow);;%1;;All files (*)</source>
        <translation>專案與田區 (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;Furrow 專案 (*.furrow);;%1;;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Fields (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)</source>
        <translation>田區 (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)</translation>
    </message>
    <message>
        <source>;;All files (*)</source>
        <translation>;;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Machine &amp;Envelope</source>
        <translation>機具掃掠範圍(&amp;E)</translation>
    </message>
    <message>
        <source>Draw the ground the whole machine, tractor and implement, sweeps along the path</source>
        <translation>繪製整部機具（曳引機與作業機）沿路徑掃過的地面</translation>
    </message>
    <message>
        <source>Use the least band that holds the machine</source>
        <translation>使用能容納機具的最窄迴路帶</translation>
    </message>
    <message>
        <source>Use a %1 m band</source>
        <translation>使用 %1 公尺的迴路帶</translation>
    </message>
    <message>
        <source>The least width with which the whole machine stays inside the boundary, as the planner found it</source>
        <translation>整部機具留在邊界內所需的最小寬度（由規劃程式求得）</translation>
    </message>
    <message>
        <source>&amp;Cells</source>
        <translation>區塊(&amp;C)</translation>
    </message>
    <message>
        <source>Outline the convex cells a field that is not convex or holds obstacles is planned on, with their driving order</source>
        <translation>描出非凸或含障礙物的田區據以規劃的凸區塊，並標示其行駛順序</translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;hexagon</source>
        <translation>謝志誠（1993）：六邊形(&amp;H)</translation>
    </message>
    <message>
        <source>Shieh (1993): the &amp;rectangle</source>
        <translation>謝志誠（1993）：矩形(&amp;R)</translation>
    </message>
    <message>
        <source>Open the rectangular field of Shieh (1993), Table 1</source>
        <translation>開啟謝志誠（1993）表 1 的矩形田區</translation>
    </message>
    <message>
        <source>A &amp;parcel with a notch and a pond</source>
        <translation>有缺口與池塘的田區(&amp;P)</translation>
    </message>
    <message>
        <source>Open a field that is not convex and holds a pond: planned on convex cells joined by transits</source>
        <translation>開啟非凸形且有池塘的田區：分成以區塊間移動相連的凸區塊規劃</translation>
    </message>
</context>
<context>
    <name>furrow::PlaybackBar</name>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Play the plan (Space)</source>
        <translation>播放規劃（空白鍵）</translation>
    </message>
    <message>
        <source>&amp;Speed</source>
        <translation>速度(&amp;S)</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Time in the plan</source>
        <translation>規劃中的時間</translation>
    </message>
    <message>
        <source>Elapsed time</source>
        <translation>經過時間</translation>
    </message>
    <message>
        <source>What the tractor does</source>
        <translation>曳引機的動作</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>No plan to play</source>
        <translation>沒有可播放的規劃</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暫停</translation>
    </message>
    <message>
        <source>Pause the plan (Space)</source>
        <translation>暫停播放規劃（空白鍵）</translation>
    </message>
</context>
<context>
    <name>furrow::PreferencesDialog</name>
    <message>
        <source>The language changes when Furrow is restarted.</source>
        <translation>重新啟動 Furrow 後才會變更語言。</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>偏好設定</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 公尺</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>關閉</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>語言(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Area unit:</source>
        <translation>面積單位(&amp;A)：</translation>
    </message>
    <message>
        <source>&amp;Snap corners to:</source>
        <translation>節點貼齊格線(&amp;S)：</translation>
    </message>
</context>
<context>
    <name>furrow::PresetStore</name>
    <message>
        <source>Give the preset a name.</source>
        <translation>請為預設集命名。</translation>
    </message>
    <message>
        <source>“%1” is the name of a built-in preset; choose another name.</source>
        <translation>「%1」是內建預設集的名稱；請選擇其他名稱。</translation>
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
    <name>furrow::ScenarioPanel</name>
    <message>
        <source>Run</source>
        <translation>執行</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>匯出 CSV…</translation>
    </message>
    <message>
        <source>Parameters of the current setup</source>
        <translation>目前設定的參數</translation>
    </message>
    <message>
        <source>Scenarios planned</source>
        <translation>已規劃的情境</translation>
    </message>
    <message>
        <source>%v of %m</source>
        <translation>%v / %m</translation>
    </message>
    <message>
        <source>Scenario figures</source>
        <translation>情境數據</translation>
    </message>
    <message>
        <source>Scenario chart</source>
        <translation>情境圖表</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>比較</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>參數</translation>
    </message>
    <message>
        <source>Values</source>
        <translation>數值</translation>
    </message>
    <message>
        <source>Grid with</source>
        <translation>交叉參數</translation>
    </message>
    <message>
        <source>Grid values</source>
        <translation>交叉數值</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>圖表</translation>
    </message>
    <message>
        <source>None</source>
        <translation>無</translation>
    </message>
    <message>
        <source>The paper&apos;s examples, planned on “%1”. Selecting a row loads its machine and settings onto your field.</source>
        <translation>論文中的範例，於「%1」上規劃。選取一列即可將其機具與設定載入您的田區。</translation>
    </message>
    <message>
        <source>With the current method (%1) this changes nothing.</source>
        <translation>在目前的耕犁工作法（%1）下，此參數不會造成任何改變。</translation>
    </message>
    <message>
        <source>Values: %1</source>
        <translation>數值：%1</translation>
    </message>
    <message>
        <source>Grid values: %1</source>
        <translation>交叉數值：%1</translation>
    </message>
    <message>
        <source>A grid needs two different parameters.</source>
        <translation>交叉比較需要兩個不同的參數。</translation>
    </message>
    <message>
        <source>More than %1 scenarios: use fewer values.</source>
        <translation>情境超過 %1 個：請減少數值。</translation>
    </message>
    <message>
        <source>These values do not fit the parameter.</source>
        <translation>這些數值不適用於此參數。</translation>
    </message>
    <message>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <source>%1 on “%2”</source>
        <translation>%1（「%2」）</translation>
    </message>
    <message>
        <source>Planning %1…</source>
        <translation>正在規劃 %1…</translation>
    </message>
    <message>
        <source>%1: cancelled after %2 of %3 scenarios.</source>
        <translation>%1：在 %3 個情境中規劃了 %2 個後取消。</translation>
    </message>
    <message>
        <source>%1: scenarios planned: %2.</source>
        <translation>%1：已規劃 %2 個情境。</translation>
    </message>
    <message>
        <source>Not plannable: %1 (see the row&apos;s tooltip).</source>
        <translation>無法規劃：%1 個（請見該列的工具提示）。</translation>
    </message>
    <message>
        <source>Load scenario “%1”</source>
        <translation>載入情境「%1」</translation>
    </message>
    <message>
        <source>Loaded “%1”. It was planned on “%2”; your field is kept.</source>
        <translation>已載入「%1」。此情境是在「%2」上規劃的；您的田區保持不變。</translation>
    </message>
    <message>
        <source>Loaded “%1”.</source>
        <translation>已載入「%1」。</translation>
    </message>
    <message>
        <source>%1 (not plannable)</source>
        <translation>%1（無法規劃）</translation>
    </message>
    <message>
        <source>No scenarios yet</source>
        <translation>尚無情境</translation>
    </message>
    <message>
        <source>Export scenarios as CSV</source>
        <translation>將情境匯出為 CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 檔案 (*.csv)</translation>
    </message>
    <message>
        <source>Could not write “%1”: %2</source>
        <translation>無法寫入「%1」：%2</translation>
    </message>
    <message>
        <source>Exported to “%1”.</source>
        <translation>已匯出到「%1」。</translation>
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
無法規劃：%2</translation>
    </message>
    <message>
        <source>%1
Warnings: %2</source>
        <translation>%1
警告：%2</translation>
    </message>
    <message>
        <source>Not plannable: %1</source>
        <translation>無法規劃：%1</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>情境</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>迴路數</translation>
    </message>
    <message>
        <source>Loops</source>
        <translation>繞圈數</translation>
    </message>
    <message>
        <source>Net path</source>
        <translation>淨作業路徑</translation>
    </message>
    <message>
        <source>Net time</source>
        <translation>淨作業時間</translation>
    </message>
    <message>
        <source>Turning path</source>
        <translation>轉彎路徑</translation>
    </message>
    <message>
        <source>Turning time</source>
        <translation>轉彎時間</translation>
    </message>
    <message>
        <source>Total time</source>
        <translation>總時間</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>覆蓋率</translation>
    </message>
    <message>
        <source>Efficiency</source>
        <translation>田間效率</translation>
    </message>
    <message>
        <source>%1 [m]</source>
        <translation>%1（公尺）</translation>
    </message>
    <message>
        <source>%1 [s]</source>
        <translation>%1（秒）</translation>
    </message>
    <message>
        <source>%1 [%]</source>
        <translation>%1（%）</translation>
    </message>
</context>
<context>
    <name>furrow::SetupPanel</name>
    <message>
        <source>Tractor</source>
        <translation>曳引機</translation>
    </message>
    <message>
        <source>Implement</source>
        <translation>作業機</translation>
    </message>
    <message>
        <source>Speeds</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>規劃</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>轉彎方式</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <source>Presets</source>
        <translation>預設集</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 公尺</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> 公里/小時</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Tractor length</source>
        <translation>曳引機長度</translation>
    </message>
    <message>
        <source>Change tractor length</source>
        <translation>變更曳引機長度</translation>
    </message>
    <message>
        <source>Tractor width</source>
        <translation>曳引機寬度</translation>
    </message>
    <message>
        <source>Change tractor width</source>
        <translation>變更曳引機寬度</translation>
    </message>
    <message>
        <source>Turning radius</source>
        <translation>迴轉半徑</translation>
    </message>
    <message>
        <source>Change turning radius</source>
        <translation>變更迴轉半徑</translation>
    </message>
    <message>
        <source>Gear-shift time</source>
        <translation>換檔時間</translation>
    </message>
    <message>
        <source>Change gear-shift time</source>
        <translation>變更換檔時間</translation>
    </message>
    <message>
        <source>Implement width</source>
        <translation>作業機寬度</translation>
    </message>
    <message>
        <source>Change implement width</source>
        <translation>變更作業機寬度</translation>
    </message>
    <message>
        <source>Pass spacing</source>
        <translation>迴路間距</translation>
    </message>
    <message>
        <source>Change pass spacing</source>
        <translation>變更迴路間距</translation>
    </message>
    <message>
        <source>Implement-to-tractor distance</source>
        <translation>作業機與曳引機距離</translation>
    </message>
    <message>
        <source>Change implement-to-tractor distance</source>
        <translation>變更作業機與曳引機距離</translation>
    </message>
    <message>
        <source>Mounted</source>
        <translation>懸掛式</translation>
    </message>
    <message>
        <source>Trailed</source>
        <translation>拖曳式</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>附掛方式</translation>
    </message>
    <message>
        <source>Change hitch</source>
        <translation>變更附掛方式</translation>
    </message>
    <message>
        <source>Kinematic length</source>
        <translation>運動學長度</translation>
    </message>
    <message>
        <source>Change kinematic length</source>
        <translation>變更運動學長度</translation>
    </message>
    <message>
        <source>Trailed units: the distance l_a from the tractor&apos;s rear axle to the implement&apos;s working point (Trendafilov 2018).</source>
        <translation>拖曳式機組：曳引機後軸至作業機作業點的距離 l_a（Trendafilov 2018）。</translation>
    </message>
    <message>
        <source>Forward speed</source>
        <translation>前進速度</translation>
    </message>
    <message>
        <source>Change forward speed</source>
        <translation>變更前進速度</translation>
    </message>
    <message>
        <source>Reverse speed</source>
        <translation>倒車速度</translation>
    </message>
    <message>
        <source>Change reverse speed</source>
        <translation>變更倒車速度</translation>
    </message>
    <message>
        <source>Turning speed</source>
        <translation>迴轉速度</translation>
    </message>
    <message>
        <source>Change turning speed</source>
        <translation>變更迴轉速度</translation>
    </message>
    <message>
        <source>Speed on turn curves</source>
        <translation>轉彎曲線段速度</translation>
    </message>
    <message>
        <source>Same as turning speed</source>
        <translation>與迴轉速度相同</translation>
    </message>
    <message>
        <source>Change speed on turn curves</source>
        <translation>變更轉彎曲線段速度</translation>
    </message>
    <message>
        <source>Speed on turn straights</source>
        <translation>轉彎直線段速度</translation>
    </message>
    <message>
        <source>Same as forward speed</source>
        <translation>與前進速度相同</translation>
    </message>
    <message>
        <source>Change speed on turn straights</source>
        <translation>變更轉彎直線段速度</translation>
    </message>
    <message>
        <source>Continuous plowing</source>
        <translation>連續耕法</translation>
    </message>
    <message>
        <source>Return plowing</source>
        <translation>來回耕法</translation>
    </message>
    <message>
        <source>Tillage method</source>
        <translation>耕犁工作法</translation>
    </message>
    <message>
        <source>Change tillage method</source>
        <translation>變更耕犁工作法</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <source>Headland width</source>
        <translation>頭地寬度</translation>
    </message>
    <message>
        <source>Change headland width</source>
        <translation>變更頭地寬度</translation>
    </message>
    <message>
        <source>Band width</source>
        <translation>迴路帶寬度</translation>
    </message>
    <message>
        <source>Change band width</source>
        <translation>變更迴路帶寬度</translation>
    </message>
    <message>
        <source>The least headland width in which every turn fits</source>
        <translation>能容納所有轉彎的最小頭地寬度</translation>
    </message>
    <message>
        <source>Loops all the way in</source>
        <translation>一路繞圈到中央</translation>
    </message>
    <message>
        <source>Number of zones</source>
        <translation>分區數目</translation>
    </message>
    <message>
        <source>Strips of equal width parallel to the guiding edge, numbered from it (Shieh 1993).</source>
        <translation>平行於基準邊的等寬條帶，自基準邊起依序編號（Shieh 1993）。</translation>
    </message>
    <message>
        <source>Change number of zones</source>
        <translation>變更分區數目</translation>
    </message>
    <message>
        <source>Start node</source>
        <translation>起始節點</translation>
    </message>
    <message>
        <source>The field corner where the rotation starts and which edge guides the passes.</source>
        <translation>繞行起始的田區節點，並決定由哪一條邊引導迴路方向。</translation>
    </message>
    <message>
        <source>Change start node</source>
        <translation>變更起始節點</translation>
    </message>
    <message>
        <source>Work the last strip with an overlapping pass</source>
        <translation>以一條重疊的迴路作業最後的條帶</translation>
    </message>
    <message>
        <source>Change working of the last strip</source>
        <translation>變更最後條帶的作業方式</translation>
    </message>
    <message>
        <source>Gathering</source>
        <translation>內轉耕法</translation>
    </message>
    <message>
        <source>From the zone&apos;s centre outwards</source>
        <translation>由分區中央向外</translation>
    </message>
    <message>
        <source>Casting</source>
        <translation>外轉耕法</translation>
    </message>
    <message>
        <source>From the outside towards the zone&apos;s centre</source>
        <translation>由外側向分區中央</translation>
    </message>
    <message>
        <source>Sequencing</source>
        <translation>單向耕法</translation>
    </message>
    <message>
        <source>From one side of the zone to the other</source>
        <translation>由分區的一側到另一側</translation>
    </message>
    <message>
        <source>Zone %1</source>
        <translation>分區 %1</translation>
    </message>
    <message>
        <source>Change method of zone %1</source>
        <translation>變更分區 %1 的耕法</translation>
    </message>
    <message>
        <source>Any</source>
        <translation>不限</translation>
    </message>
    <message>
        <source>L turn (leaves the corner unworked)</source>
        <translation>L 形轉彎（角落未作業）</translation>
    </message>
    <message>
        <source>Δ turn (with reversing)</source>
        <translation>Δ 形轉彎（含倒車）</translation>
    </message>
    <message>
        <source>α turn (forward loop)</source>
        <translation>α 形轉彎（前進繞圈）</translation>
    </message>
    <message>
        <source>Corner turns (continuous)</source>
        <translation>角落轉彎（連續耕法）</translation>
    </message>
    <message>
        <source>Change corner turns</source>
        <translation>變更角落轉彎</translation>
    </message>
    <message>
        <source>U turn</source>
        <translation>U 形轉彎</translation>
    </message>
    <message>
        <source>▽ turn (with reversing)</source>
        <translation>▽ 形轉彎（含倒車）</translation>
    </message>
    <message>
        <source>Figure-8 turn</source>
        <translation>8 字形轉彎</translation>
    </message>
    <message>
        <source>Ω turn</source>
        <translation>Ω 形轉彎</translation>
    </message>
    <message>
        <source>Oblong pear-shaped turn (trailed)</source>
        <translation>長梨形轉彎（拖曳式）</translation>
    </message>
    <message>
        <source>Shortened pear-shaped turn (trailed)</source>
        <translation>短梨形轉彎（拖曳式）</translation>
    </message>
    <message>
        <source>Eight-shaped turn (trailed)</source>
        <translation>8 字形轉彎（拖曳式）</translation>
    </message>
    <message>
        <source>Pass-end turns (return)</source>
        <translation>迴路端轉彎（來回耕法）</translation>
    </message>
    <message>
        <source>Change pass-end turns</source>
        <translation>變更迴路端轉彎</translation>
    </message>
    <message>
        <source>Shieh&apos;s rules</source>
        <translation>Shieh 的規則</translation>
    </message>
    <message>
        <source>Fastest turn that fits</source>
        <translation>可容納的最快轉彎</translation>
    </message>
    <message>
        <source>Turn choice</source>
        <translation>轉彎策略</translation>
    </message>
    <message>
        <source>Change turn choice</source>
        <translation>變更轉彎策略</translation>
    </message>
    <message>
        <source>Along the guiding edge</source>
        <translation>沿基準邊</translation>
    </message>
    <message>
        <source>At an angle</source>
        <translation>指定角度</translation>
    </message>
    <message>
        <source>Automatic (fastest plan)</source>
        <translation>自動（最快的規劃）</translation>
    </message>
    <message>
        <source>Driving direction</source>
        <translation>行駛方向</translation>
    </message>
    <message>
        <source>Change driving direction</source>
        <translation>變更行駛方向</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Counter-clockwise from the field&apos;s x axis (east).</source>
        <translation>自田區 x 軸（東）起逆時針計算。</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>角度</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>預設集</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>套用</translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation>另存為…</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>重新命名…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>刪除</translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation>%1（內建）</translation>
    </message>
    <message>
        <source>Apply preset “%1”</source>
        <translation>套用預設集「%1」</translation>
    </message>
    <message>
        <source>Applied preset “%1”.</source>
        <translation>已套用預設集「%1」。</translation>
    </message>
    <message>
        <source>Save Preset</source>
        <translation>儲存預設集</translation>
    </message>
    <message>
        <source>Name of the preset:</source>
        <translation>預設集名稱：</translation>
    </message>
    <message>
        <source>Replace Preset</source>
        <translation>取代預設集</translation>
    </message>
    <message>
        <source>A preset named “%1” exists. Replace it?</source>
        <translation>已有名為「%1」的預設集。要取代嗎？</translation>
    </message>
    <message>
        <source>Saved preset “%1”.</source>
        <translation>已儲存預設集「%1」。</translation>
    </message>
    <message>
        <source>Rename Preset</source>
        <translation>重新命名預設集</translation>
    </message>
    <message>
        <source>New name of the preset:</source>
        <translation>預設集的新名稱：</translation>
    </message>
    <message>
        <source>A preset named “%1” exists already; choose another name.</source>
        <translation>已有名為「%1」的預設集；請選擇其他名稱。</translation>
    </message>
    <message>
        <source>Renamed preset “%1” to “%2”.</source>
        <translation>已將預設集「%1」重新命名為「%2」。</translation>
    </message>
    <message>
        <source>Delete Preset</source>
        <translation>刪除預設集</translation>
    </message>
    <message>
        <source>Delete the preset “%1”?</source>
        <translation>要刪除預設集「%1」嗎？</translation>
    </message>
    <message>
        <source>Deleted preset “%1”.</source>
        <translation>已刪除預設集「%1」。</translation>
    </message>
    <message>
        <source>Set-up time per unworked place</source>
        <translation>每處未作業區的準備時間</translation>
    </message>
    <message>
        <source>Change set-up time per unworked place</source>
        <translation>變更每處未作業區的準備時間</translation>
    </message>
    <message>
        <source>Coming back to one place the plan leaves unworked and setting up to work it: the automatic direction and headland add it for every such place to the time to work the unworked land</source>
        <translation>返回規劃所留下的一處未作業區並準備作業所需的時間：自動選擇方向與頭地時，每一處這類區域都會將此時間計入未作業土地的作業時間</translation>
    </message>
    <message>
        <source>Field boundary</source>
        <translation>田區邊界</translation>
    </message>
    <message>
        <source>Hard: the whole machine stays inside</source>
        <translation>硬：整部機具留在田區內</translation>
    </message>
    <message>
        <source>Soft: passable (a farm road), turns may cross it</source>
        <translation>軟：可通行（如農路），轉彎時可越過</translation>
    </message>
    <message>
        <source>Change field boundary</source>
        <translation>變更田區邊界類型</translation>
    </message>
    <message>
        <source>Hard: the tractor&apos;s and the implement&apos;s outlines never leave the field. Soft: only the path is kept inside; the machine may swing over the edge in turns.</source>
        <translation>硬：曳引機與作業機的外廓絕不離開田區。軟：只有路徑保持在田區內；機具在轉彎時可能擺出邊界。</translation>
    </message>
    <message>
        <source>Boundary margin</source>
        <translation>邊界緩衝距離</translation>
    </message>
    <message>
        <source>A strip along the boundary that the machine keeps clear of.</source>
        <translation>沿邊界留出、機具不會進入的條帶。</translation>
    </message>
    <message>
        <source>Change boundary margin</source>
        <translation>變更邊界緩衝距離</translation>
    </message>
    <message>
        <source>Cell directions</source>
        <translation>區塊方向</translation>
    </message>
    <message>
        <source>One for the whole field</source>
        <translation>整個田區同一個</translation>
    </message>
    <message>
        <source>One per cell</source>
        <translation>每個區塊各自一個</translation>
    </message>
    <message>
        <source>Change cell directions</source>
        <translation>變更區塊方向</translation>
    </message>
    <message>
        <source>Fields that are not convex or hold obstacles are planned on convex cells: their passes all run in the plan&apos;s direction, or each cell&apos;s in the direction that plans it best. A convex field without obstacles is planned whole, and this changes nothing.</source>
        <translation>非凸或有障礙物的田區會切成凸區塊規劃：所有作業行程都沿計畫的方向，或每個區塊沿最適合它的方向。沒有障礙物的凸田區整塊規劃，此設定不影響它。</translation>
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
    <message>
        <source>Pass or turn</source>
        <translation>迴路或轉彎</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>長度</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>時間</translation>
    </message>
    <message>
        <source>Passes and turns</source>
        <translation>迴路與轉彎</translation>
    </message>
    <message>
        <source>The plan settings restrict the turns to this one.</source>
        <translation>規劃設定限定只能使用此轉彎方式。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: the turning radius is at most half the pass spacing, so a U turn.</source>
        <translation>Shieh 規則 4：迴轉半徑不超過迴路間距的一半，因此採用 U 形轉彎。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is wide enough for an Ω turn.</source>
        <translation>Shieh 規則 4：迴路之間容納不下 U 形轉彎，而頭地寬度足以進行 Ω 形轉彎。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 4: no U turn fits between the passes and the headland is too narrow for an Ω turn, so a reverse turn.</source>
        <translation>Shieh 規則 4：迴路之間容納不下 U 形轉彎，且頭地太窄無法進行 Ω 形轉彎，因此採用倒車轉彎。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: there is room for the α turn&apos;s loop on both sides of the corner.</source>
        <translation>Shieh 規則 3：角落兩側都有足夠空間容納 α 形轉彎的迴圈。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: no room for the α turn&apos;s loop, so a Δ turn.</source>
        <translation>Shieh 規則 3：沒有足夠空間容納 α 形轉彎的迴圈，因此採用 Δ 形轉彎。</translation>
    </message>
    <message>
        <source>Shieh&apos;s rule 3: the corners of the outermost loop use the sequence of Fig. 1.</source>
        <translation>Shieh 規則 3：最外圈的角落採用圖 1 的步驟。</translation>
    </message>
    <message>
        <source>The fastest of the turns that fit (turn policy “fastest”).</source>
        <translation>可容納的轉彎中最快的一種（轉彎策略「最快」）。</translation>
    </message>
    <message>
        <source>The rule&apos;s turn leaves the field here; this is the quickest turn that stays inside.</source>
        <translation>規則所定的轉彎在此處會超出田區；這是留在田區內最快的轉彎。</translation>
    </message>
    <message>
        <source>A corner under 3°: a plain curve; the sliver it leaves is reported as unworked.</source>
        <translation>小於 3° 的角落：以簡單曲線通過；留下的狹條列為未作業。</translation>
    </message>
    <message>
        <source>Turn %1: %2 at the end of pass %3</source>
        <translation>第 %1 次轉彎：%2（第 %3 條迴路末端）</translation>
    </message>
    <message>
        <source>Turn %1: %2 on loop %3</source>
        <translation>第 %1 次轉彎：%2（第 %3 圈）</translation>
    </message>
    <message>
        <source>Turn %1: %2</source>
        <translation>第 %1 次轉彎：%2</translation>
    </message>
    <message>
        <source>Pass %1 of %2</source>
        <translation>第 %1 條迴路（共 %2 條）</translation>
    </message>
    <message>
        <source>Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond the last pass is left (see “Work the last strip with an overlapping pass” in the setup).</source>
        <translation>規則 7 讓迴路在距最遠節點不到一個間距處結束；最後一條迴路外的條帶未作業（見「設定」中的「以一條重疊的迴路作業最後的條帶」）。</translation>
    </message>
    <message>
        <source>Beside a trailed implement off the tractor&apos;s line</source>
        <translation>拖曳式作業機偏離曳引機路線處的旁側</translation>
    </message>
    <message>
        <source>A trailed implement follows its hitch: after a turn it swings in behind the tractor for a few kinematic lengths, and on a curve it cuts inside, so it misses land beside its pass.</source>
        <translation>拖曳式作業機跟隨其牽引點：轉彎後需經過數個運動學長度才會擺回曳引機正後方，在彎道上則會向內切，因此會漏掉迴路旁的土地。</translation>
    </message>
    <message>
        <source>Working the unworked land afterwards</source>
        <translation>事後補作未作業土地</translation>
    </message>
    <message numerus="yes">
        <source>The unworked area at the implement&apos;s width and the working speed, and %1 to come back and set up at each of the %n unworked place(s)</source>
        <translation>
            <numerusform>以作業機寬度與作業速度處理未作業面積的時間，加上在 %n 處未作業區各花 %1 返回並準備作業</numerusform>
        </translation>
    </message>
    <message>
        <source>Total time with the unworked land</source>
        <translation>含未作業土地的總時間</translation>
    </message>
    <message>
        <source>What the automatic direction and headland minimise: the total time and the time to work the unworked land afterwards</source>
        <translation>自動選擇方向與頭地時要最小化的量：總時間加上事後補作未作業土地的時間</translation>
    </message>
    <message>
        <source>Machine past the boundary (hard)</source>
        <translation>機具超出邊界（硬）</translation>
    </message>
    <message>
        <source>Machine past the boundary (soft)</source>
        <translation>機具超出邊界（軟）</translation>
    </message>
    <message>
        <source>the implement</source>
        <translation>作業機</translation>
    </message>
    <message>
        <source>the tractor</source>
        <translation>曳引機</translation>
    </message>
    <message>
        <source>the path</source>
        <translation>路徑</translation>
    </message>
    <message>
        <source>Farthest out: %1 in %2, at (%3 m, %4 m)</source>
        <translation>最遠超出處：%1，於「%2」，位置（%3 公尺，%4 公尺）</translation>
    </message>
    <message>
        <source>Nearest to the boundary: %1 in %2, %3 inside</source>
        <translation>最接近邊界處：%1，於「%2」，在邊界內 %3</translation>
    </message>
    <message>
        <source>A trailed implement runs its kinematic length behind the tractor: the turn drives on past the corner and back onto the next edge before it, far enough for the implement to work the corner, as far as the field allows.</source>
        <translation>拖曳式作業機位於曳引機後方一個運動學長度處：轉彎時先駛過角落，再於角落之前回到下一條邊上，距離足以讓作業機作業到角落，在田區允許的範圍內。</translation>
    </message>
    <message>
        <source>Within obstacles&apos; safety margins</source>
        <translation>障礙物安全距離內</translation>
    </message>
    <message>
        <source>Cells not planned</source>
        <translation>未規劃的區塊</translation>
    </message>
    <message>
        <source>Land within an obstacle&apos;s safety margin, which the whole machine keeps clear of.</source>
        <translation>障礙物安全距離內的土地，整部機具都不會進入。</translation>
    </message>
    <message>
        <source>A part (cell) of the field too small or too narrow for any plan of this machine.</source>
        <translation>田區中太小或太窄、此機具無法進行任何規劃的部分（區塊）。</translation>
    </message>
    <message>
        <source>Cells</source>
        <translation>區塊</translation>
    </message>
    <message>
        <source>Cells planned</source>
        <translation>已規劃的區塊</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>The field is not convex or holds obstacles: it is cut into convex cells along the driving direction, each planned on its own and joined to the next by a transit</source>
        <translation>田區不是凸多邊形或含有障礙物：沿行駛方向切分為多個凸區塊，各自規劃，並以區塊間移動與下一個區塊相連</translation>
    </message>
    <message>
        <source>Transits between cells</source>
        <translation>區塊間移動</translation>
    </message>
    <message>
        <source>Transit time (with gear shifts)</source>
        <translation>移動時間（含換檔）</translation>
    </message>
    <message>
        <source>Inside the boundary %1, less the obstacles</source>
        <translation>邊界內 %1，扣除障礙物</translation>
    </message>
    <message>
        <source>Cell %1</source>
        <translation>區塊 %1</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>未規劃</translation>
    </message>
    <message numerus="yes">
        <source>Driven %1 of %2: %n pass(es) at %3°, %4, reached by a transit of %5</source>
        <translation>
            <numerusform>行駛順序第 %1 個（共 %2 個）：%n 條迴路，方向 %3°，%4，區塊間移動 %5</numerusform>
        </translation>
    </message>
    <message>
        <source>Not planned (%1): too small or too narrow for any plan of this machine</source>
        <translation>未規劃（%1）：對此機具的任何規劃而言太小或太窄</translation>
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
