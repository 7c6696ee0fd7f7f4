// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli turns, run as a program: the CSV parses back with the exact header and the
// turn library's figures; the papers' numbers come out; bad input exits 2 with a reason.
#include "geometry/vec2.h"
#include "model/presets.h"
#include "turns/turn_catalogue.h"

#include <QProcess>
#include <QTest>

#include <charconv>
#include <cmath>
#include <optional>

using namespace furrow;

namespace {

constexpr const char *kHeader =
    "alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,headland_min_m,passes,headland_m,time_s,feasible";
constexpr int kColumns = 13;
constexpr int kProcessTimeoutMs = 60000; // a guard against a hung process, not a measurement
constexpr double kPrinted = 1e-6;         // [m], [s] the CSV has 6 decimals

struct Run {
    int exitCode {-1};
    QString out;
    QString err;
};

Run runCli(const QStringList &args)
{
    QProcess process;
    process.start(QStringLiteral(FURROW_CLI_PATH), QStringList {QStringLiteral("turns")} + args);
    Run run;
    if (!process.waitForFinished(kProcessTimeoutMs) || process.exitStatus() != QProcess::NormalExit) {
        process.kill();
        process.waitForFinished();
        return run;
    }
    run.exitCode = process.exitCode();
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

// A number as the C locale writes it, the whole field.
std::optional<double> number(const QString &field)
{
    const QByteArray text = field.toLatin1();
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.constData(), text.constData() + text.size(), value);
    if (ec != std::errc() || ptr != text.constData() + text.size() || text.isEmpty())
        return std::nullopt;
    return value;
}

struct Row {
    QStringList fields;
    double value(int column) const { return number(fields.at(column)).value_or(std::nan("")); }
};

// Splits the CSV and checks its shape; fails the test through the returned flag.
std::vector<Row> parse(const QString &csv, bool &ok)
{
    ok = false;
    QStringList lines = csv.split(QLatin1Char('\n'));
    if (lines.isEmpty() || lines.takeFirst() != QLatin1String(kHeader) || !lines.endsWith(QString()))
        return {};
    lines.removeLast(); // after the final newline
    std::vector<Row> rows;
    for (const QString &line : lines) {
        Row row {line.split(QLatin1Char(','))};
        if (row.fields.size() != kColumns)
            return {};
        rows.push_back(row);
    }
    ok = true;
    return rows;
}

const Row *find(const std::vector<Row> &rows, double alpha, const char *turn, const char *direction)
{
    for (const Row &row : rows)
        if (std::abs(row.value(0) - alpha) < 1e-9 && row.fields[1] == QLatin1String(turn) && row.fields[2] == QLatin1String(direction))
            return &row;
    return nullptr;
}

} // namespace

class TestTurnsCommand : public QObject {
    Q_OBJECT

private slots:
    void help();
    void csvParsesBack();
    void paperNumbers();
    void shiehNumbers();
    void optionsOverridePreset();
    void negativeAngles();
    void badInput_data();
    void badInput();
};

void TestTurnsCommand::help()
{
    const Run run = runCli({QStringLiteral("--help")});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains(QStringLiteral("--alpha FROM:TO:STEP")));
    QVERIFY(run.out.contains(QStringLiteral("s/tan α")));
    QVERIFY(run.out.contains(QStringLiteral("exterior")));
}

void TestTurnsCommand::csvParsesBack()
{
    const Run run = runCli({QStringLiteral("--alpha"), QStringLiteral("20:90:10")});
    QCOMPARE(run.exitCode, 0);
    bool ok = false;
    const std::vector<Row> rows = parse(run.out, ok);
    QVERIFY2(ok, qPrintable(run.out.left(300)));
    // One row for every angle and every turn: the trailed ones left and right, the others any.
    const Machine machine = trendafilovPreset().machine;
    std::size_t index = 0;
    for (int deg = 20; deg <= 90; deg += 10)
        for (const TurnCatalogueEntry &entry : turnCatalogue()) {
            const std::vector<TurnSide> sides = entry.sided ? std::vector<TurnSide> {TurnSide::Left, TurnSide::Right}
                                                            : std::vector<TurnSide> {TurnSide::Any};
            for (const TurnSide side : sides) {
                QVERIFY(index < rows.size());
                const Row &row = rows[index++];
                QCOMPARE(row.value(0), double(deg));
                QCOMPARE(row.fields[1], QString::fromLatin1(name(entry.type)));
                QCOMPARE(row.fields[2], QString::fromLatin1(name(side)));
                const auto turn = buildTurn(entry.type, machine, deg * kPi / 180.0, side);
                QCOMPARE(row.fields[12], turn.ok() ? QStringLiteral("1") : QStringLiteral("0"));
                if (!turn.ok()) {
                    for (int column = 3; column < 12; ++column)
                        QVERIFY2(row.fields[column].isEmpty(), qPrintable(row.fields.join(QLatin1Char(','))));
                    continue;
                }
                // Reals with at least 4 decimals, in the C locale; whole numbers where whole.
                for (const int column : {0, 3, 4, 5, 6, 8, 10, 11}) {
                    const QString &field = row.fields[column];
                    QVERIFY2(number(field).has_value(), qPrintable(field));
                    QVERIFY2(field.indexOf(QLatin1Char('.')) >= 0 && field.size() - field.indexOf(QLatin1Char('.')) - 1 >= 4, qPrintable(field));
                }
                bool whole = false;
                QCOMPARE(row.fields[7].toInt(&whole), turn->gearShifts);
                QVERIFY(whole);
                QCOMPARE(row.fields[9].toInt(&whole), turn->passes);
                QVERIFY(whole);
                QVERIFY(std::abs(row.value(3) - turn->curvedLength) < kPrinted);
                QVERIFY(std::abs(row.value(4) - turn->straightLength) < kPrinted);
                QVERIFY(std::abs(row.value(5) - turn->reverseLength) < kPrinted);
                QVERIFY(std::abs(row.value(6) - turn->length) < kPrinted);
                QVERIFY(std::abs(row.value(8) - turn->headlandDepth) < kPrinted);
                QVERIFY(std::abs(row.value(10) - turn->headlandWidth) < kPrinted);
                QVERIFY(std::abs(row.value(11) - turn->time) < kPrinted);
            }
        }
    QCOMPARE(rows.size(), index);
    QCOMPARE(rows.size(), std::size_t(8 * 14));
}

void TestTurnsCommand::paperNumbers()
{
    // Trendafilov (2018), the default machine: B 3.6, l_a 3, R 3.7, 3 and 7 km/h. At 60
    // degrees: shortened pear = 2 pi R + 2 (R - l_a) + B / sin(alpha); oblong pear left
    // E = 0.5B (cos a + 1) + R (1 - cos a) + l_a sin a, k = 2.
    const Run run = runCli({QStringLiteral("--alpha=60")});
    QCOMPARE(run.exitCode, 0);
    bool ok = false;
    const std::vector<Row> rows = parse(run.out, ok);
    QVERIFY(ok);
    QCOMPARE(rows.size(), std::size_t(14));
    const double a = kPi / 3;
    const Row *shortened = find(rows, 60, "shortened_pear", "right");
    QVERIFY(shortened);
    const double length = 2 * kPi * 3.7 + 2 * (3.7 - 3.0) + 3.6 / std::sin(a);
    QVERIFY(std::abs(shortened->value(6) - length) < kPrinted);
    QVERIFY(std::abs(shortened->value(11) - (2 * kPi * 3.7 / (3 / 3.6) + (length - 2 * kPi * 3.7) / (7 / 3.6))) < kPrinted);
    const Row *oblong = find(rows, 60, "oblong_pear", "left");
    QVERIFY(oblong);
    const double E = 0.5 * 3.6 * (std::cos(a) + 1) + 3.7 * (1 - std::cos(a)) + 3.0 * std::sin(a);
    QVERIFY(std::abs(oblong->value(8) - E) < kPrinted);
    QCOMPARE(oblong->fields[9], QStringLiteral("2"));
    QVERIFY(std::abs(oblong->value(10) - 7.2) < kPrinted);
    // s = 3.6 < 2R = 7.4: no U turn, with the reason on stderr.
    const Row *u = find(rows, 60, "u", "any");
    QVERIFY(u);
    QCOMPARE(u->fields[12], QStringLiteral("0"));
    QVERIFY2(run.err.contains(QStringLiteral("U turn")) && run.err.contains(QStringLiteral("7.4 m")), qPrintable(run.err));
}

void TestTurnsCommand::shiehNumbers()
{
    // Shieh (1993), R 1400 mm, s 3000 mm: U 4598 mm, figure-8 13 395 mm, corners L 2199,
    // alpha 9397, delta 4999, outer corner 6799 mm (about 32.6 s); no omega turn (s > 2R).
    const Run run = runCli({QStringLiteral("--preset"), QStringLiteral("shieh1993"), QStringLiteral("--alpha"), QStringLiteral("90")});
    QCOMPARE(run.exitCode, 0);
    bool ok = false;
    const std::vector<Row> rows = parse(run.out, ok);
    QVERIFY(ok);
    const struct { const char *turn; double mm; } expected[] = {
        {"u", 4598}, {"figure8", 13395}, {"l", 2199}, {"alpha", 9397}, {"delta", 4999}, {"outer_corner", 6799}};
    for (const auto &e : expected) {
        const Row *row = find(rows, 90, e.turn, "any");
        QVERIFY(row);
        QVERIFY2(std::abs(row->value(6) * 1000 - e.mm) <= 0.5, e.turn);
    }
    QVERIFY(std::abs(find(rows, 90, "outer_corner", "any")->value(11) - 32.6) < 0.05);
    QCOMPARE(find(rows, 90, "outer_corner", "any")->fields[7], QStringLiteral("4"));
    QCOMPARE(find(rows, 90, "omega", "any")->fields[12], QStringLiteral("0"));
}

void TestTurnsCommand::optionsOverridePreset()
{
    // R 1600 mm on top of the Shieh preset: reverse 5227 mm with 200 mm reversed, omega
    // 6631 mm, figure-8 14 880 mm, and now no U turn.
    const Run run = runCli({QStringLiteral("--preset=shieh1993"), QStringLiteral("--radius"), QStringLiteral("1.6"),
                            QStringLiteral("--alpha"), QStringLiteral("90:90:1")});
    QCOMPARE(run.exitCode, 0);
    bool ok = false;
    const std::vector<Row> rows = parse(run.out, ok);
    QVERIFY(ok);
    QVERIFY(std::abs(find(rows, 90, "reverse", "any")->value(6) * 1000 - 5227) <= 0.5);
    QVERIFY(std::abs(find(rows, 90, "reverse", "any")->value(5) * 1000 - 200) <= 0.5);
    QCOMPARE(find(rows, 90, "reverse", "any")->fields[7], QStringLiteral("2"));
    QVERIFY(std::abs(find(rows, 90, "omega", "any")->value(6) * 1000 - 6631) <= 0.5);
    QVERIFY(std::abs(find(rows, 90, "figure8", "any")->value(6) * 1000 - 14880) <= 0.5);
    QCOMPARE(find(rows, 90, "u", "any")->fields[12], QStringLiteral("0"));

    // Speeds in km/h and the shift time: the delta turn at 90 degrees on the default machine.
    const Run slow = runCli({QStringLiteral("--alpha"), QStringLiteral("90"), QStringLiteral("--reverse-speed"), QStringLiteral("1.8"),
                             QStringLiteral("--shift-time"), QStringLiteral("10"), QStringLiteral("--implement-width"), QStringLiteral("4"),
                             QStringLiteral("--spacing"), QStringLiteral("4")});
    QCOMPARE(slow.exitCode, 0);
    const std::vector<Row> slowRows = parse(slow.out, ok);
    QVERIFY(ok);
    const double R = 3.7;
    const double delta = 2 * R / fromKmh(7.0) + R * kPi / 2 / 0.5 + 2 * 10.0; // forward 7 km/h, reverse 1.8 km/h
    QVERIFY2(std::abs(find(slowRows, 90, "delta", "any")->value(11) - delta) < kPrinted, qPrintable(find(slowRows, 90, "delta", "any")->fields[11]));
    const double shortened = 2 * kPi * R + 2 * (R - 3.0) + 4.0; // B / sin(90) with B = 4
    QVERIFY(std::abs(find(slowRows, 90, "shortened_pear", "left")->value(6) - shortened) < kPrinted);
}

void TestTurnsCommand::negativeAngles()
{
    // Negative alpha mirrors the trailed turns: left at -40 is right at 40.
    const Run run = runCli({QStringLiteral("--alpha"), QStringLiteral("-40:40:80")});
    QCOMPARE(run.exitCode, 0);
    bool ok = false;
    const std::vector<Row> rows = parse(run.out, ok);
    QVERIFY(ok);
    QCOMPARE(rows.size(), std::size_t(28));
    for (const char *turn : {"oblong_pear", "shortened_pear", "eight"}) {
        const Row *negativeLeft = find(rows, -40, turn, "left");
        const Row *positiveRight = find(rows, 40, turn, "right");
        QVERIFY(negativeLeft && positiveRight);
        for (int column = 3; column < kColumns; ++column)
            QCOMPARE(negativeLeft->fields[column], positiveRight->fields[column]);
    }
}

void TestTurnsCommand::badInput_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("reason");
    const auto row = [](const char *name, QStringList args, const char *reason) {
        QTest::newRow(name) << args << QString::fromUtf8(reason);
    };
    row("no alpha", {}, "needs --alpha");
    row("alpha not a number", {"--alpha", "sixty"}, "FROM:TO:STEP");
    row("alpha two parts", {"--alpha", "20:90"}, "FROM:TO:STEP");
    row("alpha four parts", {"--alpha", "20:90:10:1"}, "FROM:TO:STEP");
    row("alpha comma decimal", {"--alpha", "20,5"}, "FROM:TO:STEP");
    row("alpha NaN", {"--alpha", "nan"}, "FROM:TO:STEP");
    row("alpha above 90", {"--alpha", "20:95:5"}, "between -90 and 90");
    row("alpha below -90", {"--alpha", "-100"}, "between -90 and 90");
    row("alpha zero", {"--alpha", "0"}, "includes 0");
    row("alpha crosses zero", {"--alpha", "-30:30:10"}, "includes 0");
    row("step zero", {"--alpha", "20:90:0"}, "step");
    row("step negative", {"--alpha", "20:90:-5"}, "step");
    row("from above to", {"--alpha", "80:20:5"}, "greater than TO");
    row("too many angles", {"--alpha", "1:90:0.00001"}, "at most");
    row("radius zero", {"--alpha", "60", "--radius", "0"}, "turning radius");
    row("radius negative", {"--alpha", "60", "--radius", "-3"}, "turning radius");
    row("radius NaN", {"--alpha", "60", "--radius", "nan"}, "turning radius");
    row("radius not a number", {"--alpha", "60", "--radius", "3,7"}, "--radius");
    row("width zero", {"--alpha", "60", "--implement-width", "0"}, "implement width");
    row("width negative", {"--alpha", "60", "--implement-width", "-1"}, "implement width");
    row("spacing wider than implement", {"--alpha", "60", "--spacing", "5"}, "pass spacing");
    row("curve speed zero", {"--alpha", "60", "--curve-speed", "0"}, "curved parts");
    row("kinematic length negative", {"--alpha", "60", "--kinematic-length", "-2"}, "kinematic length");
    row("unknown preset", {"--alpha", "60", "--preset", "nope"}, "unknown preset");
    row("unknown option", {"--alpha", "60", "--angle", "60"}, "unknown option");
    row("stray argument", {"--alpha", "60", "field.csv"}, "field.csv");
    row("value missing", {"--alpha"}, "needs a value");
}

void TestTurnsCommand::badInput()
{
    QFETCH(QStringList, args);
    QFETCH(QString, reason);
    const Run run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.out.isEmpty(), qPrintable(run.out.left(200))); // no partial CSV
    QVERIFY2(run.err.contains(reason), qPrintable(run.err));
}

QTEST_GUILESS_MAIN(TestTurnsCommand)
#include "test_turns_command.moc"
