// SPDX-License-Identifier: GPL-3.0-or-later
// Coverage of issue 9, part 1, on random convex fields whose corners are all >= 60 degrees and
// whose inscribed radius is >= 4R (40 m .. 2 km across; a 3.5 m x 2 m tractor, implement
// 2.5-12 m, R 1.4-7 m, half of them trailed with a kinematic length of 1-4 m; both methods,
// both policies, automatic headland or band), fixed seed: per combination, how many plans
// fall below 0.98, the least coverage of a trailed plan, which refusals remain, and that the
// unworked land is put down to a reason. The bounds are what the corner turns achieve on the
// first 40 fields (FURROW_TEST_SCALE tries fewer; the counts of a prefix cannot be larger).
// PROBE_FIELDS=n measures n fields instead (the bounds then hold only for n <= 40).
#include "geometry/convex_polygon.h"
#include "planning/planner.h"
#include "random_fields.h"
#include "test_scale.h"

#include <QtTest>

#include <algorithm>
#include <map>

using namespace furrow;

namespace {

constexpr double kSmallestCorner = 60.0 * kPi / 180.0; // [rad] interior
constexpr double kGoal = 0.98;
constexpr unsigned kSeed = 7;
constexpr int kFields = 40;
// Gaps nobody explains (rounding of the union, slivers where swaths meet) in one plan, at most
// this share of its field.
constexpr double kUnexplainedShare = 0.01;

ConvexPolygon counterClockwise(const Field &field)
{
    std::vector<Vec2> boundary = field.boundary;
    if (field.orientation() == Orientation::Clockwise)
        std::reverse(boundary.begin(), boundary.end());
    return makeConvexPolygon(boundary);
}

double inscribedRadius(const ConvexPolygon &polygon)
{
    double low = 0.0, high = 1e5;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (low + high);
        if (offsetInward(polygon, mid).size() >= 3)
            low = mid;
        else
            high = mid;
    }
    return low;
}

struct Tally {
    int total {0};
    int below {0};   ///< below the goal, refusals included
    int refused {0};
    double least {1.0}; ///< the least coverage of a plan made
};

} // namespace

class TestCoverageGoal : public QObject {
    Q_OBJECT
private slots:
    void randomFields();
};

void TestCoverageGoal::randomFields()
{
    std::mt19937 random(kSeed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int fields = qEnvironmentVariableIsSet("PROBE_FIELDS") ? qEnvironmentVariableIntValue("PROBE_FIELDS")
                                                                 : testing::scaledCount(kFields, 8);
    std::map<std::string, Tally> tallies;
    std::map<int, double> unworkedByReason; // reason -> field shares summed over the plans
    double worstUnexplained = 0.0;
    int muchUnexplained = 0; // plans with more than kUnexplainedShare unexplained
    for (int i = 0; i < fields; ++i) {
        Field field;
        ConvexPolygon polygon;
        Machine m;
        const double size = 40.0 * std::pow(50.0, unit(random)); // 40 m .. 2 km
        for (;;) {
            field = testing::randomConvexField(random, size, size * 1.5);
            polygon = counterClockwise(field);
            bool blunt = true;
            for (std::size_t k = 0; k < polygon.size(); ++k)
                blunt = blunt && kPi - polygon.exteriorAngle(k) >= kSmallestCorner - 1e-9;
            if (!blunt)
                continue;
            m = Machine {};
            m.tractorLength = 3.5;
            m.tractorWidth = 2.0;
            m.implementOffset = 0.6;
            m.implementWidth = 2.5 + unit(random) * 9.5;
            m.passSpacing = m.implementWidth;
            m.turningRadius = 1.4 + unit(random) * 5.6;
            if (unit(random) < 0.5) {
                m.hitch = Hitch::Trailed;
                m.kinematicLength = 1.0 + unit(random) * 3.0;
                m.turningRadius = std::max(m.turningRadius, m.kinematicLength + 0.5);
            }
            if (inscribedRadius(polygon) >= 4.0 * m.turningRadius)
                break;
        }
        const bool trailed = m.hitch == Hitch::Trailed;
        for (int combination = 0; combination < 4; ++combination) {
            PlanSettings settings;
            settings.method = combination < 2 ? Method::Continuous : Method::Return;
            settings.policy = combination % 2 ? TurnPolicy::Fastest : TurnPolicy::Paper;
            settings.bandWidth.reset();
            settings.headlandWidth.reset();
            const std::string key = std::string(trailed ? "trailed " : "mounted ")
                + (combination < 2 ? "continuous " : "return ") + (combination % 2 ? "fastest" : "paper");
            const QByteArray where = QByteArray("field ") + QByteArray::number(i) + ' ' + key.c_str();
            Tally &tally = tallies[key];
            ++tally.total;
            const auto plan = planField(field, m, settings);
            if (!plan.ok()) {
                const Problem &why = plan.error().back();
                QString codes; // every problem of the refusal, the last one the summary
                for (const Problem &problem : plan.error())
                    codes += QStringLiteral(" %1/%2").arg(int(problem.code)).arg(problem.index);
                qInfo("field %d %.2f ha R %.1f B %.1f l_a %.1f %s refused, problem codes/indices:%s", i,
                      field.area() / 1e4, m.turningRadius, m.implementWidth, m.kinematicLength, key.c_str(),
                      qPrintable(codes));
                // Refused for the machine against this field, never for the (valid) input.
                QVERIFY2(why.code == ProblemCode::PlanNoAutoHeadland || why.code == ProblemCode::PlanCornerDoesNotFit,
                         where.constData());
                ++tally.below;
                ++tally.refused;
                continue;
            }
            const Plan &p = plan.value();
            double unexplained = 0.0;
            std::map<int, double> share;
            for (const UnworkedArea &u : p.unworked) {
                unworkedByReason[int(u.reason)] += u.area / p.statistics.fieldArea;
                share[int(u.reason)] += u.area;
                if (u.reason == UnworkedArea::Reason::Unexplained)
                    unexplained += u.area;
            }
            worstUnexplained = std::max(worstUnexplained, unexplained / p.statistics.fieldArea);
            if (unexplained > kUnexplainedShare * p.statistics.fieldArea) {
                qInfo("%s: unexplained gaps %.4f of the field", where.constData(), unexplained / p.statistics.fieldArea);
                ++muchUnexplained;
            }
            tally.least = std::min(tally.least, p.statistics.coverageRatio);
            if (p.statistics.coverageRatio < kGoal) {
                ++tally.below;
                QString reasons;
                for (auto [reason, area] : share)
                    reasons += QStringLiteral(" r%1=%2").arg(reason).arg(area, 0, 'f', 0);
                qInfo("field %d %.2f ha R %.1f B %.1f l_a %.1f %s coverage %.4f, unworked [m2] by reason:%s", i,
                      p.statistics.fieldArea / 1e4, m.turningRadius, m.implementWidth, m.kinematicLength, key.c_str(),
                      p.statistics.coverageRatio, qPrintable(reasons));
            }
        }
    }
    for (const auto &[key, tally] : tallies)
        qInfo("%s: %d of %d below %.2f (%d refused), least coverage of a plan %.4f", key.c_str(), tally.below,
              tally.total, kGoal, tally.refused, tally.least);
    for (const auto &[reason, shares] : unworkedByReason)
        qInfo("unworked reason %d: %.4f field shares summed", reason, shares);
    qInfo("worst unexplained gap %.4f %% of a field", 100.0 * worstUnexplained);

    // Unexplained beyond the small share only in one mounted field's two return plans (field
    // 12, 1.9 % of it; mounted corners are as before issue 9 part 1).
    QVERIFY(muchUnexplained <= 2);
    QVERIFY(worstUnexplained <= 0.02);
    // What the corner turns achieve on the first 40 fields (22 mounted, 18 trailed units).
    for (const auto &[key, tally] : tallies) {
        const QByteArray what = QByteArray(key.c_str());
        if (key.rfind("mounted", 0) == 0) {
            // One field (0.61 ha, R 2 m, a 10.4 m implement: w/2 > R, the alpha overshoot
            // R tan(phi/2) misses the swath's corner) below the goal in three combinations.
            QVERIFY2(tally.below <= 1, what.constData());
            QVERIFY2(tally.refused == 0, what.constData());
            QVERIFY2(tally.least >= 0.96, what.constData());
        } else {
            // Trailed: the tips of the outermost loop's corners beyond the implement's reach
            // (CornerTip: the tractor's outline stays inside the hard boundary, the implement
            // l_a behind it) remain, in three fields. Before the corner turns reached their land
            // 9 of 18 fell below 0.98 in every combination, the least at 0.86, and field 1 (a
            // corner cut off by an 8.5 m edge) and, with the return method, fields 21 and 31
            // (no trailed turn fits the first pass's end at any automatic headland) were refused.
            QVERIFY2(tally.below <= 3, what.constData());
            QVERIFY2(tally.refused == 0, what.constData());
            QVERIFY2(tally.least >= 0.94, what.constData());
        }
    }
}

QTEST_APPLESS_MAIN(TestCoverageGoal)
#include "test_coverage_goal.moc"
