// SPDX-License-Identifier: GPL-3.0-or-later
// The objective of the automatic choices (stats/objective.h, issue 9 part 4): the plan's total
// time plus the time to work the land it leaves. `--headland auto` weighs the least k·B that
// plans and the next two, `--direction auto` every direction its search plans in full; over
// random fields (fixed seed) the choice is never worse by the objective than any of those
// candidates planned here on their own, and where the quickest candidate leaves clearly more
// land unworked the objective picks another.
#include "io/project_file.h"
#include "model/presets.h"
#include "planning/shieh_tables.h"
#include "planning/direction_search.h"
#include "planning/planner.h"
#include "random_fields.h"
#include "stats/objective.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace furrow;

namespace {

constexpr double kRelativeTolerance = 1e-9; // the same plan, its times added in another order
constexpr int kFurtherHeadlands = 2;        // the automatic headland's candidates after the least

bool hasConnector(const Plan &plan)
{
    return std::any_of(plan.warnings.begin(), plan.warnings.end(),
                       [](const Problem &p) { return p.code == ProblemCode::PlanConnectorUsed; });
}

PlanSettings returnSettings(const Machine &machine, bool fastest)
{
    PlanSettings settings;
    settings.method = Method::Return;
    settings.policy = fastest ? TurnPolicy::Fastest : TurnPolicy::Paper;
    settings.headlandWidth.reset();
    settings.coverRemainder = false; // rule 7's strip left: the candidates differ in land worked
    (void)machine;
    return settings;
}

} // namespace

class TestObjective : public QObject {
    Q_OBJECT

private slots:
    void cleanupTimeIsTheStatedFormula();
    void setUpTimeInTheProjectFile();
    void planStatesBothTerms();
    void automaticHeadlandNeverWorseThanItsCandidates();
    void automaticDirectionNeverWorseThanItsCandidates();
};

void TestObjective::cleanupTimeIsTheStatedFormula()
{
    Machine machine;
    machine.implementWidth = 4.0;
    machine.forwardSpeed = 2.5;
    machine.unworkedSetUpTime = 90.0;
    // 1 000 m2 at 4 m x 2.5 m/s = 100 s, and three places at 90 s.
    QCOMPARE(cleanupTime(1000.0, 3, machine), 100.0 + 3 * 90.0);
    QCOMPARE(cleanupTime(0.0, 0, machine), 0.0);
    // Rounding below zero area is no land.
    QCOMPARE(cleanupTime(-1e-9, 0, machine), 0.0);
    QCOMPARE(Machine().unworkedSetUpTime, 60.0);
    machine.unworkedSetUpTime = -1.0;
    QVERIFY(hasErrors(validate(machine)));
    machine.unworkedSetUpTime = kMaximumUnworkedSetUpTime + 1.0;
    QVERIFY(hasErrors(validate(machine)));
}

void TestObjective::setUpTimeInTheProjectFile()
{
    Project project;
    project.name = "objective";
    project.field = shiehRectangleField();
    project.machine = shiehPreset().machine;
    project.machine.unworkedSetUpTime = 75.25;
    const std::string text = projectToJson(project);
    // A number in the file, as every machine number: the C locale's point, exact on reading.
    QVERIFY2(text.find("\"unworked_setup_time_s\": 75.25") != std::string::npos, text.c_str());
    const Loaded<Project> again = projectFromJson(text, "objective.furrow");
    QVERIFY(again.ok());
    QCOMPARE(again.value->machine.unworkedSetUpTime, 75.25);
    QVERIFY(*again.value == project);
    // A file from before the setting: the default.
    // It is the machine's last key: cut from the comma before it to the end of its value.
    std::string older = text;
    const std::size_t at = older.find("\"unworked_setup_time_s\"");
    const std::size_t comma = older.rfind(',', at);
    older.erase(comma, older.find_first_of("\n}", at) - comma);
    const Loaded<Project> old = projectFromJson(older, "older.furrow");
    QVERIFY2(old.ok(), older.c_str());
    QCOMPARE(old.value->machine.unworkedSetUpTime, Machine().unworkedSetUpTime);
}

void TestObjective::planStatesBothTerms()
{
    std::mt19937 random(4);
    const Field field = testing::randomConvexField(random, 80.0, 120.0);
    Machine machine = testing::randomMachine(random);
    const auto plan = planField(field, machine, returnSettings(machine, true));
    QVERIFY(plan.ok());
    const PlanStatistics &s = plan.value().statistics;
    QVERIFY(s.unworkedArea > 0.0);
    QCOMPARE(s.unworkedPlaces, int(plan.value().unworked.size()));
    QCOMPARE(s.cleanupTime, cleanupTime(s.unworkedArea, s.unworkedPlaces, machine));
    QCOMPARE(s.objective, s.totalTime + s.cleanupTime);
    // Without coverage the plan knows no clean-up: the objective is its time.
    PlanSettings fixed = returnSettings(machine, true);
    fixed.headlandWidth = plan.value().headlandWidth;
    const auto quick = planField(field, machine, fixed, PlanOptions {false, false});
    QVERIFY(quick.ok());
    QCOMPARE(quick.value().statistics.objective, quick.value().statistics.totalTime);
}

void TestObjective::automaticHeadlandNeverWorseThanItsCandidates()
{
    constexpr int kFields = 24;
    constexpr unsigned kSeed = 94;
    std::mt19937 random(kSeed);
    int compared = 0, notQuickest = 0, moreLand = 0;
    double mostLand = 0.0; // [m2] the most land the choice works beyond the quickest candidate
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 40.0, 160.0);
        Machine machine = testing::randomMachine(random);
        machine.unworkedSetUpTime = i % 2 == 0 ? 60.0 : 600.0;
        const PlanSettings settings = returnSettings(machine, i % 3 == 0);
        const auto chosen = planField(field, machine, settings);
        if (!chosen.ok())
            continue;
        // The least headland that plans: the first the automatic headland finds.
        PlanOptions least;
        least.anyDirection = true;
        const auto first = planField(field, machine, settings, least);
        QVERIFY(first.ok());
        const double k0 = std::round(first.value().headlandWidth / machine.implementWidth);
        const double objective = chosen.value().statistics.objective;
        const QByteArray where = "field " + QByteArray::number(i);
        QVERIFY2(chosen.value().headlandWidth >= first.value().headlandWidth - 1e-9, where.constData());
        QVERIFY2(chosen.value().headlandWidth <= (k0 + kFurtherHeadlands) * machine.implementWidth + 1e-9,
                 where.constData());
        // Each candidate planned with its headland fixed: where no plain move joins two passes,
        // it is the automatic headland's own candidate.
        double quickestTime = std::numeric_limits<double>::infinity(), quickestUnworked = 0.0, quickestCleanup = 0.0;
        for (int k = 0; k <= kFurtherHeadlands; ++k) {
            PlanSettings fixed = settings;
            fixed.headlandWidth = (k0 + k) * machine.implementWidth;
            const auto candidate = planField(field, machine, fixed);
            if (!candidate.ok() || hasConnector(candidate.value()))
                continue;
            const PlanStatistics &c = candidate.value().statistics;
            QVERIFY2(objective <= c.objective * (1.0 + kRelativeTolerance),
                     (where + " headland " + QByteArray::number(*fixed.headlandWidth) + ": chosen "
                      + QByteArray::number(objective, 'f', 3) + " s, candidate " + QByteArray::number(c.objective, 'f', 3))
                         .constData());
            if (c.totalTime < quickestTime) {
                quickestTime = c.totalTime;
                quickestUnworked = c.unworkedArea;
                quickestCleanup = c.cleanupTime;
            }
            ++compared;
        }
        // The quickest candidate lost for the land it leaves (its area or its places).
        if (chosen.value().statistics.totalTime > quickestTime * (1.0 + kRelativeTolerance)) {
            QVERIFY2(chosen.value().statistics.cleanupTime < quickestCleanup, where.constData());
            ++notQuickest;
            moreLand += chosen.value().statistics.unworkedArea < quickestUnworked ? 1 : 0;
            mostLand = std::max(mostLand, quickestUnworked - chosen.value().statistics.unworkedArea);
        }
    }
    qInfo("%d candidates compared; the objective picked another than the quickest on %d fields, "
          "one working more land on %d (at most %.0f m2 more)",
          compared, notQuickest, moreLand, mostLand);
    QVERIFY(compared >= kFields);
    QVERIFY(notQuickest >= 2);
    QVERIFY(moreLand >= 1);
}

void TestObjective::automaticDirectionNeverWorseThanItsCandidates()
{
    constexpr int kFields = 8;
    constexpr unsigned kSeed = 2609;
    std::mt19937 random(kSeed);
    int compared = 0, notQuickest = 0;
    double mostLand = 0.0; // [m2] the most land the choice works beyond the quickest candidate
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 200.0);
        Machine machine = testing::randomMachine(random);
        machine.unworkedSetUpTime = i % 2 == 0 ? 60.0 : 600.0;
        PlanSettings settings = returnSettings(machine, i % 2 == 0);
        settings.headlandWidth = 2.0 * machine.implementWidth + machine.turningRadius;
        settings.direction.mode = DrivingDirection::Mode::Auto;
        planning::DirectionSearchStats stats;
        PlanOptions options;
        options.directionStats = &stats;
        const auto chosen = planField(field, machine, settings, options);
        if (!chosen.ok())
            continue;
        const QByteArray where = "field " + QByteArray::number(i);
        // The candidates: the kWeighedDirections quickest directions the search planned in
        // full, each planned here on its own.
        QVERIFY2(!stats.planned.empty(), where.constData());
        const double objective = chosen.value().statistics.objective;
        double quickest = std::numeric_limits<double>::infinity(), quickestUnworked = 0.0;
        PlanSettings fixed = settings;
        fixed.direction.mode = DrivingDirection::Mode::Angle;
        std::vector<PlanStatistics> planned;
        for (double direction : stats.planned) {
            fixed.direction.angle = direction;
            const auto candidate = planField(field, machine, fixed);
            QVERIFY2(candidate.ok(), where.constData());
            planned.push_back(candidate.value().statistics);
        }
        std::sort(planned.begin(), planned.end(),
                  [](const PlanStatistics &a, const PlanStatistics &b) { return a.totalTime < b.totalTime; });
        planned.resize(std::min<std::size_t>(planned.size(), kWeighedDirections));
        for (const PlanStatistics &c : planned) {
            QVERIFY2(objective <= c.objective * (1.0 + kRelativeTolerance),
                     (where + ": chosen " + QByteArray::number(objective, 'f', 3) + " s, candidate "
                      + QByteArray::number(c.objective, 'f', 3))
                         .constData());
            if (c.totalTime < quickest) {
                quickest = c.totalTime;
                quickestUnworked = c.unworkedArea;
            }
            ++compared;
        }
        // The quickest of them is the time search's, which the objective may pass over.
        QVERIFY2(std::abs(quickest - stats.quickestTime) <= kRelativeTolerance * quickest, where.constData());
        if (chosen.value().statistics.totalTime > quickest * (1.0 + kRelativeTolerance)) {
            ++notQuickest;
            mostLand = std::max(mostLand, quickestUnworked - chosen.value().statistics.unworkedArea);
        }
    }
    qInfo("%d directions compared; the objective picked another than the quickest on %d fields, working at most "
          "%.0f m2 more land",
          compared, notQuickest, mostLand);
    QVERIFY(compared >= kFields * 2);
    QVERIFY(notQuickest >= 1);
}

QTEST_GUILESS_MAIN(TestObjective)
#include "test_objective.moc"
