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
#include "stats/coverage.h"
#include "stats/objective.h"
#include "test_scale.h"

#include <QTest>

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
    void cornerBoundBelowTheWeighedLand();
    void automaticHeadlandAndDirectionNeverWorseThanTheirCandidates();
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

// The bound the automatic choices prune their candidates by (stats/objective.h
// cleanupLowerBound: the corners' unworked land alone) never exceeds the clean-up time the
// weighing finds, over random fields, machines and both methods; where a candidate is weighed
// after the bound, its figures are weighUnworkedLand's; the pentagon's five corner gaps are
// all found whole.
void TestObjective::cornerBoundBelowTheWeighedLand()
{
    const int kFields = testing::scaledCount(40, 10);
    constexpr unsigned kSeed = 1211;
    std::mt19937 random(kSeed);
    int checked = 0, bounded = 0, placesFound = 0, trailed = 0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 40.0, 250.0);
        const Machine machine = testing::randomMachine(random);
        PlanSettings settings = returnSettings(machine, i % 2 == 0);
        if (i % 3 == 2) {
            settings.method = Method::Continuous;
            settings.bandWidth = 2.0 * machine.implementWidth;
        }
        settings.direction.mode = DrivingDirection::Mode::Angle;
        settings.direction.angle = 0.1 * i;
        const auto planned = planField(field, machine, settings, PlanOptions {false, false});
        if (!planned.ok())
            continue;
        Plan plan = planned.value();
        const QByteArray where = "field " + QByteArray::number(i);
        const double bound = cleanupLowerBound(plan);
        const UnworkedAtCorners corners = unworkedAtCorners(plan.field.boundary, plan.pieces, machine);
        Plan weighed = plan;
        weighUnworkedLand(weighed);
        const PlanStatistics &w = weighed.statistics;
        QVERIFY2(corners.area <= w.unworkedArea, (where + " area " + QByteArray::number(corners.area) + " vs "
                                                  + QByteArray::number(w.unworkedArea)).constData());
        QVERIFY2(corners.places <= w.unworkedPlaces, (where + " places " + QByteArray::number(corners.places) + " vs "
                                                      + QByteArray::number(w.unworkedPlaces)).constData());
        QVERIFY2(bound <= w.cleanupTime, where.constData());
        // Below the objective: weighed as weighUnworkedLand weighs; at its time: not weighed.
        Plan below = plan;
        QVERIFY2(weighUnworkedLandBelow(below, std::numeric_limits<double>::infinity()), where.constData());
        QCOMPARE(below.statistics.unworkedArea, w.unworkedArea);
        QCOMPARE(below.statistics.unworkedPlaces, w.unworkedPlaces);
        QCOMPARE(below.statistics.objective, w.objective);
        Plan reached = plan;
        QVERIFY2(!weighUnworkedLandBelow(reached, plan.statistics.totalTime + bound), where.constData());
        QCOMPARE(reached.statistics.objective, plan.statistics.objective);
        ++checked;
        bounded += bound > 0.0 ? 1 : 0;
        placesFound += corners.places > 0 ? 1 : 0;
        trailed += machine.hitch == Hitch::Trailed ? 1 : 0;
    }
    qInfo("%d plans: the bound above zero on %d, a whole corner gap found on %d (%d trailed)", checked, bounded,
          placesFound, trailed);
    QVERIFY(checked >= kFields / 2);
    QVERIFY(bounded >= checked / 2);
    QVERIFY(placesFound >= checked / 4);
    QVERIFY(trailed >= 2);

    // The pentagon (tests/benchmarks): its unworked places are its five corners' tips.
    Field pentagon;
    for (const Vec2 &p : std::vector<Vec2> {{0, 0}, {1000, 0}, {1140, 590}, {500, 1090}, {-140, 590}})
        pentagon.boundary.push_back(p);
    Machine machine = shiehPreset().machine;
    machine.implementWidth = machine.passSpacing = 3.0;
    machine.turningRadius = 5.0;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    const auto plan = planField(pentagon, machine, settings);
    QVERIFY(plan.ok());
    const UnworkedAtCorners corners = unworkedAtCorners(pentagon.boundary, plan.value().pieces, machine);
    QCOMPARE(plan.value().statistics.unworkedPlaces, 5);
    QCOMPARE(corners.places, 5);
    QVERIFY(corners.area <= plan.value().statistics.unworkedArea);
    // Short of it by the rounding it allows for (Boost.Geometry's grid along 3.7 km of boundary).
    QVERIFY(corners.area >= 0.5 * plan.value().statistics.unworkedArea);
}

// `--direction auto`, with the headland fixed or automatic (the least k·B that plans and the
// next two, each with its own direction search): weighing a candidate only where its time and
// the corners' bound do not already reach the best objective found (over every headland so
// far) picks the very plan that weighing every candidate of every headland picks, with fewer
// coverages.
void TestObjective::automaticHeadlandAndDirectionNeverWorseThanTheirCandidates()
{
    const int kFields = testing::scaledCount(12, 4);
    constexpr unsigned kSeed = 3110;
    std::mt19937 random(kSeed);
    int compared = 0, fewer = 0, automatic = 0, trailed = 0;
    int weighedPruned = 0, weighedAll = 0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 50.0, 150.0);
        Machine machine = testing::randomMachine(random);
        machine.unworkedSetUpTime = i % 2 == 0 ? 60.0 : 300.0;
        PlanSettings settings = returnSettings(machine, i % 2 == 1);
        if (i % 3 == 2)
            settings.headlandWidth = 2.0 * machine.implementWidth + machine.turningRadius;
        settings.direction.mode = DrivingDirection::Mode::Auto;
        planning::DirectionSearchStats pruned, every;
        PlanOptions options;
        options.directionStats = &pruned;
        const auto plan = planField(field, machine, settings, options);
        options.pruneWeighing = false;
        options.directionStats = &every;
        const auto unpruned = planField(field, machine, settings, options);
        const QByteArray where = "field " + QByteArray::number(i);
        QVERIFY2(plan.ok() == unpruned.ok(), where.constData());
        if (!plan.ok())
            continue;
        const PlanStatistics &s = plan.value().statistics;
        QCOMPARE(plan.value().headlandWidth, unpruned.value().headlandWidth);
        QCOMPARE(plan.value().direction, unpruned.value().direction);
        QCOMPARE(s.totalTime, unpruned.value().statistics.totalTime);
        QCOMPARE(s.objective, unpruned.value().statistics.objective);
        QCOMPARE(s.unworkedPlaces, unpruned.value().statistics.unworkedPlaces);
        QCOMPARE(s.objective, s.totalTime + s.cleanupTime);
        QVERIFY2(pruned.weighed <= every.weighed, where.constData());
        ++compared;
        fewer += pruned.weighed < every.weighed ? 1 : 0;
        automatic += settings.headlandWidth ? 0 : 1;
        trailed += machine.hitch == Hitch::Trailed ? 1 : 0;
        weighedPruned += pruned.weighed;
        weighedAll += every.weighed;
    }
    qInfo("%d plans the same (%d with the automatic headland, %d trailed); %d coverages instead of %d, fewer on %d",
          compared, automatic, trailed, weighedPruned, weighedAll, fewer);
    QVERIFY(compared >= kFields / 2);
    QVERIFY(automatic >= compared / 2);
    QVERIFY(fewer >= 1);
}

QTEST_GUILESS_MAIN(TestObjective)
#include "test_objective.moc"
