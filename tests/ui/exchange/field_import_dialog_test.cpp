// SPDX-License-Identifier: GPL-3.0-or-later
// The field import dialog as a user drives it, by keyboard: the polygons of a GeoPackage of
// two layers are listed with core's numbers, the arrow keys pick one and Return imports it
// (the field is core's import of that feature); a feature with a hole is read with its hole
// as an obstacle (the check box is on for a file with holes), and with the box off shows
// why it is refused and cannot be accepted; a 2 m dent is refused until the convex tolerance typed in
// allows it; each part of a multipolygon is a row of its own (its corners and area) and the
// part picked imports alone; a file of one polygon needs no choosing; a missing file says so; every control
// is named as its label and Tab goes through them in order. An ISOXML file of several
// partfields is listed by partfield (designator, id, stated area, boundary, holes and
// obstacles, as core lists them); the second, picked by keyboard, imports as core reads it;
// one without a boundary says why and cannot be accepted; the holes box is Alt+H there too.
// Both tables are wide enough to show every column when the dialog opens.
#include "exchange/field_import_dialog.h"
#include "exchange/gis_feature_model.h"
#include "exchange/isoxml_partfield_model.h"
#include "io/file_access.h"
#include "text/problem_text.h"
#include "widgets/display_units.h"
#include "widgets/field_painter.h"

#include <QSignalSpy>
#include <QTest>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QTableView>
#include <QTemporaryDir>

#include <cmath>

using namespace furrow;

namespace {

const QString kOgr2ogr = QStringLiteral(FURROW_OGR2OGR);
const QString kFixtures = QStringLiteral(FURROW_FIXTURES_DIR "/gis/");
// Upper Terrace; Pond Field (a hole and an obstacle); Orchard Corner (no boundary).
const QString kThreePartfields = QStringLiteral(FURROW_FIXTURES_DIR "/isoxml/three-partfields.xml");
constexpr int kProcessTimeout = 120000; // [ms]

QString ogr2ogr(const QStringList &arguments)
{
    QProcess process;
    process.start(kOgr2ogr, arguments);
    process.waitForFinished(kProcessTimeout);
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0)
        return QString::fromUtf8(process.readAllStandardError()) + QStringLiteral(" (ogr2ogr failed)");
    return {};
}

QPushButton *importButton(FieldImportDialog &dialog)
{
    return dialog.findChild<QDialogButtonBox *>(QStringLiteral("buttons"))->button(QDialogButtonBox::Ok);
}

QString resultText(FieldImportDialog &dialog)
{
    return dialog.findChild<QLabel *>(QStringLiteral("resultLabel"))->text();
}

const Problem *find(const Problems &problems, ProblemCode code)
{
    for (const Problem &p : problems)
        if (p.code == code)
            return &p;
    return nullptr;
}

std::string taskData(const QString &path)
{
    const Expected<std::string, Problem> text = readFileContents(QFile::encodeName(path).toStdString());
    return text ? text.value() : std::string();
}

// What core reads of the partfield at `index`, as the dialog asks for it.
Loaded<Field> partfieldRead(const QString &path, std::size_t index, bool obstacles)
{
    IsoxmlChoice choice;
    choice.index = index;
    choice.obstacles = obstacles;
    return fieldFromIsoxml(taskData(path), QFile::encodeName(path).toStdString(), choice);
}

} // namespace

class FieldImportDialogTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void listsThePolygons();
    void keyboardPicksAndImports();
    void holesReadAsObstacles();
    void refusalShown();
    void toleranceTypedIn();
    void multipolygonPartsListed();
    void onePolygonNeedsNoChoice();
    void missingFile();
    void namesAndTabOrder();
    void listsThePartfields();
    void keyboardPicksAPartfield();
    void partfieldWithoutBoundaryRefused();
    void partfieldHolesRefusedWhenNotRead();
    void partfieldNamesAndTabOrder();

private:
    QTemporaryDir m_dir;
    QString m_farm; ///< layer "fields": North field, South field; layer "holed": Field with a pond
};

void FieldImportDialogTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("furrow-test"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-exchange"));
    QSettings().clear();
    QLocale::setDefault(QLocale::c()); // typed numbers with a decimal point
    setAreaUnit(AreaUnit::Hectares);
    QVERIFY(m_dir.isValid());
    QVERIFY2(!kOgr2ogr.isEmpty(), "ogr2ogr (gdal-bin) is needed to make the test files");
    m_farm = m_dir.filePath(QStringLiteral("farm.gpkg"));
    QString failed = ogr2ogr({QStringLiteral("-f"), QStringLiteral("GPKG"), m_farm, kFixtures + QStringLiteral("two_fields.geojson"),
                              QStringLiteral("-nln"), QStringLiteral("fields")});
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
    failed = ogr2ogr({QStringLiteral("-update"), QStringLiteral("-f"), QStringLiteral("GPKG"), m_farm,
                      kFixtures + QStringLiteral("holed_field.geojson"), QStringLiteral("-nln"), QStringLiteral("holed")});
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
}

void FieldImportDialogTest::listsThePolygons()
{
    FieldImportDialog dialog(m_farm);
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QVERIFY(table);
    QVERIFY(!table->isHidden());
    QAbstractItemModel *model = table->model();
    QCOMPARE(model->rowCount(), 3);
    const Loaded<GisContents> contents = listGisFile(m_farm.toStdString());
    QVERIFY(contents.ok());
    const GisFeature &south = contents.value->layers.at(0).polygons.at(1);
    QCOMPARE(model->index(1, GisFeatureModel::LayerColumn).data().toString(), QStringLiteral("fields"));
    QCOMPARE(model->index(1, GisFeatureModel::FeatureColumn).data().toString(), QStringLiteral("2"));
    QCOMPARE(model->index(1, GisFeatureModel::NameColumn).data().toString(), QStringLiteral("South field"));
    QCOMPARE(model->index(1, GisFeatureModel::CornersColumn).data().toString(), QStringLiteral("4"));
    QCOMPARE(model->index(1, GisFeatureModel::AreaColumn).data().toString(), areaText(*south.area, QLocale()));
    QCOMPARE(model->index(2, GisFeatureModel::LayerColumn).data().toString(), QStringLiteral("holed"));
    QCOMPARE(model->headerData(GisFeatureModel::CornersColumn, Qt::Horizontal).toString(), QStringLiteral("Corners"));
}

void FieldImportDialogTest::multipolygonPartsListed()
{
    const QString file = kFixtures + QStringLiteral("two_part_field.geojson");
    FieldImportDialog dialog(file);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QVERIFY(!table->isHidden()); // one feature, two fields to choose from
    QVERIFY(!table->horizontalScrollBar()->isVisible()); // every column shows at first
    QAbstractItemModel *model = table->model();
    QCOMPARE(model->rowCount(), 2);
    const Loaded<GisContents> contents = listGisFile(file.toStdString());
    QVERIFY(contents.ok());
    const GisFeature &feature = contents.value->layers.at(0).polygons.at(0);
    QCOMPARE(feature.partList.size(), std::size_t(2));
    for (int row = 0; row < 2; ++row) {
        const GisPart &part = feature.partList[std::size_t(row)];
        QCOMPARE(model->index(row, GisFeatureModel::FeatureColumn).data().toString(),
                 QStringLiteral("1, part %1 of 2").arg(row + 1));
        QCOMPARE(model->index(row, GisFeatureModel::NameColumn).data().toString(), QStringLiteral("Polder plots"));
        QCOMPARE(model->index(row, GisFeatureModel::CornersColumn).data().toString(), QString::number(part.corners));
        QCOMPARE(model->index(row, GisFeatureModel::AreaColumn).data().toString(), areaText(*part.area, QLocale()));
    }
    QTRY_VERIFY(table->hasFocus());
    QCOMPARE(dialog.choice().part, std::optional<int>(0));
    QVERIFY(dialog.field().has_value()); // the first part, not the refused multipolygon
    QSignalSpy imported(&dialog, &FieldImportDialog::importChanged);
    QTest::keyClick(table, Qt::Key_Down);
    QCOMPARE(imported.count(), 1);
    QCOMPARE(dialog.choice().part, std::optional<int>(1));
    GisChoice second;
    second.featureIndex = 0;
    second.part = 1;
    const GisImport direct = importGisField(file.toStdString(), second);
    QVERIFY(direct.ok());
    QVERIFY(dialog.field().has_value());
    QCOMPARE(dialog.field()->boundary, direct.field->boundary);
    QVERIFY(std::abs(dialog.field()->area() - *feature.partList[1].area) < 0.005 * *feature.partList[1].area);
    QVERIFY2(resultText(dialog).contains(FieldPainter::areaSummary(*direct.field, QLocale())),
             qPrintable(resultText(dialog)));
    QTest::keyClick(table, Qt::Key_Return);
    QTRY_COMPARE(dialog.result(), int(QDialog::Accepted));
}

void FieldImportDialogTest::keyboardPicksAndImports()
{
    FieldImportDialog dialog(m_farm);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTRY_VERIFY(table->hasFocus());
    QCOMPARE(table->currentIndex().row(), 0);
    QSignalSpy imported(&dialog, &FieldImportDialog::importChanged);
    QTest::keyClick(table, Qt::Key_Down);
    QCOMPARE(imported.count(), 1);
    QCOMPARE(table->currentIndex().row(), 1);
    QVERIFY(dialog.field().has_value());
    QVERIFY2(resultText(dialog).contains(QStringLiteral("“South field”")), qPrintable(resultText(dialog)));
    QVERIFY(importButton(dialog)->isEnabled());

    QTest::keyClick(table, Qt::Key_Return);
    QTRY_COMPARE(dialog.result(), int(QDialog::Accepted));
    const GisImport direct = importGisField(m_farm.toStdString(), GisChoice {"fields", 1, {}});
    QVERIFY(direct.ok());
    QCOMPARE(dialog.field()->boundary, direct.field->boundary);
    QCOMPARE(dialog.field()->name, std::string("South field"));
    QCOMPARE(dialog.field()->geo, direct.field->geo);
}

void FieldImportDialogTest::holesReadAsObstacles()
{
    FieldImportDialog dialog(m_farm);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *holes = dialog.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"));
    QVERIFY(holes);
    QVERIFY(holes->isChecked()); // the file has a polygon with a hole
    QVERIFY(dialog.choice().holesAsObstacles);
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTest::keyClick(table, Qt::Key_Down);
    QTest::keyClick(table, Qt::Key_Down);
    QCOMPARE(table->currentIndex().row(), 2);
    QVERIFY(dialog.field().has_value());
    GisChoice asked {"holed", 0, {}};
    asked.holesAsObstacles = true;
    const GisImport direct = importGisField(m_farm.toStdString(), asked);
    QVERIFY(direct.ok());
    QCOMPARE(dialog.field()->obstacles.size(), std::size_t(1));
    QCOMPARE(*dialog.field(), *direct.field);
    // The result gives the net area and the obstacle.
    QVERIFY2(resultText(dialog).contains(FieldPainter::areaSummary(*direct.field, QLocale())),
             qPrintable(resultText(dialog)));
    QVERIFY(importButton(dialog)->isEnabled());
    QTest::keyClick(table, Qt::Key_Return);
    QTRY_COMPARE(dialog.result(), int(QDialog::Accepted));

    // A file without holes leaves the box off; its field is the same either way.
    FieldImportDialog plain(kFixtures + QStringLiteral("two_fields.geojson"));
    QVERIFY(!plain.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"))->isChecked());
}

void FieldImportDialogTest::refusalShown()
{
    FieldImportDialog dialog(m_farm);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTest::keyClick(table, Qt::Key_Down);
    QTest::keyClick(table, Qt::Key_Down);
    QCOMPARE(table->currentIndex().row(), 2);
    QVERIFY(dialog.field().has_value());
    // Holes not read as obstacles: the polygon with a hole is refused, as it was before
    // obstacles (Alt+H toggles the box).
    QSignalSpy imported(&dialog, &FieldImportDialog::importChanged);
    QTest::keyClick(&dialog, Qt::Key_H, Qt::AltModifier);
    QTRY_COMPARE(imported.count(), 1);
    QVERIFY(!dialog.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"))->isChecked());
    QVERIFY(!dialog.field().has_value());
    const Problem *holes = find(dialog.problems(), ProblemCode::GisPolygonHoles);
    QVERIFY(holes);
    QVERIFY2(resultText(dialog).contains(ProblemText::message(*holes)), qPrintable(resultText(dialog)));
    QVERIFY(!importButton(dialog)->isEnabled());
    // Return does not accept a refused feature.
    QTest::keyClick(table, Qt::Key_Return);
    QVERIFY(dialog.isVisible());
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
}

void FieldImportDialogTest::toleranceTypedIn()
{
    FieldImportDialog dialog(kFixtures + QStringLiteral("dented_field_utm35n.geojson"));
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    // The 2 m dent is deeper than the default tolerance: kept, the field planned on cells.
    const Problem *dent = find(dialog.problems(), ProblemCode::DentTooDeep);
    QVERIFY(dent);
    QVERIFY(resultText(dialog).contains(ProblemText::message(*dent)));
    QVERIFY(dialog.field().has_value());
    QCOMPARE(dialog.field()->boundary.size(), std::size_t(5));
    QVERIFY(importButton(dialog)->isEnabled());

    auto *convex = dialog.findChild<QDoubleSpinBox *>(QStringLiteral("convexToleranceBox"));
    convex->setFocus();
    QTRY_VERIFY(convex->hasFocus());
    QTest::keyClick(convex, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(convex, QStringLiteral("2.5"));
    QTest::keyClick(convex, Qt::Key_Return); // no keyboard tracking: the value counts on Return
    QTRY_VERIFY(dialog.field().has_value());
    QCOMPARE(convex->value(), 2.5);
    QCOMPARE(dialog.field()->boundary.size(), std::size_t(4));
    const Problem *hull = find(dialog.problems(), ProblemCode::ConvexHullPlanned);
    QVERIFY(hull);
    QVERIFY(std::abs(hull->values.at(0) - 200.0) < 0.1); // the dent's triangle, 200 m × 2 m / 2
    QVERIFY(resultText(dialog).contains(ProblemText::message(*hull)));
    QVERIFY(importButton(dialog)->isEnabled());
}

void FieldImportDialogTest::onePolygonNeedsNoChoice()
{
    FieldImportDialog dialog(kFixtures + QStringLiteral("dented_field_utm35n.geojson"));
    QVERIFY(dialog.findChild<QTableView *>(QStringLiteral("featureTable"))->isHidden());
    auto *simplify = dialog.findChild<QDoubleSpinBox *>(QStringLiteral("simplifyBox"));
    QCOMPARE(simplify->value(), kDefaultSimplifyTolerance);
    QCOMPARE(dialog.choice().cleanup.convexTolerance, kDefaultConvexTolerance);
    QCOMPARE(dialog.choice().featureIndex, std::optional<int>(0));
}

void FieldImportDialogTest::missingFile()
{
    const QString missing = m_dir.filePath(QStringLiteral("nowhere.shp"));
    FieldImportDialog dialog(missing);
    QVERIFY(!dialog.field().has_value());
    QVERIFY(find(dialog.problems(), ProblemCode::FileUnreadable));
    QVERIFY(!importButton(dialog)->isEnabled());
    QVERIFY(dialog.findChild<QLabel *>(QStringLiteral("fileLabel"))->text().contains(QStringLiteral("nowhere.shp")));
    QVERIFY(resultText(dialog).contains(ProblemText::message(dialog.problems().front())));

    // A task data file the same.
    FieldImportDialog taskData(m_dir.filePath(QStringLiteral("TASKDATA.XML")));
    QVERIFY(taskData.listsPartfields());
    QVERIFY(!taskData.field().has_value());
    QVERIFY(find(taskData.problems(), ProblemCode::FileUnreadable));
    QVERIFY(!importButton(taskData)->isEnabled());
    QVERIFY(resultText(taskData).contains(ProblemText::message(taskData.problems().front())));
}

void FieldImportDialogTest::namesAndTabOrder()
{
    FieldImportDialog dialog(m_farm);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    auto *simplify = dialog.findChild<QDoubleSpinBox *>(QStringLiteral("simplifyBox"));
    auto *convex = dialog.findChild<QDoubleSpinBox *>(QStringLiteral("convexToleranceBox"));
    auto *holes = dialog.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"));
    QCOMPARE(holes->accessibleName(), QString(holes->text()).remove(QLatin1Char('&')));
    // Each control's accessible name is its label's text, and the label is its buddy.
    for (QWidget *control : std::initializer_list<QWidget *> {table, simplify, convex}) {
        QLabel *label = nullptr;
        for (QLabel *candidate : dialog.findChildren<QLabel *>())
            if (candidate->buddy() == control)
                label = candidate;
        QVERIFY2(label, qPrintable(control->objectName()));
        QCOMPARE(control->accessibleName(), QString(label->text()).remove(QLatin1Char('&')));
    }
    QTRY_VERIFY(table->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QTRY_VERIFY(simplify->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QTRY_VERIFY(convex->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QTRY_VERIFY(holes->hasFocus());
    // Alt+P goes back to the table of polygons.
    QTest::keyClick(&dialog, Qt::Key_P, Qt::AltModifier);
    QTRY_VERIFY(table->hasFocus());
}

void FieldImportDialogTest::listsThePartfields()
{
    FieldImportDialog dialog(kThreePartfields);
    QVERIFY(dialog.listsPartfields());
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QVERIFY(!table->isHidden());
    QCOMPARE(dialog.findChild<QLabel *>(QStringLiteral("featuresLabel"))->text(), QStringLiteral("&Partfields in the file:"));
    const Loaded<std::vector<IsoxmlPartfield>> listed =
        isoxmlPartfields(taskData(kThreePartfields), kThreePartfields.toStdString());
    QVERIFY(listed.ok());
    QAbstractItemModel *model = table->model();
    QCOMPARE(model->rowCount(), 3);
    QCOMPARE(std::size_t(model->rowCount()), listed.value->size());
    const QStringList names {QStringLiteral("Upper Terrace"), QStringLiteral("Pond Field"), QStringLiteral("Orchard Corner")};
    const QStringList ids {QStringLiteral("PFD-11"), QStringLiteral("PFD-12"), QStringLiteral("PFD-13")};
    const QStringList boundaries {QStringLiteral("yes"), QStringLiteral("yes"), QStringLiteral("none")};
    const QStringList holes {QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("0")};
    const QStringList obstacles {QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("0")};
    for (int row = 0; row < 3; ++row) {
        const IsoxmlPartfield &partfield = listed.value->at(std::size_t(row));
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::NameColumn).data().toString(), names[row]);
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::IdColumn).data().toString(), ids[row]);
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::AreaColumn).data().toString(), areaText(partfield.area, QLocale()));
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::BoundaryColumn).data().toString(), boundaries[row]);
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::HolesColumn).data().toString(), holes[row]);
        QCOMPARE(model->index(row, IsoxmlPartfieldModel::ObstaclesColumn).data().toString(), obstacles[row]);
    }
    // The areas as the file states them, in the unit of the preferences (hectares here).
    QCOMPARE(model->index(1, IsoxmlPartfieldModel::AreaColumn).data().toString(), areaText(17986.0, QLocale()));
    QCOMPARE(model->headerData(IsoxmlPartfieldModel::AreaColumn, Qt::Horizontal).toString(), QStringLiteral("Stated area"));
    QVERIFY(model->index(2, IsoxmlPartfieldModel::NameColumn).data(Qt::ToolTipRole).toString().contains(
        QStringLiteral("no boundary")));
    QVERIFY(!model->index(0, IsoxmlPartfieldModel::NameColumn).data(Qt::ToolTipRole).isValid());
    // ISOXML boundaries are not cleaned: the tolerances are not offered.
    QVERIFY(dialog.findChild<QDoubleSpinBox *>(QStringLiteral("simplifyBox"))->isHidden());
    QVERIFY(dialog.findChild<QDoubleSpinBox *>(QStringLiteral("convexToleranceBox"))->isHidden());
    // The file has holes and obstacles: they are read.
    QVERIFY(dialog.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"))->isChecked());
    // The first partfield is chosen and imported as core reads it.
    QCOMPARE(dialog.partfieldChoice().index, std::optional<std::size_t>(0));
    const Loaded<Field> first = partfieldRead(kThreePartfields, 0, true);
    QVERIFY(first.ok());
    QVERIFY(dialog.field().has_value());
    QCOMPARE(*dialog.field(), *first.value);

    // A file of two partfields without holes leaves the box off.
    FieldImportDialog plain(QStringLiteral(FURROW_FIXTURES_DIR "/isoxml/two-partfields.xml"));
    QCOMPARE(plain.findChild<QTableView *>(QStringLiteral("featureTable"))->model()->rowCount(), 2);
    QVERIFY(!plain.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"))->isChecked());
}

void FieldImportDialogTest::keyboardPicksAPartfield()
{
    FieldImportDialog dialog(kThreePartfields);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTRY_VERIFY(table->hasFocus());
    QSignalSpy imported(&dialog, &FieldImportDialog::importChanged);
    QTest::keyClick(table, Qt::Key_Down);
    QCOMPARE(imported.count(), 1);
    QCOMPARE(dialog.partfieldChoice().index, std::optional<std::size_t>(1));
    QVERIFY(dialog.partfieldChoice().obstacles);
    const Loaded<Field> direct = partfieldRead(kThreePartfields, 1, true);
    QVERIFY(direct.ok());
    QVERIFY(dialog.field().has_value());
    QCOMPARE(*dialog.field(), *direct.value);
    QCOMPARE(dialog.field()->name, std::string("Pond Field"));
    QCOMPARE(dialog.field()->boundary.size(), std::size_t(4));
    QCOMPARE(dialog.field()->obstacles.size(), std::size_t(2)); // the pond and the pylon
    // What the user reads before accepting: the name, its corners, the net area and obstacles.
    const QString result = resultText(dialog);
    QVERIFY2(result.contains(QStringLiteral("“Pond Field”: 4 corners")), qPrintable(result));
    QVERIFY2(result.contains(FieldPainter::areaSummary(*direct.value, QLocale())), qPrintable(result));
    QVERIFY(importButton(dialog)->isEnabled());
    QTest::keyClick(table, Qt::Key_Return);
    QTRY_COMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(*dialog.field(), *direct.value);
}

void FieldImportDialogTest::partfieldWithoutBoundaryRefused()
{
    FieldImportDialog dialog(kThreePartfields);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTRY_VERIFY(table->hasFocus());
    QTest::keyClick(table, Qt::Key_End, Qt::ControlModifier); // the last row
    QCOMPARE(table->currentIndex().row(), 2);
    QCOMPARE(dialog.partfieldChoice().index, std::optional<std::size_t>(2));
    QVERIFY(!dialog.field().has_value());
    const Problem *none = find(dialog.problems(), ProblemCode::IsoxmlNoBoundary);
    QVERIFY(none);
    QCOMPARE(none->subject, std::string("Orchard Corner"));
    const QString result = resultText(dialog);
    QVERIFY2(result.contains(QStringLiteral("This partfield cannot be imported")), qPrintable(result));
    QVERIFY2(result.contains(ProblemText::message(*none)), qPrintable(result));
    QVERIFY(!importButton(dialog)->isEnabled());
    // Neither Return nor the Import button accepts it.
    QTest::keyClick(table, Qt::Key_Return);
    QVERIFY(dialog.isVisible());
    QTest::mouseClick(importButton(dialog), Qt::LeftButton);
    QVERIFY(dialog.isVisible());
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    // Back to one with a boundary: it can be accepted again.
    QTest::keyClick(table, Qt::Key_Home, Qt::ControlModifier);
    QVERIFY(dialog.field().has_value());
    QVERIFY(importButton(dialog)->isEnabled());
}

void FieldImportDialogTest::partfieldHolesRefusedWhenNotRead()
{
    FieldImportDialog dialog(kThreePartfields);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    QTRY_VERIFY(table->hasFocus());
    QTest::keyClick(table, Qt::Key_Down);
    QVERIFY(dialog.field().has_value());
    QSignalSpy imported(&dialog, &FieldImportDialog::importChanged);
    QTest::keyClick(&dialog, Qt::Key_H, Qt::AltModifier);
    QTRY_COMPARE(imported.count(), 1);
    QVERIFY(!dialog.partfieldChoice().obstacles);
    QVERIFY(!dialog.field().has_value());
    const Loaded<Field> direct = partfieldRead(kThreePartfields, 1, false);
    QVERIFY(!direct.ok());
    const Problem *hole = find(dialog.problems(), ProblemCode::IsoxmlHoles);
    QVERIFY(hole);
    QCOMPARE(dialog.problems().size(), direct.problems.size());
    QVERIFY2(resultText(dialog).contains(ProblemText::message(*hole)), qPrintable(resultText(dialog)));
    QVERIFY(!importButton(dialog)->isEnabled());
    // The plain rectangle needs no obstacles.
    QTest::keyClick(table, Qt::Key_Up);
    QVERIFY(dialog.field().has_value());
    QVERIFY(dialog.field()->obstacles.empty());
}

void FieldImportDialogTest::partfieldNamesAndTabOrder()
{
    FieldImportDialog dialog(kThreePartfields);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *table = dialog.findChild<QTableView *>(QStringLiteral("featureTable"));
    auto *holes = dialog.findChild<QCheckBox *>(QStringLiteral("holesAsObstaclesBox"));
    auto *label = dialog.findChild<QLabel *>(QStringLiteral("featuresLabel"));
    QCOMPARE(label->buddy(), table);
    QVERIFY(!table->horizontalScrollBar()->isVisible()); // every column shows at first
    QCOMPARE(table->accessibleName(), QStringLiteral("Partfields in the file:"));
    QCOMPARE(holes->text(), QStringLiteral("Read &holes and obstacles"));
    QCOMPARE(holes->accessibleName(), QStringLiteral("Read holes and obstacles"));
    QVERIFY(!dialog.findChild<QLabel *>(QStringLiteral("resultLabel"))->accessibleName().isEmpty());
    // The hidden tolerances are skipped: the table, the box, then the buttons.
    QTRY_VERIFY(table->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QTRY_VERIFY(holes->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QTRY_VERIFY(dialog.findChild<QDialogButtonBox *>(QStringLiteral("buttons"))->isAncestorOf(QApplication::focusWidget()));
    // Alt+P goes back to the table of partfields.
    QTest::keyClick(&dialog, Qt::Key_P, Qt::AltModifier);
    QTRY_VERIFY(table->hasFocus());
    // Escape cancels.
    QTest::keyClick(table, Qt::Key_Escape);
    QTRY_COMPARE(dialog.result(), int(QDialog::Rejected));
    QVERIFY(!dialog.isVisible());
}

QTEST_MAIN(FieldImportDialogTest)
#include "field_import_dialog_test.moc"
