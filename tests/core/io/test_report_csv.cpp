// SPDX-License-Identifier: GPL-3.0-or-later
// The report's CSV files (io/report_csv.h) and the per-pass table (io/pass_table.h), read back
// with the tests' own RFC 4180 reader and checked column by column against the plans' own
// figures; names with commas and quotes; the C locale whatever the user's locale.
#include "cell_fields.h"
#include "csv_reader.h"
#include "io/cell_table.h"
#include "io/pass_table.h"
#include "io/report_csv.h"
#include "model/names.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "turns/turn_catalogue.h"

#include <QLocale>
#include <QTest>

#include <algorithm>
#include <locale>
#include <set>
#include <sstream>

using namespace furrow;

namespace {

// A C++ locale with a decimal comma and grouping, as a German user's: the files must not follow it.
struct GermanNumbers : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
};

Plan planOf(const Preset &preset, Method method, BoundaryKind boundary = BoundaryKind::Soft, double margin = 0.0)
{
    PlanSettings settings = preset.settings;
    settings.method = method;
    settings.boundary = boundary;
    settings.boundaryMargin = margin;
    auto plan = planField(shiehHexagonField(), preset.machine, settings);
    if (!plan.ok())
        qFatal("the test plan cannot be made");
    return std::move(plan).value();
}

// A number as the C locale reads it; fails the test on anything else.
double number(const QString &text)
{
    bool ok = false;
    const double value = QLocale::c().toDouble(text, &ok);
    if (!ok)
        qWarning("not a C-locale number: %s", qPrintable(text));
    return ok ? value : std::nan("");
}

QString text(const char *s) { return QString::fromUtf8(s); }

constexpr double kHardMargin = 0.5; // [m] a margin no default has, so its column is checked

// The summary's keys and values for a plan, written out here from PlanStatistics (not from
// summaryEntries) so the CSV is checked against the plan itself.
QList<QPair<QString, double>> expectedFigures(const Plan &plan)
{
    const PlanStatistics &s = plan.statistics;
    return {{"field_area_m2", s.fieldArea},
            {"passes", double(s.passes)},
            {"loops", double(s.loops)},
            {"net_length_m", s.netLength},
            {"turning_length_m", s.turningLength},
            {"net_time_s", s.netTime},
            {"turning_time_s", s.turningTime},
            {"total_time_s", s.totalTime},
            {"reverse_length_m", s.reverseLength},
            {"gear_shifts", double(s.gearShifts)},
            {"worked_area_m2", s.workedArea},
            {"coverage_ratio", s.coverageRatio},
            {"double_worked_area_m2", s.doubleWorkedArea},
            {"efficiency", s.efficiency},
            {"direction_deg", plan.direction * 180.0 / kPi},
            {"headland_m", plan.headlandWidth},
            {"unworked_area_m2", s.unworkedArea},
            {"unworked_explained_m2", s.unworkedExplained},
            {"unworked_places", double(s.unworkedPlaces)},
            {"cleanup_time_s", s.cleanupTime},
            {"objective_s", s.objective},
            {"boundary_margin_m", plan.settings.boundaryMargin},
            {"boundary_excursion_m", s.boundaryExcursion},
            {"cells", double(plan.cells.size())},
            {"cells_planned", double(std::count_if(plan.cells.begin(), plan.cells.end(),
                                                   [](const PlanCell &c) { return c.order >= 0; }))},
            {"cell_transit_length_m", s.cellTransitLength},
            {"cell_transit_time_s", s.cellTransitTime}};
}

} // namespace

class TestReportCsv : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void summaryColumnsAreThePlansFigures();
    void summaryQuotesNamesAndKeepsFailures();
    void cLocaleUnderGermanLocale();
    void passTableFollowsThePlan();
    void passTableCsvColumns();
    void fieldQuoting_data();
    void fieldQuoting();
    void cellPlansListTheirCells_data();
    void cellPlansListTheirCells();
    void convexPlanHasNoCellColumns();

private:
    Plan continuous_; ///< Shieh's Fig. 10 plan: loops with corner turns, passes with U turns
    Plan trailed_;    ///< Trendafilov's machine, return method: pear and eight turns
    Plan hard_;       ///< Shieh's, return method, a hard boundary with a margin
};

void TestReportCsv::initTestCase()
{
    continuous_ = planOf(shiehPreset(), Method::Continuous);
    trailed_ = planOf(trendafilovPreset(), Method::Return);
    hard_ = planOf(shiehPreset(), Method::Return, BoundaryKind::Hard, kHardMargin);
    QVERIFY(continuous_.passes.size() > 2 && trailed_.passes.size() > 2);
    // The two plans must use different turns, or the union of turns_ columns is not tested.
    std::set<std::string> a, b;
    for (const auto &[turnName, count] : continuous_.statistics.turns)
        a.insert(turnName);
    for (const auto &[turnName, count] : trailed_.statistics.turns)
        b.insert(turnName);
    QVERIFY(a != b);
}

void TestReportCsv::cleanup()
{
    std::locale::global(std::locale::classic());
    QLocale::setDefault(QLocale::c());
}

void TestReportCsv::summaryColumnsAreThePlansFigures()
{
    const std::vector<const Plan *> plans {&continuous_, &trailed_, &hard_};
    const QByteArray csv = QByteArray::fromStdString(summaryCsv({{"continuous", planFigures(continuous_), {}},
                                                                 {"trailed", planFigures(trailed_), {}},
                                                                 {"hard", planFigures(hard_), {}}}));
    QVERIFY(csv.endsWith("\r\n"));
    const auto records = test::readCsv(QString::fromUtf8(csv));
    QVERIFY(records);
    QCOMPARE(records->size(), 4);
    const QStringList &header = records->front();
    QCOMPARE(header.front(), text("name"));

    // turns_<name> for every turn type in any plan, in the catalogue's order, where the
    // JSON has its "turns" object (after gear_shifts).
    QStringList turnColumns;
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        if (std::any_of(plans.begin(), plans.end(),
                        [&](const Plan *plan) { return plan->statistics.turns.count(name(entry.type)) > 0; }))
            turnColumns << text("turns_") + text(name(entry.type));
    // Then the turns the planner builds outside the catalogue (a trailed unit's keyhole), by name.
    std::set<std::string> others;
    for (const Plan *plan : plans)
        for (const auto &turn : plan->statistics.turns) {
            // The pair, not a structured binding: clang 14 does not capture those in lambdas.
            const std::string &turnName = turn.first;
            if (std::none_of(turnCatalogue().begin(), turnCatalogue().end(),
                             [&](const TurnCatalogueEntry &entry) { return turnName == name(entry.type); }))
                others.insert(turnName);
        }
    for (const std::string &turnName : others)
        turnColumns << text("turns_") + QString::fromStdString(turnName);
    QVERIFY(turnColumns.size() >= 3);
    const auto figures = expectedFigures(continuous_);
    QStringList expectedHeader {text("name")};
    for (const auto &[key, value] : figures) {
        // The boundary's kind (a word, not a figure) comes just before its margin.
        if (key == text("boundary_margin_m"))
            expectedHeader << text("boundary");
        expectedHeader << key;
        if (key == text("gear_shifts"))
            expectedHeader << turnColumns;
    }
    // The cells' setting (a word) after the cells' figures, last.
    expectedHeader << text("cell_directions");
    QCOMPARE(header, expectedHeader);

    for (std::size_t row = 0; row < plans.size(); ++row) {
        const Plan &plan = *plans[row];
        const QStringList &record = records->at(qsizetype(row) + 1);
        QCOMPARE(record.size(), header.size());
        QCOMPARE(record.front(), text(row == 0 ? "continuous" : row == 1 ? "trailed" : "hard"));
        for (const auto &[key, value] : expectedFigures(plan)) {
            const QString cell = record.at(header.indexOf(key));
            QVERIFY2(number(cell) == value, qPrintable(key + text(": ") + cell)); // every digit: the same double
        }
        QCOMPARE(record.at(header.indexOf(text("passes"))).toInt(), int(plan.passes.size()));
        QCOMPARE(record.at(header.indexOf(text("boundary"))), text(row == 2 ? "hard" : "soft"));
        QCOMPARE(record.at(header.indexOf(text("cell_directions"))), text("field"));
        for (const QString &column : turnColumns) {
            const std::string turnName = column.mid(6).toStdString();
            const auto it = plan.statistics.turns.find(turnName);
            const int count = it == plan.statistics.turns.end() ? 0 : it->second;
            QCOMPARE(record.at(header.indexOf(column)), QString::number(count));
            int counted = 0;
            for (const PlanTurn &turn : plan.turns)
                counted += name(turn.type) == turnName ? 1 : 0;
            QCOMPARE(count, counted);
        }
    }
}

void TestReportCsv::summaryQuotesNamesAndKeepsFailures()
{
    const std::string awkward = "North \"big\" field, east";
    const std::string why = "The headland leaves nothing of the field,\nwiden it";
    SummaryCsvOptions options;
    options.nameKey = "scenario";
    options.problemColumn = true;
    const std::string csv = summaryCsv({{awkward, planFigures(continuous_), {}}, {"failed", std::nullopt, why}}, options);
    QVERIFY(csv.find("\"North \"\"big\"\" field, east\"") != std::string::npos);
    const auto records = test::readCsv(QString::fromStdString(csv));
    QVERIFY(records);
    QCOMPARE(records->size(), 3);
    const QStringList &header = records->front();
    QCOMPARE(header.front(), text("scenario"));
    QCOMPARE(header.back(), text("problem"));
    QCOMPARE(records->at(1).front(), QString::fromStdString(awkward));
    QVERIFY(records->at(1).back().isEmpty());
    // The plan that failed: its name, every figure empty, the reason whole.
    const QStringList &failed = records->at(2);
    QCOMPARE(failed.size(), header.size());
    QCOMPARE(failed.front(), text("failed"));
    for (qsizetype column = 1; column + 1 < failed.size(); ++column)
        QVERIFY2(failed.at(column).isEmpty(), qPrintable(header.at(column)));
    QCOMPARE(failed.back(), QString::fromStdString(why));
    // Only failures: no turns at all, so no turns_ columns, and still a header row.
    const auto none = test::readCsv(QString::fromStdString(summaryCsv({{"x", std::nullopt, "no"}}, options)));
    QVERIFY(none);
    QCOMPARE(none->size(), 2);
    for (const QString &key : none->front())
        QVERIFY(!key.startsWith(text("turns")));
    QCOMPARE(test::readCsv(QString::fromStdString(summaryCsv({})))->size(), 1);
}

void TestReportCsv::cLocaleUnderGermanLocale()
{
    std::locale::global(std::locale(std::locale::classic(), new GermanNumbers));
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    // The locale is in effect: a stream without imbue would write 1.234,5.
    std::ostringstream probe;
    probe << 1234.5;
    QCOMPARE(QString::fromStdString(probe.str()), text("1.234,5"));

    const auto summary = test::readCsv(QString::fromStdString(summaryCsv({{"a", planFigures(trailed_), {}}})));
    const auto passes = test::readCsv(QString::fromStdString(passTableCsv(trailed_)));
    QVERIFY(summary && passes);
    // The same column count in every record: no decimal comma split a number.
    for (const auto *records : {&*summary, &*passes})
        for (const QStringList &record : *records)
            QCOMPARE(record.size(), records->front().size());
    const QStringList &row = summary->at(1);
    QCOMPARE(number(row.at(summary->front().indexOf(text("net_length_m")))), trailed_.statistics.netLength);
    QCOMPARE(number(row.at(summary->front().indexOf(text("total_time_s")))), trailed_.statistics.totalTime);
    const QString length = passes->at(1).at(passes->front().indexOf(text("length_m")));
    QVERIFY(!length.contains(QLatin1Char(',')));
    QCOMPARE(number(length), (trailed_.passes[0].end - trailed_.passes[0].start).norm());
}

void TestReportCsv::passTableFollowsThePlan()
{
    for (const Plan *plan : {&continuous_, &trailed_}) {
        const std::vector<PassRow> rows = passTable(*plan);
        QCOMPARE(rows.size(), plan->passes.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            QCOMPARE(rows[i].number, int(i) + 1);
            QCOMPARE(rows[i].zone, plan->passes[i].zone + 1);
            QCOMPARE(rows[i].position, plan->passes[i].index);
            QCOMPARE(rows[i].length, (plan->passes[i].end - plan->passes[i].start).norm());
            QVERIFY(rows[i].length > 0.0);
        }
        QVERIFY(!rows.front().start); // nothing turns into the first pass
        QVERIFY(!rows.back().end);    // nor out of the last
        // Every pass-end turn of the plan, and only those, at the end of its pass and the
        // start of the next; it joins passes of the same zone.
        int ends = 0;
        for (const PassRow &row : rows)
            ends += row.end ? 1 : 0;
        int passEndTurns = 0;
        for (std::size_t t = 0; t < plan->turns.size(); ++t) {
            const PlanTurn &turn = plan->turns[t];
            if (turn.pass < 0)
                continue;
            ++passEndTurns;
            const PassRow &row = rows.at(std::size_t(turn.pass));
            QVERIFY(row.end);
            QCOMPARE(row.end->turnIndex, int(t));
            QCOMPARE(row.end->type, turn.type);
            QCOMPARE(row.end->alpha, turn.angle);
            QCOMPARE(row.end->length, turn.length);
            QCOMPARE(row.end->time, turn.time);
            QCOMPARE(row.end->reason, turn.reason);
            const PassRow &next = rows.at(std::size_t(turn.pass) + 1);
            QVERIFY(next.start);
            QCOMPARE(next.start->turnIndex, int(t));
            QCOMPARE(next.zone, row.zone);
        }
        QVERIFY(passEndTurns > 0);
        QCOMPARE(ends, passEndTurns);
    }
}

void TestReportCsv::passTableCsvColumns()
{
    const QStringList expectedHeader {
        "pass", "zone", "position", "length_m",
        "start_alpha_deg", "start_turn", "start_side", "start_turn_length_m", "start_turn_time_s", "start_reason",
        "end_alpha_deg", "end_turn", "end_side", "end_turn_length_m", "end_turn_time_s", "end_reason"};
    for (const Plan *plan : {&continuous_, &trailed_}) {
        const QByteArray csv = QByteArray::fromStdString(passTableCsv(*plan));
        QVERIFY(csv.endsWith("\r\n"));
        const auto records = test::readCsv(QString::fromUtf8(csv));
        QVERIFY(records);
        QCOMPARE(records->front(), expectedHeader);
        QCOMPARE(records->size(), qsizetype(plan->passes.size()) + 1);
        // The turn that ends pass i, found in the plan here rather than through passTable().
        std::map<int, const PlanTurn *> endTurn;
        for (const PlanTurn &turn : plan->turns)
            if (turn.pass >= 0)
                endTurn[turn.pass] = &turn;
        const auto checkEnd = [&](const QStringList &record, const QString &prefix, const PlanTurn *turn) {
            const auto cell = [&](const char *field) { return record.at(expectedHeader.indexOf(prefix + text(field))); };
            if (!turn) {
                for (const char *field : {"alpha_deg", "turn", "side", "turn_length_m", "turn_time_s", "reason"})
                    QVERIFY(cell(field).isEmpty());
                return;
            }
            QCOMPARE(number(cell("alpha_deg")), turn->angle * 180.0 / kPi);
            QCOMPARE(cell("turn"), text(name(turn->type)));
            QCOMPARE(cell("side"), text(name(turn->side)));
            QCOMPARE(number(cell("turn_length_m")), turn->length);
            QCOMPARE(number(cell("turn_time_s")), turn->time);
            QCOMPARE(cell("reason"), text(reasonKey(turn->reason)));
        };
        for (int i = 0; i < int(plan->passes.size()); ++i) {
            const QStringList &record = records->at(i + 1);
            QCOMPARE(record.size(), expectedHeader.size());
            const PlanPass &pass = plan->passes[std::size_t(i)];
            QCOMPARE(record.at(0).toInt(), i + 1);
            QCOMPARE(record.at(1).toInt(), pass.zone + 1);
            QCOMPARE(record.at(2).toInt(), pass.index);
            QCOMPARE(number(record.at(3)), (pass.end - pass.start).norm());
            const auto before = endTurn.find(i - 1);
            const auto after = endTurn.find(i);
            checkEnd(record, text("start_"), before == endTurn.end() ? nullptr : before->second);
            checkEnd(record, text("end_"), after == endTurn.end() ? nullptr : after->second);
        }
    }
    // Fig. 10's passes turn with U turns: R <= s / 2 (Shieh 1993, rule 4).
    const auto records = test::readCsv(QString::fromStdString(passTableCsv(continuous_)));
    QCOMPARE(records->at(1).at(expectedHeader.indexOf(text("end_turn"))), text("u"));
    QCOMPARE(records->at(1).at(expectedHeader.indexOf(text("end_reason"))), text("rule_u"));
    // Every reason has its own key.
    std::set<std::string> keys;
    for (TurnReason reason : {TurnReason::Restricted, TurnReason::RuleU, TurnReason::RuleOmega, TurnReason::RuleReverse,
                              TurnReason::RoomForAlpha, TurnReason::NoRoomDelta, TurnReason::OutermostLoop,
                              TurnReason::Fastest, TurnReason::FallbackFits, TurnReason::ShallowCorner})
        keys.insert(reasonKey(reason));
    QCOMPARE(keys.size(), std::size_t(10));
}

void TestReportCsv::fieldQuoting_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("written");
    QTest::newRow("plain") << "Hexagon 1" << "Hexagon 1";
    QTest::newRow("empty") << "" << "";
    QTest::newRow("comma") << "a,b" << "\"a,b\"";
    QTest::newRow("quote") << "12\" wide" << "\"12\"\" wide\"";
    QTest::newRow("line feed") << "a\nb" << "\"a\nb\"";
    QTest::newRow("carriage return") << "a\rb" << "\"a\rb\"";
    QTest::newRow("umlaut") << "Äcker Süd" << "Äcker Süd";
}

void TestReportCsv::fieldQuoting()
{
    QFETCH(QString, field);
    QFETCH(QString, written);
    QCOMPARE(QString::fromStdString(csvField(field.toStdString())), written);
    const std::string record = csvRecord({field.toStdString(), "x"});
    const auto records = test::readCsv(QString::fromStdString(record));
    QVERIFY(records);
    QCOMPARE(records->size(), 1);
    QCOMPARE(records->front(), (QStringList {field, text("x")}));
}

void TestReportCsv::cellPlansListTheirCells_data()
{
    QTest::addColumn<bool>("pond");
    QTest::addColumn<bool>("perCell");
    QTest::addColumn<double>("angle"); // [deg] the plan's driving direction
    QTest::newRow("L") << false << false << 0.0;
    QTest::newRow("pond") << true << false << 0.0;
    // Away from the cells' long sides, so that their own best directions differ from it.
    QTest::newRow("L at 30 degrees") << false << false << 30.0;
    QTest::newRow("L at 30 degrees, per cell") << false << true << 30.0;
    QTest::newRow("pond at 120 degrees, per cell") << true << true << 120.0;
}

void TestReportCsv::cellPlansListTheirCells()
{
    QFETCH(bool, pond);
    QFETCH(bool, perCell);
    const CellDirections directions = perCell ? CellDirections::PerCell : CellDirections::Field;
    QFETCH(double, angle);
    const Field field = pond ? test::pondField() : test::lShapedField();
    PlanSettings settings = test::cellSettings();
    settings.cellDirections = directions;
    settings.direction.angle = radians(angle);
    const auto planned = planField(field, test::cellMachine(), settings);
    QVERIFY(planned.ok());
    const Plan &plan = planned.value();
    QVERIFY(plan.cells.size() >= 2);

    // The summary names the setting the cells were planned under.
    const auto summary = test::readCsv(QString::fromStdString(summaryCsv({{"cells", planFigures(plan), {}}})));
    QVERIFY(summary);
    QCOMPARE(summary->front().last(), text("cell_directions"));
    QCOMPARE(summary->at(1).last(), text(directions == CellDirections::PerCell ? "per_cell" : "field"));

    // The cells' table read back: one row per cell, the planned ones in driving order, each
    // with its own ranges' counts, and the transits adding up to the plan's statistics.
    const auto cells = test::readCsv(QString::fromStdString(cellTableCsv(plan)));
    QVERIFY(cells);
    QCOMPARE(cells->size(), qsizetype(plan.cells.size()) + 1);
    const QStringList header = cells->front();
    QCOMPARE(header.size(), qsizetype(cellTableColumns().size()));
    const auto column = [&header](const char *key) {
        const qsizetype at = header.indexOf(text(key));
        if (at < 0)
            qFatal("no column %s", key);
        return at;
    };
    double transitLength = 0.0;
    double transitTime = 0.0;
    double area = 0.0;
    int expectedOrder = 1;
    std::set<int> listed;
    std::set<double> directionsSeen; // [deg]
    for (qsizetype r = 1; r < cells->size(); ++r) {
        const QStringList &record = cells->at(r);
        QCOMPARE(record.size(), header.size());
        const int index = record.at(column("cell")).toInt() - 1;
        QVERIFY(index >= 0 && std::size_t(index) < plan.cells.size());
        QVERIFY(listed.insert(index).second);
        const PlanCell &cell = plan.cells[std::size_t(index)];
        if (cell.order >= 0) {
            QCOMPARE(record.at(column("order")).toInt(), expectedOrder);
            QCOMPARE(cell.order + 1, expectedOrder);
            ++expectedOrder;
        } else {
            QVERIFY(record.at(column("order")).isEmpty());
        }
        QCOMPARE(record.at(column("method")), text(name(cell.method)));
        QCOMPARE(number(record.at(column("headland_m"))), cell.headlandWidth);
        QCOMPARE(record.at(column("passes")).toInt(), cell.passCount);
        QCOMPARE(record.at(column("turns")).toInt(), cell.turnCount);
        QCOMPARE(record.at(column("loops")).toInt(), cell.loopCount);
        double length = 0.0;
        for (int i = cell.firstPiece; i < cell.firstPiece + cell.pieceCount; ++i)
            length += plan.pieces[std::size_t(i)].length;
        QVERIFY(qAbs(number(record.at(column("length_m"))) - length) < 1e-6);
        QVERIFY(number(record.at(column("time_s"))) > 0.0 || cell.pieceCount == 0);
        // Each cell's own direction, in degrees, as the last column.
        QCOMPARE(column("direction_deg"), header.size() - 1);
        const double direction = number(record.at(column("direction_deg")));
        QCOMPARE(direction, degrees(cell.direction));
        QVERIFY(direction >= 0.0 && direction < 180.0);
        directionsSeen.insert(direction);
        transitLength += number(record.at(column("transit_length_m")));
        transitTime += number(record.at(column("transit_time_s")));
        area += number(record.at(column("area_m2")));
    }
    QCOMPARE(int(listed.size()), int(plan.cells.size()));
    // One direction for the whole field: the plan's, in [0, 180).
    if (directions == CellDirections::Field) {
        QCOMPARE(directionsSeen.size(), std::size_t(1));
        QVERIFY(qAbs(*directionsSeen.begin() - std::fmod(angle, 180.0)) < 1e-9);
    }
    QVERIFY(plan.statistics.cellTransitLength > 0.0);
    QVERIFY(qAbs(transitLength - plan.statistics.cellTransitLength) < 1e-6);
    QVERIFY(qAbs(transitTime - plan.statistics.cellTransitTime) < 1e-6);
    // The cells cover the field less the obstacles and their margins.
    QVERIFY(area <= field.netArea() + 1e-3);
    QVERIFY(area > 0.9 * field.netArea());

    // The passes' table names each pass's cell, as the cells' ranges hold them.
    const auto passes = test::readCsv(QString::fromStdString(passTableCsv(plan)));
    QVERIFY(passes);
    QCOMPARE(passes->front().last(), text("cell"));
    QCOMPARE(passes->size(), qsizetype(plan.passes.size()) + 1);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        for (int p = cell.firstPass; p < cell.firstPass + cell.passCount; ++p)
            QCOMPARE(passes->at(p + 1).last().toInt(), int(c) + 1);
    }
}

void TestReportCsv::convexPlanHasNoCellColumns()
{
    // A convex field's files as before: no cell column, a cells' table of its header only.
    QVERIFY(trailed_.cells.empty());
    const auto passes = test::readCsv(QString::fromStdString(passTableCsv(trailed_)));
    QVERIFY(passes);
    QVERIFY(!passes->front().contains(text("cell")));
    QCOMPARE(passes->front().size(), qsizetype(passTableColumns().size()));
    const auto cells = test::readCsv(QString::fromStdString(cellTableCsv(trailed_)));
    QVERIFY(cells);
    QCOMPARE(cells->size(), 1);
    QVERIFY(cellTable(trailed_).empty());
}

QTEST_GUILESS_MAIN(TestReportCsv)
#include "test_report_csv.moc"
