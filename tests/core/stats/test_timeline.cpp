// SPDX-License-Identifier: GPL-3.0-or-later
// Timeline: the time of every piece booked as the statistics book it (the total equals
// PlanStatistics::totalTime), the pose at a time on the piece core computed, continuous
// from piece to piece, standing still during gear shifts; nearestOnPiece on straights and arcs.
#include "geometry/piece_distance.h"
#include "model/presets.h"
#include "model/timing.h"
#include "planning/planner.h"
#include "stats/timeline.h"

#include <QTest>

using namespace furrow;

namespace {

constexpr double kTimeTolerance = 1e-6;     // [s]
constexpr double kPositionTolerance = 1e-6; // [m]

Plan reversingPlan()
{
    // The return method restricted to the reverse turn: every pass end has gear shifts.
    Preset preset = shiehPreset();
    preset.settings.method = Method::Return;
    preset.settings.returnTurns = ReturnTurns::Reverse;
    Field field;
    field.boundary = {{25, 25}, {205, 25}, {205, 145}, {25, 145}};
    auto plan = planField(field, preset.machine, preset.settings);
    if (!plan.ok())
        qFatal("the rectangle cannot be planned");
    return plan.value();
}

} // namespace

class TimelineTest : public QObject {
    Q_OBJECT

private slots:
    void totalEqualsStatistics_data();
    void totalEqualsStatistics();
    void poseFollowsThePieces();
    void standsStillWhileShifting();
    void clampsOutsideThePath();
    void nearestOnPiece_data();
    void nearestOnPiece();
};

void TimelineTest::totalEqualsStatistics_data()
{
    QTest::addColumn<bool>("reversing");
    QTest::newRow("continuous hexagon") << false;
    QTest::newRow("return with reverse turns") << true;
}

void TimelineTest::totalEqualsStatistics()
{
    QFETCH(bool, reversing);
    Plan plan;
    if (reversing) {
        plan = reversingPlan();
    } else {
        const Preset preset = shiehPreset();
        auto planned = planField(shiehHexagonField(), preset.machine, preset.settings);
        QVERIFY(planned.ok());
        plan = planned.value();
    }
    const Timeline timeline(plan.pieces, plan.machine);
    QCOMPARE(timeline.entries().size(), plan.pieces.size());
    QVERIFY(std::abs(timeline.totalTime() - plan.statistics.totalTime) <= kTimeTolerance);
    QCOMPARE(timeline.gearShifts(), gearChanges(plan.pieces));
    if (reversing)
        QVERIFY(timeline.gearShifts() > 0);
    // Each slot as long as model/timing says, one after another without gaps.
    double clock = 0.0;
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const Timeline::Entry &slot = timeline.entries()[i];
        QVERIFY(std::abs(slot.begin - clock) <= kTimeTolerance);
        QVERIFY(std::abs(slot.duration - travelTime(plan.pieces[i], plan.machine)) <= kTimeTolerance);
        clock = slot.end();
    }
    QVERIFY(std::abs(travelTime(plan.pieces, plan.machine) - timeline.totalTime()) <= kTimeTolerance);
}

void TimelineTest::poseFollowsThePieces()
{
    const Plan plan = reversingPlan();
    const Timeline timeline(plan.pieces, plan.machine);
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const PathPiece &piece = plan.pieces[i];
        const Timeline::Entry &slot = timeline.entries()[i];
        // Halfway through the driving, halfway along the piece.
        const Timeline::Pose middle = timeline.poseAt(slot.moveBegin() + slot.duration / 2.0);
        QCOMPARE(middle.piece, int(i));
        QVERIFY(!middle.shifting);
        QVERIFY((middle.position - piece.pointAt(piece.length / 2.0)).norm() <= kPositionTolerance);
        QVERIFY(std::abs(middle.heading - piece.headingAt(piece.length / 2.0)) <= 1e-9);
        // At the slot's end the tractor is at the piece's end, and the next slot starts there.
        const Timeline::Pose end = timeline.poseAt(slot.end() - 1e-9);
        QVERIFY((end.position - piece.end()).norm() <= 1e-6);
        if (i + 1 < plan.pieces.size()) {
            const Timeline::Pose next = timeline.poseAt(slot.end() + 1e-9);
            QVERIFY2((next.position - end.position).norm() <= 1e-3, qPrintable(QString::number(i)));
        }
    }
    const Timeline::Pose last = timeline.poseAt(timeline.totalTime());
    QVERIFY((last.position - plan.pieces.back().end()).norm() <= kPositionTolerance);
}

void TimelineTest::standsStillWhileShifting()
{
    const Plan plan = reversingPlan();
    const Timeline timeline(plan.pieces, plan.machine);
    int shifts = 0;
    for (std::size_t i = 0; i < timeline.entries().size(); ++i) {
        const Timeline::Entry &slot = timeline.entries()[i];
        if (slot.shift <= 0.0)
            continue;
        ++shifts;
        QCOMPARE(slot.shift, plan.machine.gearShiftTime);
        QVERIFY(plan.pieces[i].gear != plan.pieces[i - 1].gear);
        for (const double fraction : {0.1, 0.5, 0.9}) {
            const Timeline::Pose pose = timeline.poseAt(slot.begin + slot.shift * fraction);
            QVERIFY(pose.shifting);
            QCOMPARE(pose.piece, int(i));
            QVERIFY((pose.position - plan.pieces[i].start).norm() <= kPositionTolerance);
        }
    }
    QCOMPARE(shifts, plan.statistics.gearShifts);
}

void TimelineTest::clampsOutsideThePath()
{
    const Plan plan = reversingPlan();
    const Timeline timeline(plan.pieces, plan.machine);
    QVERIFY((timeline.poseAt(-5.0).position - plan.pieces.front().start).norm() <= kPositionTolerance);
    QVERIFY((timeline.poseAt(timeline.totalTime() + 100.0).position - plan.pieces.back().end()).norm()
            <= kPositionTolerance);
    const Timeline empty({}, plan.machine);
    QCOMPARE(empty.totalTime(), 0.0);
    QCOMPARE(empty.poseAt(1.0).piece, -1);
}

void TimelineTest::nearestOnPiece_data()
{
    QTest::addColumn<double>("curvature");
    QTest::addColumn<int>("gear");
    QTest::newRow("straight") << 0.0 << int(Gear::Forward);
    QTest::newRow("left arc") << 0.2 << int(Gear::Forward);
    QTest::newRow("right arc") << -0.2 << int(Gear::Forward);
    QTest::newRow("reversing arc") << 0.1 << int(Gear::Reverse);
}

void TimelineTest::nearestOnPiece()
{
    QFETCH(double, curvature);
    QFETCH(int, gear);
    PathPiece piece;
    piece.start = {3.0, -2.0};
    piece.heading = 0.7;
    piece.length = 12.0;
    piece.curvature = curvature;
    piece.gear = Gear(gear);
    // A point beside the piece at s, along the normal, is nearest to s at that offset.
    for (const double s : {1.0, 4.0, 7.5, 11.0}) {
        const Vec2 on = piece.pointAt(s);
        const double h = 1e-6;
        const Vec2 tangent = (piece.pointAt(s + h) - piece.pointAt(s - h)).normalized();
        for (const double offset : {0.0, 0.4, -0.3}) {
            const NearestOnPiece nearest = furrow::nearestOnPiece(piece, on + offset * leftNormal(tangent));
            QVERIFY2(std::abs(nearest.along - s) <= 1e-6, qPrintable(QStringLiteral("s %1 got %2").arg(s).arg(nearest.along)));
            QVERIFY(std::abs(nearest.distance - std::abs(offset)) <= 1e-6);
        }
    }
    // Beyond the ends, the ends.
    const Vec2 beforeStart = piece.start - 2.0 * (piece.pointAt(1e-3) - piece.start).normalized();
    QVERIFY(std::abs(furrow::nearestOnPiece(piece, beforeStart).along) <= 1e-9);
    QVERIFY(std::abs(furrow::nearestOnPiece(piece, beforeStart).distance - 2.0) <= 1e-6);
}

QTEST_APPLESS_MAIN(TimelineTest)
#include "test_timeline.moc"
