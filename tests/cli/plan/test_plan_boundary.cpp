// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan --boundary hard|soft --boundary-margin M as a user runs it: the values given
// reach the plan (the JSON summary names them, and its excursion is the one the planner
// computes for them), and a bad value exits 2 with a message naming the option or setting.
#include "process_run.h"
#include "io/project_file.h"
#include "planning/planner.h"

#include <QTest>

#include <QJsonDocument>
#include <QJsonObject>

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

} // namespace

class TestPlanBoundary : public QObject {
    Q_OBJECT

private slots:
    void valuesReachThePlan_data();
    void valuesReachThePlan();
    void badValues_data();
    void badValues();
};

void TestPlanBoundary::valuesReachThePlan_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("boundary");
    QTest::addColumn<double>("margin"); // [m]
    // The example's own settings: soft, no margin.
    QTest::newRow("defaults") << QStringList {} << "soft" << 0.0;
    QTest::newRow("hard") << QStringList {"--boundary", "hard"} << "hard" << 0.0;
    QTest::newRow("hard with a margin") << QStringList {"--boundary", "hard", "--boundary-margin", "0.5"} << "hard"
                                        << 0.5;
    QTest::newRow("soft with a margin") << QStringList {"--boundary", "soft", "--boundary-margin", "1.25"} << "soft"
                                        << 1.25;
    QTest::newRow("margin alone") << QStringList {"--boundary-margin", "2"} << "soft" << 2.0;
}

void TestPlanBoundary::valuesReachThePlan()
{
    QFETCH(QStringList, options);
    QFETCH(QString, boundary);
    QFETCH(double, margin);
    const Run r = run(QStringList {QStringLiteral("plan"), kExample} << options
                                                                     << QStringList {"--summary", "json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QJsonParseError error;
    const QJsonObject summary = QJsonDocument::fromJson(r.out, &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    QCOMPARE(summary.value(QLatin1String("boundary")).toString(), boundary);
    QCOMPARE(summary.value(QLatin1String("boundary_margin_m")).toDouble(-1.0), margin);

    // The excursion is the planner's for those settings, not the file's.
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(kExample.toStdString());
    QVERIFY(project.ok());
    furrow::PlanSettings settings = project.value->settings;
    settings.boundary = boundary == QLatin1String("hard") ? furrow::BoundaryKind::Hard : furrow::BoundaryKind::Soft;
    settings.boundaryMargin = margin;
    const auto plan = furrow::planField(project.value->field, project.value->machine, settings);
    QVERIFY(plan.ok());
    const QJsonValue excursion = summary.value(QLatin1String("boundary_excursion_m"));
    QVERIFY(excursion.isDouble());
    QCOMPARE(excursion.toDouble(), plan.value().statistics.boundaryExcursion);
    QCOMPARE(summary.value(QLatin1String("total_time_s")).toDouble(), plan.value().statistics.totalTime);
}

void TestPlanBoundary::badValues_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown kind") << QStringList {"--boundary", "fence"}
                                  << "--boundary expects one of hard, soft, not “fence”";
    QTest::newRow("kind in capitals") << QStringList {"--boundary", "HARD"} << "--boundary expects one of hard, soft";
    QTest::newRow("empty kind") << QStringList {"--boundary", ""} << "--boundary expects one of hard, soft";
    QTest::newRow("margin not a number") << QStringList {"--boundary-margin", "wide"}
                                         << "--boundary-margin expects a number";
    QTest::newRow("margin with a comma") << QStringList {"--boundary-margin", "0,5"}
                                         << "--boundary-margin expects a number";
    QTest::newRow("margin without a value") << QStringList {"--boundary-margin"} << "--boundary-margin";
    // Numbers the planner's validation refuses: worded with the setting's name.
    QTest::newRow("negative margin") << QStringList {"--boundary-margin", "-1"}
                                     << "The boundary margin cannot be negative";
    QTest::newRow("margin too large") << QStringList {"--boundary", "hard", "--boundary-margin", "250"}
                                      << "The boundary margin of 250";
    QTest::newRow("margin not finite") << QStringList {"--boundary-margin", "nan"} << "boundary margin";
}

void TestPlanBoundary::badValues()
{
    QFETCH(QStringList, options);
    QFETCH(QString, message);
    const Run r = run(QStringList {QStringLiteral("plan"), kExample} << options);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestPlanBoundary)
#include "test_plan_boundary.moc"
