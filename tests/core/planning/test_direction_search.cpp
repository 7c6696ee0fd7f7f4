// SPDX-License-Identifier: GPL-3.0-or-later
// `--direction auto` (planning/direction_search): the branch-and-bound search finds a plan as
// quick as the exhaustive search's (every direction planned) over random convex fields (fixed
// seed, both methods, both policies, mounted and trailed), its lower bounds never exceed the
// plan's total time, and on the pentagon it builds at most 20 plans. On a large
// field of the return method (zones whose passes lie far apart, an automatic headland that
// grows until their turns fit) it still finds the exhaustive search's plan with few plans.
#include "planning/direction_search.h"
#include "planning/planner.h"
#include "pentagon.h"
#include "random_fields.h"
#include "test_scale.h"

#include <QTest>

#include <cmath>

using namespace furrow;

namespace {

constexpr double kRelativeTolerance = 1e-9; // the same plan, its times added in another order
constexpr int kMostPlans = 20;              // the budget for the pentagon
constexpr int kMostPlansLarge = 30;         // issue 10's budget for a large field
constexpr double kLargeArea = 300.0;        // [ha] the large field: the pentagon scaled
constexpr double kPentagonArea = 99.3;      // [ha]

using testing::pentagon;
using testing::pentagonMachine;

// The settings of one combination: 0 continuous without band, 1 continuous with a band,
// 2 return with an automatic headland; odd policies fastest.
PlanSettings combination(int method, bool fastest, const Machine &machine)
{
    PlanSettings settings;
    settings.method = method < 2 ? Method::Continuous : Method::Return;
    settings.bandWidth.reset();
    settings.headlandWidth.reset();
    if (method == 1)
        settings.bandWidth = 2.0 * machine.implementWidth;
    settings.policy = fastest ? TurnPolicy::Fastest : TurnPolicy::Paper;
    settings.direction.mode = DrivingDirection::Mode::Auto;
    return settings;
}

} // namespace

class TestDirectionSearch : public QObject {
    Q_OBJECT

private slots:
    void pentagonWithinBudget();
    void largeReturnFieldWithinBudget_data();
    void largeReturnFieldWithinBudget();
    void sameAsExhaustive();
    void boundsBelowPlans();
    void fixedNarrowHeadlandSameAsExhaustive();
    void anyDirectionPlansWhereTheSearchDoes();
};

void TestDirectionSearch::pentagonWithinBudget()
{
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    settings.direction.mode = DrivingDirection::Mode::Auto;
    planning::DirectionSearchStats fast, every;
    PlanOptions options {false, false};
    options.weighUnworkedLand = false; // the time search, against the exhaustive one
    options.directionStats = &fast;
    const auto plan = planField(pentagon(), pentagonMachine(), settings, options);
    options.exhaustiveDirectionSearch = true;
    options.directionStats = &every;
    const auto exhaustive = planField(pentagon(), pentagonMachine(), settings, options);
    QVERIFY(plan.ok() && exhaustive.ok());
    QCOMPARE(plan.value().statistics.totalTime, exhaustive.value().statistics.totalTime);
    QCOMPARE(plan.value().direction, exhaustive.value().direction);
    QVERIFY2(fast.fullPlans <= kMostPlans, QByteArray::number(fast.fullPlans).constData());
    QCOMPARE(fast.directions, every.directions);
    QCOMPARE(every.fullPlans, every.directions + 1); // the last one with its explanations
}

void TestDirectionSearch::largeReturnFieldWithinBudget_data()
{
    QTest::addColumn<bool>("automaticHeadland");
    QTest::addColumn<QList<int>>("zones");
    // Casting pairs the outermost passes first: plain moves join them across the field.
    QTest::newRow("12 m headland, casting then sequencing")
        << false << QList<int> {int(ZoneMethod::Casting), int(ZoneMethod::Sequencing)};
    // Gathering turns between passes ever farther apart: the headland grows until they fit.
    QTest::newRow("automatic headland, gathering") << true << QList<int> {int(ZoneMethod::Gathering)};
}

void TestDirectionSearch::largeReturnFieldWithinBudget()
{
    QFETCH(bool, automaticHeadland);
    QFETCH(QList<int>, zones);
    const Field field = pentagon(std::sqrt(kLargeArea / kPentagonArea));
    const Machine machine = pentagonMachine();
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    if (automaticHeadland)
        settings.headlandWidth.reset();
    settings.zones.clear();
    for (int zone : zones)
        settings.zones.push_back(ZoneMethod(zone));
    settings.direction.mode = DrivingDirection::Mode::Auto;
    planning::DirectionSearchStats fast, every;
    PlanOptions options {false, false};
    options.weighUnworkedLand = false; // the time search, against the exhaustive one
    options.directionStats = &fast;
    const auto plan = planField(field, machine, settings, options);
    options.exhaustiveDirectionSearch = true;
    options.directionStats = &every;
    const auto exhaustive = planField(field, machine, settings, options);
    QVERIFY(plan.ok() && exhaustive.ok());
    QCOMPARE(plan.value().statistics.totalTime, exhaustive.value().statistics.totalTime);
    QCOMPARE(plan.value().direction, exhaustive.value().direction);
    QCOMPARE(plan.value().headlandWidth, exhaustive.value().headlandWidth);
    if (automaticHeadland) // not vacuous: the narrowest headlands were refused
        QVERIFY(plan.value().headlandWidth > machine.implementWidth);
    QVERIFY2(fast.fullPlans <= kMostPlansLarge, QByteArray::number(fast.fullPlans).constData());
    QCOMPARE(fast.directions, every.directions);
}

void TestDirectionSearch::sameAsExhaustive()
{
    const int kFields = testing::scaledCount(12, 2); // every odd field trailed
    constexpr unsigned kSeed = 2026;
    std::mt19937 random(kSeed);
    int compared = 0, trailed = 0, pruned = 0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 300.0);
        Machine machine = testing::randomMachine(random);
        if (i % 2 == 1 && machine.hitch != Hitch::Trailed) {
            machine.hitch = Hitch::Trailed;
            machine.kinematicLength = 0.5 * machine.turningRadius;
        } else if (i % 2 == 0) {
            machine.hitch = Hitch::Mounted;
        }
        for (int method = 0; method < 3; ++method) {
            for (bool fastest : {false, true}) {
                const PlanSettings settings = combination(method, fastest, machine);
                planning::DirectionSearchStats fast, every;
                PlanOptions options {false, false};
                options.weighUnworkedLand = false; // the time search, against the exhaustive one
                options.directionStats = &fast;
                const auto plan = planField(field, machine, settings, options);
                options.exhaustiveDirectionSearch = true;
                options.directionStats = &every;
                const auto exhaustive = planField(field, machine, settings, options);
                const QByteArray where = "field " + QByteArray::number(i) + " method " + QByteArray::number(method)
                    + (fastest ? " fastest" : " paper");
                QVERIFY2(plan.ok() == exhaustive.ok(), where.constData());
                if (!plan.ok())
                    continue;
                const double best = exhaustive.value().statistics.totalTime;
                QVERIFY2(std::abs(plan.value().statistics.totalTime - best) <= kRelativeTolerance * best,
                         (where + " " + QByteArray::number(plan.value().statistics.totalTime, 'f', 6) + " vs "
                          + QByteArray::number(best, 'f', 6))
                             .constData());
                QVERIFY2(fast.fullPlans <= every.fullPlans, where.constData());
                ++compared;
                trailed += machine.hitch == Hitch::Trailed ? 1 : 0;
                pruned += fast.fullPlans < every.fullPlans ? 1 : 0;
            }
        }
    }
    // Not vacuous: plans of both hitches compared, and the bound saved plans.
    QVERIFY(compared >= kFields * 3);
    QVERIFY(trailed >= std::min(6, 3 * (kFields / 2)));
    QVERIFY(pruned >= compared / 2);
}

void TestDirectionSearch::boundsBelowPlans()
{
    const int kFields = testing::scaledCount(16, 8); // 4 mounted: the zoned count below
    constexpr unsigned kSeed = 1993;
    constexpr int kDirections = 36; // every 5 degrees
    std::mt19937 random(kSeed);
    int checked = 0, quickChecked = 0, zonedChecked = 0;
    // Return plans on a soft boundary whose bound is their time: the moves from zone to zone and
    // from the passes to the headland timed as the plan drives them (the straight line at the
    // top speed is always short of that).
    int exactReturn = 0;
    constexpr double kExact = 1e-8; // relative
    auto check = [&](const Field &field, const Machine &machine, PlanSettings settings, const QByteArray &where) {
        settings.direction.mode = DrivingDirection::Mode::Angle;
        for (int d = 0; d < kDirections; ++d) {
            settings.direction.angle = d * kPi / kDirections + 0.001;
            const auto plan = planField(field, machine, settings, PlanOptions {false, false});
            if (!plan.ok())
                continue;
            const double time = plan.value().statistics.totalTime;
            const double bound = planTimeLowerBound(field, machine, settings, settings.direction.angle);
            QVERIFY2(bound <= time, (where + " direction " + QByteArray::number(d) + " bound "
                                     + QByteArray::number(bound, 'f', 6) + " plan " + QByteArray::number(time, 'f', 6))
                                        .constData());
            ++checked;
            if (settings.method == Method::Return && settings.boundary == BoundaryKind::Soft
                && plan.value().statistics.passes > 0 && bound >= time * (1.0 - kExact))
                ++exactReturn;
            const double quick = planTimeQuickBound(field, machine, settings, settings.direction.angle);
            if (!std::isnan(quick)) {
                QVERIFY2(quick <= time, (where + " direction " + QByteArray::number(d) + " quick "
                                         + QByteArray::number(quick, 'f', 6) + " plan " + QByteArray::number(time, 'f', 6))
                                            .constData());
                ++quickChecked;
            }
        }
    };
    PlanSettings pentagonSettings;
    pentagonSettings.method = Method::Return;
    pentagonSettings.headlandWidth = 12.0;
    check(pentagon(), pentagonMachine(), pentagonSettings, "pentagon");
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 300.0);
        Machine machine = testing::randomMachine(random);
        if (i % 2 == 0)
            machine.hitch = Hitch::Mounted;
        for (int method = 1; method < 3; ++method)
            for (bool fastest : {false, true}) {
                PlanSettings settings = combination(method, fastest, machine);
                if (method == 2)
                    settings.headlandWidth = 2.0 * machine.implementWidth; // the bound's headland
                check(field, machine, settings,
                      "field " + QByteArray::number(i) + " method " + QByteArray::number(method)
                          + (fastest ? " fastest" : " paper"));
            }
        if (machine.hitch == Hitch::Mounted) {
            // Zones whose passes lie far apart: the quick bound's coarse form.
            PlanSettings zoned = combination(2, false, machine);
            zoned.headlandWidth = 2.0 * machine.implementWidth;
            zoned.zones = {ZoneMethod::Casting, ZoneMethod::Gathering};
            const int before = quickChecked;
            check(field, machine, zoned, "field " + QByteArray::number(i) + " casting, gathering");
            zonedChecked += quickChecked - before;
        }
    }
    QVERIFY(checked >= 200);
    QVERIFY(quickChecked >= 100);
    QVERIFY(zonedChecked >= 100);
    qInfo("%d plans, %d return plans on a soft boundary bounded exactly", checked, exactReturn);
    QVERIFY(exactReturn >= 20);
}

// A headland the user fixed too narrow for the turns: pass ends joined by plain moves, where
// the bound follows the plan's own move and is infinite where that move leaves the field
// (and mounted machines restricted to a trailed turn, which fits nowhere). The plan found, or
// its absence, is the exhaustive search's.
void TestDirectionSearch::fixedNarrowHeadlandSameAsExhaustive()
{
    const int kFields = testing::scaledCount(10, 4); // 2 wide headlands: the plans counted below
    constexpr unsigned kSeed = 1010;
    std::mt19937 random(kSeed);
    int planned = 0, refused = 0, pruned = 0, refusedPruned = 0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 80.0, 250.0);
        Machine machine = testing::randomMachine(random);
        machine.hitch = Hitch::Mounted;
        machine.turningRadius = 4.0 + 2.0 * (i % 3);
        for (ReturnTurns turns : {ReturnTurns::Any, ReturnTurns::ShortenedPear}) {
            PlanSettings settings = combination(2, i % 2 == 1, machine);
            // Some narrower than the turns need, some as wide as the largest need.
            settings.headlandWidth = (i % 2 == 0 ? 0.8 : 1.0) * machine.implementWidth + (i % 2 == 0 ? 0.0 : machine.turningRadius);
            settings.returnTurns = turns;
            settings.zones = {ZoneMethod::Sequencing, ZoneMethod::Casting};
            planning::DirectionSearchStats fast, every;
            PlanOptions options {false, false};
            options.weighUnworkedLand = false; // the time search, against the exhaustive one
            options.directionStats = &fast;
            const auto plan = planField(field, machine, settings, options);
            options.exhaustiveDirectionSearch = true;
            options.directionStats = &every;
            const auto exhaustive = planField(field, machine, settings, options);
            const QByteArray where = "field " + QByteArray::number(i) + " turns " + QByteArray::number(int(turns));
            QVERIFY2(plan.ok() == exhaustive.ok(), where.constData());
            QVERIFY2(fast.fullPlans <= every.fullPlans, where.constData());
            pruned += fast.fullPlans < every.fullPlans / 2 ? 1 : 0;
            if (!plan.ok()) {
                ++refused;
                refusedPruned += fast.fullPlans < every.fullPlans / 2 ? 1 : 0;
                continue;
            }
            ++planned;
            const double best = exhaustive.value().statistics.totalTime;
            QVERIFY2(std::abs(plan.value().statistics.totalTime - best) <= kRelativeTolerance * best, where.constData());
        }
    }
    // Both outcomes met, and the bound spared most plans, the refused directions' too.
    QVERIFY(planned >= 3);
    QVERIFY(refused >= 3);
    QVERIFY(pruned >= kFields);
    QVERIFY(refusedPruned >= refused / 2);
}

// The least headland asks only whether a direction plans (PlanOptions::anyDirection): the
// headland it finds is the least k·B where the exhaustive search plans, with far fewer plans;
// the quickest search weighs that one and the next two (the objective's candidates).
void TestDirectionSearch::anyDirectionPlansWhereTheSearchDoes()
{
    const int kFields = testing::scaledCount(10, 4);
    constexpr unsigned kSeed = 77;
    std::mt19937 random(kSeed);
    int compared = 0, fewer = 0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 250.0);
        Machine machine = testing::randomMachine(random);
        if (i % 2 == 0)
            machine.hitch = Hitch::Mounted;
        for (bool fastest : {false, true}) {
            PlanSettings settings = combination(2, fastest, machine);
            settings.zones = i % 3 == 0 ? std::vector<ZoneMethod> {ZoneMethod::Casting} : std::vector<ZoneMethod> {};
            if (settings.zones.empty())
                settings.zones = {ZoneMethod::Sequencing};
            planning::DirectionSearchStats full, any;
            PlanOptions options {false, false};
            options.directionStats = &full;
            const auto quickest = planField(field, machine, settings, options);
            options.anyDirection = true;
            options.directionStats = &any;
            const auto first = planField(field, machine, settings, options);
            options.exhaustiveDirectionSearch = true;
            options.directionStats = nullptr;
            const auto least = planField(field, machine, settings, options);
            const QByteArray where = "field " + QByteArray::number(i) + (fastest ? " fastest" : " paper");
            QVERIFY2(quickest.ok() == first.ok() && least.ok() == first.ok(), where.constData());
            if (!first.ok())
                continue;
            QCOMPARE(first.value().headlandWidth, least.value().headlandWidth);
            const double width = machine.implementWidth;
            QVERIFY2(quickest.value().headlandWidth >= first.value().headlandWidth - 1e-9
                         && quickest.value().headlandWidth <= first.value().headlandWidth + 2.0 * width + 1e-9,
                     where.constData());
            QVERIFY2(any.fullPlans <= full.fullPlans, where.constData());
            fewer += any.fullPlans < full.fullPlans ? 1 : 0;
            ++compared;
        }
    }
    QVERIFY(compared >= kFields);
    QVERIFY(fewer >= compared / 2);
}

QTEST_GUILESS_MAIN(TestDirectionSearch)
#include "test_direction_search.moc"
