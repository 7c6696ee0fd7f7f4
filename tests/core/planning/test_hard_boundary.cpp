// SPDX-License-Identifier: GPL-3.0-or-later
// A hard boundary that holds (issue 9, part 3): over random convex fields whose corners are
// all at least 60 degrees, with the issue's 3.5 m x 2 m tractor, mounted and trailed, R
// 1.4-7 m, both methods and policies, automatic and fixed headlands, every plan keeps the
// whole machine's outline (computed here afresh from the plan's path by stats/envelope.h)
// inside the field shrunk by the margin within 1 mm, and every refusal names its reason.
// The test prints where excursions came from (which part, which kind of piece) so that a
// regression shows its source.
#include "planning/planner.h"
#include "random_fields.h"
#include "stats/envelope.h"
#include "test_scale.h"
#include "text/problem_text.h"

#include <QTest>

#include <map>
#include <string>

using namespace furrow;

namespace {

constexpr double kExcursionTolerance = 1e-3; // [m] the issue's "a millimetre"
constexpr double kSmallestCorner = 60.0 * kPi / 180.0; // [rad] the issue's interior angle
constexpr unsigned kSeed = 20261216;
constexpr int kFields = 120; // per hitch (the sanitized suite: FURROW_TEST_SCALE of them)

ConvexPolygon counterClockwise(const Field &field)
{
    std::vector<Vec2> boundary = field.boundary;
    if (field.orientation() == Orientation::Clockwise)
        std::reverse(boundary.begin(), boundary.end());
    return makeConvexPolygon(boundary);
}

// A random convex field of 0.2-1.2 ha or so whose interior angles are all >= 60 degrees.
Field fieldWithBluntCorners(std::mt19937 &random)
{
    for (;;) {
        const Field field = testing::randomConvexField(random, 30.0, 90.0);
        const ConvexPolygon polygon = counterClockwise(field);
        bool blunt = true;
        for (std::size_t i = 0; i < polygon.size(); ++i)
            blunt = blunt && kPi - polygon.exteriorAngle(i) >= kSmallestCorner - 1e-9;
        if (blunt)
            return field;
    }
}

// The issue's machine: a 3.5 m x 2 m tractor, the implement 0.6 m behind it; trailed with
// a kinematic length of 3 m (and so R > 3 m, where the implement can settle on an arc).
Machine issueMachine(std::mt19937 &random, Hitch hitch)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Machine m;
    m.tractorLength = 3.5;
    m.tractorWidth = 2.0;
    m.implementOffset = 0.6;
    m.implementWidth = 2.5 + unit(random) * 5.5;
    m.passSpacing = m.implementWidth;
    m.hitch = hitch;
    if (hitch == Hitch::Trailed) {
        m.kinematicLength = 3.0;
        m.turningRadius = 3.5 + unit(random) * 3.5;
    } else {
        m.turningRadius = 1.4 + unit(random) * 5.6;
    }
    return m;
}

// Which kind of piece the outline is nearest the boundary on.
std::string sourceOf(const Plan &plan, int piece)
{
    if (piece < 0 || piece >= int(plan.pieces.size()))
        return "none";
    const PathPiece &p = plan.pieces[std::size_t(piece)];
    switch (p.kind) {
    case PieceKind::Work:
        // The work into a corner or a pass end is named where the turn there starts.
        if (piece == 0)
            return "work, the first piece";
        if (std::size_t(piece) + 1 < plan.pieces.size())
            return "work into a " + sourceOf(plan, piece + 1);
        return "work, the last piece";
    case PieceKind::Transit: return "transit or connector";
    case PieceKind::Turn:
        if (p.group >= 0 && p.group < int(plan.turns.size()))
            return plan.turns[std::size_t(p.group)].pass >= 0 ? "pass-end turn" : "loop corner";
        return "turn";
    }
    return "?";
}

} // namespace

class HardBoundaryTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void everyPlanStaysInside_data();
    void everyPlanStaysInside();
    void automaticDirectionIsTheBest();
};

void HardBoundaryTest::initTestCase()
{
    // Numbers in the messages as an English reader sees them, whatever the machine's locale.
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void HardBoundaryTest::everyPlanStaysInside_data()
{
    QTest::addColumn<bool>("trailed");
    QTest::addColumn<double>("margin");
    QTest::newRow("mounted") << false << 0.0;
    QTest::newRow("trailed") << true << 0.0;
    QTest::newRow("mounted, margin 0.5 m") << false << 0.5;
}

void HardBoundaryTest::everyPlanStaysInside()
{
    QFETCH(bool, trailed);
    QFETCH(double, margin);
    std::mt19937 random(kSeed + (trailed ? 1u : 0u) + unsigned(margin * 10));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int planned = 0, refused = 0, outside = 0, leastWidths = 0;
    double worst = 0.0;
    const int fields = testing::scaledCount(kFields, 24);
    std::map<std::string, int> sources;   // "part, kind" -> plans leaving the field there
    std::map<std::string, int> refusals;   // problem code, width, soft -> plans refused with it first
    for (int i = 0; i < fields; ++i) {
        const Field field = fieldWithBluntCorners(random);
        const Machine m = issueMachine(random, trailed ? Hitch::Trailed : Hitch::Mounted);
        PlanSettings settings;
        settings.method = unit(random) < 0.5 ? Method::Continuous : Method::Return;
        settings.policy = unit(random) < 0.5 ? TurnPolicy::Paper : TurnPolicy::Fastest;
        settings.boundary = BoundaryKind::Hard;
        settings.boundaryMargin = margin;
        const double pick = unit(random);
        if (settings.method == Method::Return && pick < 0.4)
            settings.headlandWidth = std::ceil(1.0 + pick * 5.0) * m.implementWidth; // fixed: 1-3 widths
        else if (settings.method == Method::Continuous && pick < 0.3)
            settings.bandWidth = std::ceil(1.0 + pick * 10.0) * m.implementWidth; // a band of 1-3 widths
        const auto plan = planField(field, m, settings, PlanOptions {false, false});
        if (!plan.ok()) {
            ++refused;
            QVERIFY2(!plan.error().empty(), "a refused plan says why");
            const Problem &reason = plan.error().front();
            QCOMPARE(reason.severity, Severity::Error);
            // Whether the field refuses a soft boundary too (not the hard boundary's doing).
            PlanSettings soft = settings;
            soft.boundary = BoundaryKind::Soft;
            const bool softToo = !planField(field, m, soft, PlanOptions {false, false}).ok();
            const bool fixed = settings.headlandWidth || settings.bandWidth;
            ++refusals[std::to_string(int(reason.code)) + (fixed ? ", fixed width" : ", automatic")
                       + (softToo ? ", soft refused too" : ", soft plans")];
            // Refused for the machine's outline: by how much it leaves the field.
            if (reason.code == ProblemCode::PlanMachineLeavesField) {
                QVERIFY(!reason.values.empty() && reason.values.front() > kExcursionTolerance);
                // The least width it names plans, with the machine inside.
                if (reason.values.size() > kLeastWidthInsideValue) {
                    ++leastWidths;
                    PlanSettings wider = settings;
                    const double least = reason.values[kLeastWidthInsideValue];
                    QVERIFY(least > (settings.headlandWidth ? *settings.headlandWidth : settings.bandWidth.value_or(0.0)));
                    if (reason.subject == "headland_width_m")
                        wider.headlandWidth = least;
                    else
                        wider.bandWidth = least;
                    const auto widened = planField(field, m, wider, PlanOptions {false, false});
                    QVERIFY(widened.ok());
                    QVERIFY(boundaryClearance(counterClockwise(field), m, widened.value().pieces).clearance
                            >= margin - kExcursionTolerance);
                    // The least: every width k·B between the one fixed and it is refused.
                    const double fixedWidth = settings.headlandWidth ? *settings.headlandWidth : *settings.bandWidth;
                    for (double narrower = least - m.implementWidth; narrower > fixedWidth + 1e-9;
                         narrower -= m.implementWidth) {
                        PlanSettings less = settings;
                        if (reason.subject == "headland_width_m")
                            less.headlandWidth = narrower;
                        else
                            less.bandWidth = narrower;
                        QVERIFY(!planField(field, m, less, PlanOptions {false, false}).ok());
                    }
                    // And the message says it, as a reader sees the number.
                    const QString text = ProblemText::message(reason);
                    const QString what = reason.subject == "headland_width_m" ? QStringLiteral("headland")
                                                                               : QStringLiteral("band");
                    QVERIFY2(text.contains(QStringLiteral("The least %1 that keeps the machine inside is %2 m")
                                               .arg(what, QLocale().toString(least, 'g', 6))),
                             qPrintable(text));
                }
            }
            continue;
        }
        ++planned;
        const BoundaryClearance c = boundaryClearance(counterClockwise(field), m, plan.value().pieces);
        // The plan's own figure is the envelope's.
        QVERIFY(std::abs(c.excursion() - plan.value().statistics.boundaryExcursion) < 1e-9);
        if (c.clearance >= margin - kExcursionTolerance)
            continue;
        ++outside;
        worst = std::max(worst, margin - c.clearance);
        ++sources[std::string(c.part == BoundaryClearance::Part::Tractor ? "tractor" : "implement") + ", "
                  + sourceOf(plan.value(), c.piece)];
    }
    qInfo("hard boundary, corners >= 60 deg: %d fields, %d planned, %d refused (%d naming the least width that "
          "holds), %d plans past the margin (worst %.3f m)",
          fields, planned, refused, leastWidths, outside, worst);
    for (const auto &[source, count] : sources)
        qInfo("  past the margin: %s: %d", source.c_str(), count);
    for (const auto &[code, count] : refusals)
        qInfo("  refused with problem code %s: %d", code.c_str(), count);
    QCOMPARE(outside, 0);
    QVERIFY(planned > fields / 2); // the planner still plans most fields
}

// --direction auto on a hard boundary: the plan of least objective of every direction the
// exhaustive search tries (the time search's bound does not hold where the loops move in).
void HardBoundaryTest::automaticDirectionIsTheBest()
{
    const int fields = testing::scaledCount(8, 2); // field 7 picked another without every direction
    std::mt19937 random(kSeed + 7u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int compared = 0;
    for (int i = 0; i < fields; ++i) {
        const Field field = fieldWithBluntCorners(random);
        const Machine m = issueMachine(random, i % 2 == 0 ? Hitch::Mounted : Hitch::Trailed);
        PlanSettings settings;
        settings.method = i % 3 == 0 ? Method::Continuous : Method::Return;
        settings.boundary = BoundaryKind::Hard;
        settings.direction.mode = DrivingDirection::Mode::Auto;
        PlanOptions options {false, false};
        const auto plan = planField(field, m, settings, options);
        options.exhaustiveDirectionSearch = true;
        const auto exhaustive = planField(field, m, settings, options);
        const QByteArray where = "field " + QByteArray::number(i);
        QVERIFY2(plan.ok() == exhaustive.ok(), where.constData());
        if (!plan.ok())
            continue;
        QVERIFY2(plan.value().statistics.objective <= exhaustive.value().statistics.objective * (1.0 + 1e-9),
                 (where + ": " + QByteArray::number(plan.value().statistics.objective) + " s against "
                  + QByteArray::number(exhaustive.value().statistics.objective) + " s").constData());
        QVERIFY2(plan.value().statistics.boundaryExcursion <= kExcursionTolerance, where.constData());
        ++compared;
    }
    QVERIFY(compared >= fields / 2);
}

QTEST_APPLESS_MAIN(HardBoundaryTest)
#include "test_hard_boundary.moc"
