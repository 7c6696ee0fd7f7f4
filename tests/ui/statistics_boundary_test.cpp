// SPDX-License-Identifier: GPL-3.0-or-later
// The statistics panel's "Machine past the boundary" row (key boundaryExcursion): after each
// plan its text is core's own figure (planField on the same inputs) worded by
// StatisticsPanel::lengthText in the user's locale, and its label says hard or soft.
#include "model/presets.h"
#include "planning/planner.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QLocale>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

using namespace furrow;

namespace {

constexpr double kMargin = 0.5;          // [m] a hard boundary's margin, not the default
constexpr int kPlanTimeout = 60'000;      // [ms] a guard against a hang, not a measurement

Project shiehProject()
{
    Project project;
    project.field = shiehHexagonField();
    project.machine = shiehPreset().machine;
    project.settings = shiehPreset().settings;
    return project;
}

double excursionOf(const Project &project, const PlanSettings &settings)
{
    const auto plan = planField(project.field, project.machine, settings);
    if (!plan.ok())
        qFatal("the test project cannot be planned");
    return plan.value().statistics.boundaryExcursion;
}

} // namespace

class StatisticsBoundaryTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void excursionRowIsThePlansFigure_data();
    void excursionRowIsThePlansFigure();
};

void StatisticsBoundaryTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-statistics-boundary-test"));
}

void StatisticsBoundaryTest::init() { QSettings().clear(); }

void StatisticsBoundaryTest::excursionRowIsThePlansFigure_data()
{
    QTest::addColumn<QLocale>("locale");
    QTest::newRow("English") << QLocale(QLocale::English, QLocale::UnitedStates);
    QTest::newRow("German") << QLocale(QLocale::German, QLocale::Germany);
}

void StatisticsBoundaryTest::excursionRowIsThePlansFigure()
{
    QFETCH(QLocale, locale);
    QLocale::setDefault(locale);
    ProjectDocument document;
    StatisticsPanel panel(&document);
    const QString key = QStringLiteral("boundaryExcursion");

    // Soft, as the example is planned: the machine leaves the field at its corners.
    const Project project = shiehProject();
    QVERIFY(project.settings.boundary == BoundaryKind::Soft);
    document.setProject(project, QString());
    QTRY_VERIFY_WITH_TIMEOUT(document.isPlanCurrent(), kPlanTimeout);
    QVERIFY(panel.isShowingCurrentPlan());
    const double soft = excursionOf(project, project.settings);
    QVERIFY2(soft > 0.0, "the soft plan should take the machine past the boundary");
    QCOMPARE(document.plan()->statistics.boundaryExcursion, soft);
    QVERIFY(panel.keys().contains(key));
    QCOMPARE(panel.valueText(key), StatisticsPanel::lengthText(soft, locale));
    QCOMPARE(panel.labelText(key), StatisticsPanel::tr("Machine past the boundary (soft)"));
    if (locale.language() == QLocale::German)
        QVERIFY2(panel.valueText(key).contains(QLatin1Char(',')), qPrintable(panel.valueText(key)));

    // Made hard with a margin through the undo API: the row follows the new plan.
    PlanSettings hard = project.settings;
    hard.boundary = BoundaryKind::Hard;
    hard.boundaryMargin = kMargin;
    document.editSettings(hard, QStringLiteral("Change field boundary"));
    QTRY_VERIFY_WITH_TIMEOUT(document.isPlanCurrent() && document.plan()->settings.boundary == BoundaryKind::Hard,
                             kPlanTimeout);
    const double hardExcursion = excursionOf(project, hard);
    QCOMPARE(panel.valueText(key), StatisticsPanel::lengthText(hardExcursion, locale));
    QCOMPARE(panel.labelText(key), StatisticsPanel::tr("Machine past the boundary (hard)"));
}

QTEST_MAIN(StatisticsBoundaryTest)
#include "statistics_boundary_test.moc"
