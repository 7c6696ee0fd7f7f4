// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan --isoxml as a user runs it: the directory is made and holds a TASKDATA.XML
// that validates against the ISO 11783-10 schema and reads back to the field; a field in
// local metres without --reference, a bad --reference and a directory that cannot be written
// exit 2 with the reason.
#include "process_run.h"
#include "io/isoxml.h"
#include "io/project_file.h"
#include "planning/planner.h"

#include <QTest>

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
const QString kGeoField = QStringLiteral(FURROW_FIXTURES_DIR "/good/hexagon-yambol.geojson");
const QString kTaskData = QStringLiteral(FURROW_FIXTURES_DIR "/isoxml/two-partfields.xml");
const QString kSchema = QStringLiteral(FURROW_ISOXML_SCHEMA);
const QString kXmllint = QStringLiteral(FURROW_XMLLINT);

using Run = furrow::testing::ProcessRun;

Run run(const QString &program, const QStringList &arguments) { return furrow::testing::runProcess(program, arguments); }

Run cli(const QStringList &arguments) { return run(kCli, QStringList {QStringLiteral("plan")} + arguments); }

int countOf(const QByteArray &text, const char *needle) { return int(text.count(needle)); }

} // namespace

class TestIsoxmlCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void writesValidTaskData();
    void geoReferencedFieldNeedsNoReference();
    void taskDataAsField();
    void localFieldWithoutReference();
    void badReference();
    void unwritableDirectory();
};

void TestIsoxmlCommand::initTestCase()
{
    QVERIFY2(!kXmllint.isEmpty(), "xmllint (libxml2-utils) was not found when the build was configured");
}

void TestIsoxmlCommand::writesValidTaskData()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("terminal/task"));
    const Run r = cli({kExample, QStringLiteral("--isoxml"), out, QStringLiteral("--reference"), QStringLiteral("26.5,42.5")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.isEmpty()); // files only, unless --summary json asks for more
    const QString file = out + QStringLiteral("/TASKDATA.XML");
    QVERIFY(QFile::exists(file));
    const Run check = run(kXmllint, {QStringLiteral("--noout"), QStringLiteral("--schema"), kSchema, file});
    QVERIFY2(check.exitCode == 0, check.err.constData());

    // As many guidance lines as the plan has passes.
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(kExample.toStdString());
    QVERIFY(project.ok());
    const auto plan = furrow::planField(project.value->field, project.value->machine, project.value->settings);
    QVERIFY(plan.ok());
    QFile in(file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray xml = in.readAll();
    QCOMPARE(countOf(xml, "<LSG A=\"5\""), int(plan.value().passes.size()));
    QCOMPARE(countOf(xml, "<PLN A=\"1\""), 1);
    QVERIFY(xml.contains("ManagementSoftwareManufacturer=\"Furrow\""));

    // Written again over the old one, with the summary on stdout as well.
    const Run again = cli({kExample, QStringLiteral("--isoxml"), out, QStringLiteral("--reference=26.5,42.5"),
                           QStringLiteral("--summary"), QStringLiteral("json")});
    QCOMPARE(again.exitCode, 0);
    QVERIFY(again.out.contains("\"passes\""));
}

void TestIsoxmlCommand::geoReferencedFieldNeedsNoReference()
{
    QTemporaryDir dir;
    const Run r = cli({QStringLiteral("--field"), kGeoField, QStringLiteral("--preset"), QStringLiteral("trendafilov2018"),
                       QStringLiteral("--isoxml"), dir.path()});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("TASKDATA.XML"))));
}

void TestIsoxmlCommand::taskDataAsField()
{
    // Another program's task data in, Furrow's out: the first partfield, with a warning
    // that there are two.
    QTemporaryDir dir;
    const Run r = cli({QStringLiteral("--field"), kTaskData, QStringLiteral("--preset"), QStringLiteral("trendafilov2018"),
                       QStringLiteral("--isoxml"), dir.path()});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.err.contains("two-partfields.xml:20:"));
    QVERIFY(r.err.contains("warning"));
    QFile in(dir.filePath(QStringLiteral("TASKDATA.XML")));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QVERIFY(in.readAll().contains("C=\"Gärtnerweg\""));
}

void TestIsoxmlCommand::localFieldWithoutReference()
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("task"));
    const Run r = cli({kExample, QStringLiteral("--isoxml"), out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("ISOXML"));
    QVERIFY(r.err.contains(out.toUtf8()));
    QVERIFY(!QFileInfo::exists(out));
}

void TestIsoxmlCommand::badReference()
{
    QTemporaryDir dir;
    for (const char *reference : {"26.5", "east,north", "26.5;42.5"}) {
        const Run r = cli({kExample, QStringLiteral("--isoxml"), dir.path(), QStringLiteral("--reference"),
                           QString::fromLatin1(reference)});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--reference"), r.err.constData());
    }
    // Latitude first by mistake: not a place on the Earth.
    const Run swapped = cli({kExample, QStringLiteral("--isoxml"), dir.path(), QStringLiteral("--reference"),
                             QStringLiteral("42.5,126.5")});
    QCOMPARE(swapped.exitCode, 2);
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("TASKDATA.XML"))));
}

void TestIsoxmlCommand::unwritableDirectory()
{
    QTemporaryDir dir;
    const QString blocker = dir.filePath(QStringLiteral("a-file"));
    QFile file(blocker);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    const QString out = blocker + QStringLiteral("/task");
    const Run r = cli({kExample, QStringLiteral("--isoxml"), out, QStringLiteral("--reference"), QStringLiteral("26.5,42.5")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(out.toUtf8()), r.err.constData());
}

QTEST_GUILESS_MAIN(TestIsoxmlCommand)
#include "test_isoxml_command.moc"
