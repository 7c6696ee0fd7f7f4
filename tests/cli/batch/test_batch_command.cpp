// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli batch as a user runs it: one summary CSV row per input in the order given, each
// example's figures those of planning it directly in core, a broken input's row saying what
// is wrong with exit 2, exit 0 when all are planned, the progress line reaching the total,
// and a CSV that cannot be written naming the file with exit 2.
#include "process_run.h"
#include "csv_reader.h"
#include "io/field_import.h"
#include "io/plan_export.h"
#include "planning/planner.h"

#include <QTest>

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>

namespace {

// Absolute: usage() runs the CLI in a folder of its own.
const QString kCli = QFileInfo(QStringLiteral(FURROW_CLI_PATH)).absoluteFilePath();
const QString kExamples = QFileInfo(QStringLiteral(FURROW_EXAMPLES_DIR)).absoluteFilePath();
const QString kBroken = QFileInfo(QStringLiteral(FURROW_FIXTURES_DIR "/bad/furrow-missing-radius.furrow")).absoluteFilePath();

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

QStringList examples()
{
    QStringList files;
    const QDir dir(kExamples);
    for (const QString &name : dir.entryList({QStringLiteral("*.furrow")}, QDir::Files, QDir::Name))
        files << dir.filePath(name);
    return files;
}

std::optional<QList<QStringList>> readCsvFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    return furrow::test::readCsv(QString::fromUtf8(file.readAll()));
}

// The progress line: "\rplanned N / TOTAL" rewritten in place; the last N it shows.
int lastProgress(const QByteArray &err, int total)
{
    int last = -1;
    const QString text = QString::fromUtf8(err);
    const QRegularExpression line(QStringLiteral("planned (\\d+) / %1").arg(total));
    for (auto it = line.globalMatch(text); it.hasNext();)
        last = it.next().captured(1).toInt();
    return last;
}

} // namespace

class TestBatchCommand : public QObject {
    Q_OBJECT

private slots:
    void examplesAndBrokenFile();
    void allGood();
    void unwritableCsv();
    void reportDir();
    void reportDirThatCannotBeMade();
    void usage_data();
    void usage();
};

void TestBatchCommand::examplesAndBrokenFile()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("summary.csv"));
    QStringList inputs = examples();
    QVERIFY(inputs.size() >= 2);
    inputs.insert(1, kBroken); // not last: the order given is kept around it
    const Run r = run(QStringList {QStringLiteral("batch")} + inputs
                      + QStringList {QStringLiteral("--summary-csv"), csv, QStringLiteral("--threads"), QStringLiteral("2")});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(lastProgress(r.err, int(inputs.size())), int(inputs.size()));
    QVERIFY2(r.err.contains("turning_radius_m"), r.err.constData());

    const auto records = readCsvFile(csv);
    QVERIFY(records);
    QCOMPARE(records->size(), inputs.size() + 1);
    const QStringList &header = records->front();
    QCOMPARE(header.front(), QStringLiteral("name"));
    QCOMPARE(header.back(), QStringLiteral("problem"));
    for (qsizetype i = 0; i < inputs.size(); ++i) {
        const QStringList &row = records->at(i + 1);
        QCOMPARE(row.size(), header.size());
        QCOMPARE(row.front(), inputs[i]);
    }

    // Each example's row holds the figures of planning it here, in core, key by key.
    for (qsizetype i = 0; i < inputs.size(); ++i) {
        if (inputs[i] == kBroken)
            continue;
        const QStringList &row = records->at(i + 1);
        QVERIFY(row.back().isEmpty());
        const furrow::Loaded<furrow::Project> project = furrow::openFile(inputs[i].toStdString());
        QVERIFY(project.ok());
        const auto plan = furrow::planField(project.value->field, project.value->machine, project.value->settings);
        QVERIFY(plan.ok());
        int turnColumns = 0;
        for (const furrow::SummaryEntry &entry : furrow::summaryEntries(furrow::planFigures(plan.value()))) {
            if (const auto *turns = std::get_if<std::map<std::string, int>>(&entry.value)) {
                for (qsizetype c = 0; c < header.size(); ++c) {
                    if (!header[c].startsWith(QLatin1String("turns_")))
                        continue;
                    const auto it = turns->find(header[c].mid(6).toStdString());
                    QCOMPARE(row[c].toInt(), it == turns->end() ? 0 : it->second);
                    ++turnColumns;
                }
                continue;
            }
            const qsizetype at = header.indexOf(QString::fromStdString(entry.key));
            QVERIFY2(at > 0, entry.key.c_str());
            if (const auto *word = std::get_if<std::string>(&entry.value)) {
                QCOMPARE(row[at], QString::fromStdString(*word));
                continue;
            }
            bool ok = false;
            const double value = row[at].toDouble(&ok);
            QVERIFY2(ok, entry.key.c_str());
            if (const auto *count = std::get_if<int>(&entry.value))
                QCOMPARE(value, double(*count));
            else
                QCOMPARE(value, std::get<double>(entry.value)); // exact: the CSV reads back to the same double
        }
        QVERIFY(turnColumns > 0);
    }

    // The broken row: no figures, and why in words, naming the missing key.
    const QStringList &broken = records->at(2);
    for (qsizetype c = 1; c + 1 < broken.size(); ++c)
        QVERIFY2(broken[c].isEmpty(), qPrintable(header[c]));
    QVERIFY2(broken.back().contains(QLatin1String("turning_radius_m")), qPrintable(broken.back()));
    QVERIFY(broken.back().contains(QLatin1String("missing")));
}

void TestBatchCommand::allGood()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("all.csv"));
    // The same project twice, and a bare field file, planned with the default machine.
    const QStringList inputs = examples() + examples() + QStringList {QStringLiteral(FURROW_FIXTURES_DIR "/good/hexagon.csv")};
    QVERIFY(QFile::exists(inputs.back()));
    const Run r = run(QStringList {QStringLiteral("batch"), QStringLiteral("--summary-csv"), csv} + inputs);
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(lastProgress(r.err, int(inputs.size())), int(inputs.size()));
    const auto records = readCsvFile(csv);
    QVERIFY(records);
    QCOMPARE(records->size(), inputs.size() + 1);
    const qsizetype passes = records->front().indexOf(QStringLiteral("passes"));
    QVERIFY(passes > 0);
    for (qsizetype i = 0; i < inputs.size(); ++i) {
        QCOMPARE(records->at(i + 1).front(), inputs[i]);
        QVERIFY(records->at(i + 1).back().isEmpty());
        QVERIFY(records->at(i + 1)[passes].toInt() > 0);
    }
    // The same input gives the same row wherever it stands.
    const qsizetype n = examples().size();
    for (qsizetype i = 0; i < n; ++i)
        QCOMPARE(records->at(i + 1), records->at(i + 1 + n));
}

void TestBatchCommand::unwritableCsv()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("no-such-folder/summary.csv"));
    const Run r = run(QStringList {QStringLiteral("batch"), QStringLiteral("--summary-csv"), csv} + examples());
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(csv.toUtf8()), r.err.constData());
    QVERIFY(!QFile::exists(csv));
}

// --report-dir: one PDF per planned input, named after its file, none for the broken one.
void TestBatchCommand::reportDir()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("summary.csv"));
    const QString reports = dir.filePath(QStringLiteral("reports/made"));
    const QStringList inputs = examples() + QStringList {examples().front(), kBroken};
    const Run r = run(QStringList {QStringLiteral("batch")} + inputs
                      + QStringList {QStringLiteral("--summary-csv"), csv, QStringLiteral("--report-dir"), reports});
#ifdef FURROW_CLI_REPORTS
    QCOMPARE(r.exitCode, 2); // the broken input
    const QStringList pdfs = QDir(reports).entryList({QStringLiteral("*.pdf")}, QDir::Files, QDir::Name);
    QStringList expected;
    for (const QString &example : examples())
        expected << QFileInfo(example).completeBaseName() + QStringLiteral(".pdf");
    expected << QFileInfo(examples().front()).completeBaseName() + QStringLiteral("-2.pdf"); // the second of that stem
    expected.sort();
    QCOMPARE(pdfs, expected);
    for (const QString &example : examples()) {
        const furrow::Loaded<furrow::Project> project = furrow::openFile(example.toStdString());
        QVERIFY(project.ok());
        QProcess text;
        text.start(QStringLiteral("pdftotext"),
                   {QDir(reports).filePath(QFileInfo(example).completeBaseName() + QStringLiteral(".pdf")), QStringLiteral("-")});
        QVERIFY(text.waitForFinished(60000));
        QCOMPARE(text.exitCode(), 0);
        QVERIFY(text.readAllStandardOutput().contains(QByteArray::fromStdString(project.value->name)));
    }
    // Reports written, the CSV holds every row; the broken row alone has a problem.
    const auto records = readCsvFile(csv);
    QVERIFY(records);
    QCOMPARE(records->size(), inputs.size() + 1);
    for (qsizetype i = 0; i < inputs.size(); ++i)
        QCOMPARE(records->at(i + 1).back().isEmpty(), inputs[i] != kBroken);
#else
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--report-dir"));
    QVERIFY(!QFile::exists(csv));
#endif
}

// A report folder that cannot be made (a file is in the way): exit 2 naming it, before any
// planning, and no CSV. (Without the report, --report-dir is refused as soon.)
void TestBatchCommand::reportDirThatCannotBeMade()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("summary.csv"));
    const QString blocker = dir.filePath(QStringLiteral("file"));
    QFile file(blocker);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    const QString reports = blocker + QStringLiteral("/reports");
    const Run r = run(QStringList {QStringLiteral("batch")} + examples()
                      + QStringList {QStringLiteral("--summary-csv"), csv, QStringLiteral("--report-dir"), reports});
    QCOMPARE(r.exitCode, 2);
#ifdef FURROW_CLI_REPORTS
    QVERIFY2(r.err.contains(reports.toUtf8()), r.err.constData());
#else
    QVERIFY2(r.err.contains("--report-dir"), r.err.constData()); // refused before the folder is tried
#endif
    QVERIFY(!r.err.contains("planned"));
    QVERIFY(!QFile::exists(csv));
}

void TestBatchCommand::usage_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("says");
    const QString example = examples().value(0);
    QTest::newRow("no inputs") << QStringList {QStringLiteral("--summary-csv"), QStringLiteral("x.csv")}
                               << QStringLiteral("at least one");
    QTest::newRow("no csv") << QStringList {example} << QStringLiteral("--summary-csv");
    QTest::newRow("no threads") << QStringList {example, QStringLiteral("--summary-csv"), QStringLiteral("x.csv"),
                                                QStringLiteral("--threads"), QStringLiteral("0")}
                                << QStringLiteral("--threads");
    QTest::newRow("threads not a number") << QStringList {example, QStringLiteral("--summary-csv"), QStringLiteral("x.csv"),
                                                          QStringLiteral("--threads"), QStringLiteral("two")}
                                          << QStringLiteral("--threads");
    QTest::newRow("paper") << QStringList {example, QStringLiteral("--summary-csv"), QStringLiteral("x.csv"),
                                           QStringLiteral("--paper"), QStringLiteral("a3")}
                           << QStringLiteral("--paper");
}

void TestBatchCommand::usage()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, says);
    QTemporaryDir dir;
    QProcess process;
    process.setWorkingDirectory(dir.path()); // x.csv, if written by mistake, lands here
    process.setProgram(kCli);
    process.setArguments(QStringList {QStringLiteral("batch")} + arguments);
    process.start();
    QVERIFY(process.waitForFinished(120000));
    QCOMPARE(process.exitCode(), 2);
    QVERIFY2(process.readAllStandardError().contains(says.toUtf8()), qPrintable(says));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("x.csv"))));
}

QTEST_GUILESS_MAIN(TestBatchCommand)
#include "test_batch_command.moc"
