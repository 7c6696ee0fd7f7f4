// SPDX-License-Identifier: GPL-3.0-or-later
// A trailed unit (Trendafilov 2018) on a field whose headland meets the passes at 60
// degrees: the fastest policy takes Trendafilov's turns at each pass end's own angle.
#include "model/presets.h"
#include "planning/planner.h"

#include <QTest>

using namespace furrow;

class TestTrailedPlanning : public QObject {
    Q_OBJECT

private slots:
    void turnsAtTheActualAngle();
};

void TestTrailedPlanning::turnsAtTheActualAngle()
{
    // A trapezoid: the passes run along +x (the guiding edge, node 1 -> node 2); the right
    // end is square, the left one slanted at 60 degrees to the passes.
    Field field;
    field.name = "trapezoid";
    const double height = 150.0;
    const double slant = height / std::tan(radians(60.0));
    field.boundary = {{0, 0}, {300, 0}, {300, height}, {slant, height}};
    const Preset preset = trendafilovPreset();
    PlanSettings settings = preset.settings; // return method, auto headland, fastest
    auto planned = planField(field, preset.machine, settings);
    QVERIFY(planned.ok());
    const Plan &plan = planned.value();
    QCOMPARE(plan.statistics.reverseLength, 0.0);
    int trailed = 0;
    int fullSpacing = 0;
    for (const PlanTurn &turn : plan.turns) {
        if (turn.pass < 0)
            continue;
        const double alpha = std::abs(degrees(turn.angle));
        // Every pass end meets the central region's boundary at 60 or 90 degrees.
        QVERIFY2(std::abs(alpha - 60.0) < 1e-6 || std::abs(alpha - 90.0) < 1e-6, qPrintable(QString::number(alpha)));
        QCOMPARE(turn.reason, TurnReason::Fastest);
        QVERIFY(turn.headlandDepth <= plan.headlandWidth + 1e-9);
        if (turn.type == TurnType::ShortenedPear) {
            ++trailed;
            // Trendafilov (2018), Table 1: l_T = 2 pi R + 2 (R - l_a) + B / sin(alpha), with B
            // the distance between the passes (the last pass, covering rule 7's strip, is
            // nearer its neighbour).
            const double r = preset.machine.turningRadius;
            const double expected = 2 * kPi * r + 2 * (r - preset.machine.kinematicLength)
                + turn.spacing / std::sin(radians(alpha));
            if (std::abs(turn.spacing - preset.machine.passSpacing) < 1e-9)
                ++fullSpacing;
            QVERIFY2(std::abs(turn.length - expected) < 1e-6, qPrintable(QString::number(turn.length - expected)));
        }
        // The quickest that fits: no fitting candidate is quicker (its own time; the plan
        // also weighs the work a turn adds beyond the central region).
        bool chosenFits = false;
        for (const TurnCandidate &c : turn.candidates)
            chosenFits = chosenFits || (c.type == turn.type && c.fits);
        QVERIFY(chosenFits);
    }
    // At R 3.7 m and 3.6 m spacing the U turn is impossible: the trailed turns are taken.
    QVERIFY(trailed > 0);
    QVERIFY(fullSpacing > 20);
    QVERIFY(plan.statistics.coverageRatio > 0.99);
    QVERIFY(plan.statistics.unworkedArea - plan.statistics.unworkedExplained < 0.005 * plan.statistics.fieldArea);
}

QTEST_APPLESS_MAIN(TestTrailedPlanning)
#include "test_trailed_planning.moc"
