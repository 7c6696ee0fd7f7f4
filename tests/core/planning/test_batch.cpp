// SPDX-License-Identifier: GPL-3.0-or-later
// Batch planning (core/planning/batch.h): each input's figures are those of planning it on
// its own, in the order given, whatever the number of threads; a bad input gets its problem
// and the others are planned; progress counts every input once, up to the total.
#include "core/planning/random_fields.h"
#include "io/field_import.h"
#include "io/file_access.h"
#include "io/plan_export.h"
#include "io/report_csv.h"
#include "planning/batch.h"

#include <QTest>

#include <QDir>
#include <QTemporaryDir>

#include <mutex>
#include <set>
#include <thread>

using namespace furrow;

namespace {

const std::string kExamples = FURROW_EXAMPLES_DIR;
const std::string kFixtures = FURROW_FIXTURES_DIR;

std::vector<std::string> examples()
{
    std::vector<std::string> files;
    for (const QString &name : QDir(QString::fromStdString(kExamples)).entryList({QStringLiteral("*.furrow")}, QDir::Files, QDir::Name))
        files.push_back(kExamples + "/" + name.toStdString());
    return files;
}

// What the summary says of a plan, key by key, to compare two plans' figures exactly.
std::string summaryOf(const PlanFigures &figures) { return summaryCsv({{"x", figures, {}}}); }

// The input planned on its own, as furrow-cli plan does.
std::string plannedDirectly(const std::string &file)
{
    const Loaded<Project> loaded = openFile(file);
    if (!loaded.ok())
        return "unreadable";
    const auto plan = planField(loaded.value->field, loaded.value->machine, loaded.value->settings);
    if (!plan.ok())
        return "not planned";
    return summaryOf(planFigures(plan.value()));
}

bool hasCode(const Problems &problems, ProblemCode code)
{
    return std::any_of(problems.begin(), problems.end(), [code](const Problem &p) { return p.code == code && p.isError(); });
}

} // namespace

class TestBatch : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void examplesAndBrokenFiles();
    void sameFiguresWithAnyThreadCount_data();
    void sameFiguresWithAnyThreadCount();
    void geoReferencedFieldsInThreads();
    void progressCountsEveryInput();
    void plannedHookSeesEachPlan();
    void plannedHookErrorFailsTheInput();
    void threadCount();
    void summaryRowsNameTheFile();

private:
    QTemporaryDir dir_;
    std::vector<std::string> randomFields_;
};

void TestBatch::initTestCase()
{
    QVERIFY(dir_.isValid());
    QVERIFY(examples().size() >= 2);
    // Forty random fields of 1 to 20 ha as CSV files (fixed seed), to give the threads
    // work enough to overlap.
    std::mt19937 random(20261216);
    for (int i = 0; i < 40; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 300.0);
        std::string text = "x,y\n";
        for (const Vec2 &p : field.boundary)
            text += csvNumber(p.x()) + "," + csvNumber(p.y()) + "\n";
        const std::string path = dir_.filePath(QStringLiteral("field-%1.csv").arg(i)).toStdString();
        QVERIFY(writeFileAtomically(path, text).empty());
        randomFields_.push_back(path);
    }
}

void TestBatch::examplesAndBrokenFiles()
{
    std::vector<std::string> files = examples();
    const std::string notConvex = kFixtures + "/bad/csv-bow-tie.csv"; // still refused
    const std::string missingRadius = kFixtures + "/bad/furrow-missing-radius.furrow";
    const std::string missing = dir_.filePath(QStringLiteral("no-such-field.csv")).toStdString();
    files.insert(files.begin() + 1, notConvex);
    files.push_back(missingRadius);
    files.push_back(missing);

    BatchOptions options;
    options.threads = 3;
    const std::vector<BatchResult> results = planBatch(files, options);
    QCOMPARE(results.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i)
        QCOMPARE(results[i].file, files[i]);

    for (const std::string &example : examples()) {
        const auto it = std::find_if(results.begin(), results.end(), [&](const BatchResult &r) { return r.file == example; });
        QVERIFY(it != results.end());
        QVERIFY2(it->ok(), example.c_str());
        QVERIFY(!hasErrors(it->problems));
        QCOMPARE(summaryOf(*it->figures), plannedDirectly(example));
        QVERIFY(it->figures->statistics.passes > 0);
    }
    // A boundary that crosses itself (one that is not convex is planned on cells, issue 11).
    const BatchResult &bad = results[1];
    QVERIFY(!bad.ok());
    QVERIFY(hasCode(bad.problems, ProblemCode::FieldSelfIntersection));
    QCOMPARE(bad.problems.front().file, notConvex);
    QVERIFY(!results[files.size() - 2].ok());
    QVERIFY(hasCode(results[files.size() - 2].problems, ProblemCode::JsonMissingKey));
    QVERIFY(!results.back().ok());
    QVERIFY(hasCode(results.back().problems, ProblemCode::FileUnreadable));
    QCOMPARE(results.back().problems.front().file, missing);
}

void TestBatch::sameFiguresWithAnyThreadCount_data()
{
    QTest::addColumn<unsigned>("threads");
    QTest::newRow("1") << 1u;
    QTest::newRow("2") << 2u;
    QTest::newRow("7") << 7u;
    QTest::newRow("default") << 0u;
}

void TestBatch::sameFiguresWithAnyThreadCount()
{
    QFETCH(unsigned, threads);
    BatchOptions options;
    options.threads = threads;
    const std::vector<BatchResult> results = planBatch(randomFields_, options);
    QCOMPARE(results.size(), randomFields_.size());
    std::size_t planned = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
        QCOMPARE(results[i].file, randomFields_[i]);
        // Planned in parallel, each is as it is planned alone: no state shared between plans.
        const std::string got = results[i].ok() ? summaryOf(*results[i].figures) : std::string("not planned");
        QCOMPARE(got, plannedDirectly(randomFields_[i]));
        planned += results[i].ok() ? 1 : 0;
    }
    QVERIFY(planned >= results.size() * 3 / 4); // most of them, or the check says little
}

// GeoJSON fields are projected through PROJ while other threads do the same: each must come
// out as it does alone (a PROJ context shared between threads would garble or crash).
void TestBatch::geoReferencedFieldsInThreads()
{
    const std::vector<std::string> kinds {kFixtures + "/good/hexagon-yambol.geojson", kFixtures + "/good/hexagon-polygon.json",
                                          kFixtures + "/good/hexagon.csv"};
    std::vector<std::string> files;
    for (int i = 0; i < 8; ++i)
        files.insert(files.end(), kinds.begin(), kinds.end());
    BatchOptions options;
    options.threads = 4;
    const std::vector<BatchResult> results = planBatch(files, options);
    QCOMPARE(results.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        QVERIFY2(results[i].ok(), files[i].c_str());
        QCOMPARE(summaryOf(*results[i].figures), plannedDirectly(files[i]));
    }
}

void TestBatch::progressCountsEveryInput()
{
    std::vector<std::pair<std::size_t, std::size_t>> calls;
    std::set<std::thread::id> callers;
    bool concurrent = false;
    std::mutex guard;
    BatchOptions options;
    options.threads = 4;
    options.progress = [&](std::size_t done, std::size_t total) {
        // The batch promises one call at a time: try_lock fails only if two overlap.
        std::unique_lock lock(guard, std::try_to_lock);
        if (!lock.owns_lock()) {
            concurrent = true;
            return;
        }
        calls.emplace_back(done, total);
        callers.insert(std::this_thread::get_id());
    };
    const std::vector<BatchResult> results = planBatch(randomFields_, options);
    QVERIFY(!concurrent);
    QCOMPARE(calls.size(), randomFields_.size());
    for (std::size_t i = 0; i < calls.size(); ++i) {
        QCOMPARE(calls[i].first, i + 1);
        QCOMPARE(calls[i].second, randomFields_.size());
    }
    QVERIFY(callers.count(std::this_thread::get_id()) == 0); // the workers report, not the caller
    QVERIFY(!callers.empty());
}

void TestBatch::plannedHookSeesEachPlan()
{
    std::mutex lock;
    std::map<std::size_t, int> passes;
    BatchOptions options;
    options.threads = 2;
    options.planned = [&](std::size_t index, const Project &project, const Plan &plan) {
        const std::lock_guard guard(lock);
        passes[index] = plan.statistics.passes;
        return project.field.boundary.empty() ? Problems {Problem {ProblemCode::FieldTooFewVertices}} : Problems {};
    };
    const std::vector<std::string> files = examples();
    const std::vector<BatchResult> results = planBatch(files, options);
    QCOMPARE(passes.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        QVERIFY(results[i].ok());
        QCOMPARE(passes[i], results[i].figures->statistics.passes);
    }
}

void TestBatch::plannedHookErrorFailsTheInput()
{
    BatchOptions options;
    options.planned = [](std::size_t index, const Project &, const Plan &) {
        if (index != 0)
            return Problems {};
        Problem p {ProblemCode::FileWriteFailed};
        p.detail = "disk full";
        return Problems {p};
    };
    const std::vector<BatchResult> results = planBatch(examples(), options);
    QVERIFY(!results[0].ok());
    QVERIFY(hasCode(results[0].problems, ProblemCode::FileWriteFailed));
    QVERIFY(results[1].ok());
}

void TestBatch::threadCount()
{
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    QCOMPARE(batchThreadCount(0, 1000), hardware);
    QCOMPARE(batchThreadCount(4, 1000), 4u);
    QCOMPARE(batchThreadCount(8, 3), 3u);
    QCOMPARE(batchThreadCount(8, 0), 1u);
    QVERIFY(planBatch({}, {}).empty());
}

void TestBatch::summaryRowsNameTheFile()
{
    const std::string bad = kFixtures + "/bad/csv-bow-tie.csv"; // not convex would be planned (issue 11)
    std::vector<std::string> files = examples();
    files.push_back(bad);
    const std::vector<BatchResult> results = planBatch(files);
    const std::vector<SummaryRow> rows = batchSummaryRows(results, [](const BatchResult &r) {
        return "bad: " + std::to_string(r.problems.size());
    });
    QCOMPARE(rows.size(), files.size());
    for (std::size_t i = 0; i + 1 < files.size(); ++i) {
        QCOMPARE(rows[i].name, files[i]);
        QVERIFY(rows[i].figures.has_value());
        QVERIFY(rows[i].problem.empty());
    }
    QCOMPARE(rows.back().name, bad);
    QVERIFY(!rows.back().figures.has_value());
    QCOMPARE(rows.back().problem, "bad: " + std::to_string(results.back().problems.size()));
}

QTEST_GUILESS_MAIN(TestBatch)
#include "test_batch.moc"
