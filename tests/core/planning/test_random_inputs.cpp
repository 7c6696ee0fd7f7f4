// SPDX-License-Identifier: GPL-3.0-or-later
// Random inputs over the whole range a user can give (issue 10): convex fields from 0.1 to
// 10 000 ha, random valid machines and random plan settings (method, zones, turn
// restrictions, policy, direction, headland, cover-remainder). Every input is planned or
// refused with a planning reason — never a crash, a hang, an internal error or a path that
// breaks or leaves the field.
//
// CI plans 1 000 inputs; the long run is FURROW_RANDOM_INPUTS=10000 (and FURROW_RANDOM_SEED
// for another sample): see README.md, "Hardening". FURROW_RANDOM_PART=k/n plans only the k-th
// of every n inputs (the sample drawn is the same), so that n processes share one sample:
// CTest runs the two halves of CI's side by side. FURROW_RANDOM_INPUT=k plans input k alone (to
// reproduce or profile one that a run names). FURROW_RANDOM_SLOW_MS=t names every input slower
// than t ms (5 000 by default) in the log, to find where a run spends its time.
// FURROW_RANDOM_LARGEST_HA=a draws the fields from 0.1 to a ha instead (the sanitizer run, where
// a field of thousands of hectares takes minutes and drives the same code as one of hundreds).
#include "geometry/convex_polygon.h"
#include "planning/planner.h"
#include "random_fields.h"

#include <QTest>

#include <cmath>

using namespace furrow;

namespace {

constexpr int kDefaultInputs = 1000;
constexpr unsigned kDefaultSeed = 2018;
constexpr double kSmallestArea = 0.1e4;  // [m2] 0.1 ha
constexpr double kLargestArea = 10000e4; // [m2] 10 000 ha
constexpr double kLargestAutoDirectionArea = 1000e4; // [m2] 1 000 ha
constexpr int kSampleReachingBothEnds = 100; // 1 in 7 inputs falls below 0.5 ha, 1 in 7 above 2 000 ha
constexpr qint64 kSlowInput = 5000; // [ms] an input slower than this is named in the log

int environmentNumber(const char *name, int fallback)
{
    bool ok = false;
    const int value = qEnvironmentVariableIntValue(name, &ok);
    return ok && value > 0 ? value : fallback;
}

struct Part {
    int index = 0; // 0-based
    int count = 1;
};

// FURROW_RANDOM_PART "k/n" (1 <= k <= n); anything else is the whole sample.
Part environmentPart()
{
    const QList<QByteArray> fields = qgetenv("FURROW_RANDOM_PART").split('/');
    if (fields.size() != 2)
        return {};
    bool kOk = false, nOk = false;
    const int k = fields[0].toInt(&kOk), n = fields[1].toInt(&nOk);
    if (!kOk || !nOk || n < 1 || k < 1 || k > n)
        return {};
    return {k - 1, n};
}

PlanSettings randomSettings(std::mt19937 &random, const Field &field)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 1000);
    PlanSettings settings;
    settings.method = unit(random) < 0.5 ? Method::Continuous : Method::Return;
    settings.policy = unit(random) < 0.5 ? TurnPolicy::Paper : TurnPolicy::Fastest;
    settings.continuousTurns = ContinuousTurns(pick(random) % 4);
    // Mostly free choice: a single restricted turn often cannot be driven (that is a refusal).
    settings.returnTurns = unit(random) < 0.6 ? ReturnTurns::Any : ReturnTurns(pick(random) % 8);
    settings.zones.clear();
    for (int zone = 0, zones = 1 + pick(random) % 3; zone < zones; ++zone)
        settings.zones.push_back(ZoneMethod(pick(random) % 3));
    const double direction = unit(random);
    // The quickest direction plans the field over and over: on large fields of the return
    // method it takes up to a minute (a known limit, issue 10's note), so it is tried on fields
    // a direction search is meant for.
    if (direction < 0.2 && field.area() <= kLargestAutoDirectionArea)
        settings.direction.mode = DrivingDirection::Mode::Auto;
    else if (direction < 0.5) {
        settings.direction.mode = DrivingDirection::Mode::Angle;
        settings.direction.angle = unit(random) * kPi;
    }
    settings.headlandWidth.reset();
    if (unit(random) < 0.3)
        settings.headlandWidth = 3.0 + unit(random) * 30.0;
    settings.bandWidth.reset();
    settings.coverRemainder = unit(random) < 0.7;
    settings.startNode = 1 + pick(random) % int(field.boundary.size());
    return settings;
}

bool isPlanningRefusal(ProblemCode code)
{
    switch (code) {
    case ProblemCode::PlanNoAutoHeadland:
    case ProblemCode::PlanCornerDoesNotFit:
    case ProblemCode::PlanTurnDoesNotFit:
    case ProblemCode::PlanTransitionLeavesField:
    case ProblemCode::PlanHeadlandTooWide:
        return true;
    default:
        return false;
    }
}

} // namespace

class TestRandomInputs : public QObject {
    Q_OBJECT

private slots:
    void planOrRefuseWithAReason();
};

void TestRandomInputs::planOrRefuseWithAReason()
{
    const int inputs = environmentNumber("FURROW_RANDOM_INPUTS", kDefaultInputs);
    const auto seed = unsigned(environmentNumber("FURROW_RANDOM_SEED", int(kDefaultSeed)));
    const Part part = environmentPart();
    bool single = false;
    const int only = qEnvironmentVariableIntValue("FURROW_RANDOM_INPUT", &single);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int planned = 0, refused = 0, invalidSettings = 0;
    const double largestArea = environmentNumber("FURROW_RANDOM_LARGEST_HA", int(kLargestArea / 1e4)) * 1e4; // [m2]
    double smallest = largestArea, largest = 0.0;
    const qint64 slowInput = environmentNumber("FURROW_RANDOM_SLOW_MS", int(kSlowInput)); // [ms]
    qint64 slowest = 0; // [ms]
    int slowestInput = -1;
    for (int i = 0; i < inputs; ++i) {
        // Areas spread evenly on a log scale; the random hull of an ellipse of semi-axis a
        // covers roughly a² (its other axis and the hull take about 1/π of the ellipse).
        const double area = kSmallestArea * std::pow(largestArea / kSmallestArea, unit(random));
        const double semiAxis = std::sqrt(area);
        const Field field = testing::randomConvexField(random, semiAxis, semiAxis);
        const Machine machine = testing::randomMachine(random);
        const PlanSettings settings = randomSettings(random, field);
        if (i % part.count != part.index || (single && i != only))
            continue; // another process's input
        smallest = std::min(smallest, field.area());
        largest = std::max(largest, field.area());
        const QByteArray where = QByteArray("input ") + QByteArray::number(i) + " (seed " + QByteArray::number(seed)
            + ", " + QByteArray::number(field.area() / 1e4, 'f', 2) + " ha)";
        if (hasErrors(validate(settings, &field))) {
            // A random headland wider than a small field: refused before planning, a valid answer.
            ++invalidSettings;
            continue;
        }
        QElapsedTimer timer;
        timer.start();
        const auto plan = planField(field, machine, settings);
        const qint64 elapsed = timer.elapsed();
        if (elapsed > slowest) {
            slowest = elapsed;
            slowestInput = i;
        }
        if (elapsed > slowInput)
            qInfo("slow: %s took %lld ms (%s, %s direction, %s headland)", where.constData(), elapsed,
                  machine.hitch == Hitch::Trailed ? "trailed" : "mounted",
                  settings.direction.mode == DrivingDirection::Mode::Auto ? "automatic" : "given",
                  settings.headlandWidth ? "given" : "automatic");
        if (!plan.ok()) {
            QVERIFY2(!plan.error().empty(), where.constData());
            QVERIFY2(isPlanningRefusal(plan.error().back().code), where.constData());
            ++refused;
            continue;
        }
        ++planned;
        const Plan &p = plan.value();
        QVERIFY2(!p.pieces.empty(), where.constData());
        for (const Problem &warning : p.warnings)
            QVERIFY2(warning.code != ProblemCode::PlanInternalError, where.constData());
        const Continuity c = continuity(p.pieces);
        QVERIFY2(c.maxPositionGap < 1e-6 * std::max(1.0, field.extent()), where.constData());
        QVERIFY2(c.maxHeadingGap < 1e-6, where.constData());
        std::vector<Vec2> ccw = field.boundary;
        if (field.orientation() == Orientation::Clockwise)
            std::reverse(ccw.begin(), ccw.end());
        QVERIFY2(insideMargin(makeConvexPolygon(ccw), p.pieces) > -1e-6 * std::max(1.0, field.extent()),
                 where.constData());
        QVERIFY2(std::isfinite(p.statistics.totalTime) && p.statistics.totalTime > 0.0, where.constData());
        QVERIFY2(p.statistics.efficiency > 0.0 && p.statistics.efficiency <= 1.0, where.constData());
    }
    const int tried = single ? 1 : (inputs - part.index + part.count - 1) / part.count;
    qInfo("%d of %d inputs (seed %u, part %d/%d), %.2f–%.0f ha: planned %d, refused with a planning reason %d, "
          "settings refused before planning %d",
          tried, inputs, seed, part.index + 1, part.count, smallest / 1e4, largest / 1e4, planned, refused,
          invalidSettings);
    qInfo("slowest: input %d, %lld ms", slowestInput, slowest);
    // The sample reaches both ends of the range (a sample of 100 or more; the sanitized suite
    // tries fewer), and most inputs are planned.
    if (tried >= kSampleReachingBothEnds && largestArea == kLargestArea)
        QVERIFY(smallest < 0.5e4 && largest > 2000e4);
    QVERIFY(planned > tried / 2);
}

QTEST_APPLESS_MAIN(TestRandomInputs)
#include "test_random_inputs.moc"
