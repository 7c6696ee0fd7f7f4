// SPDX-License-Identifier: GPL-3.0-or-later
// Replays every file of tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/
// through the fuzz targets' checks, so a finding that was fixed stays fixed in every build.
#include "fuzz_inputs.h"

#include <QElapsedTimer>
#include <QTest>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace {

using Check = std::string (*)(const std::uint8_t *, std::size_t);

struct Target {
    const char *name;
    Check check;
};

const Target kTargets[] = {
    {"fuzz_project", furrow::fuzz::checkProjectInput},
    {"fuzz_csv", furrow::fuzz::checkCsvInput},
    {"fuzz_geojson", furrow::fuzz::checkGeoJsonInput},
    {"fuzz_planner", furrow::fuzz::checkPlannerInput},
    {"fuzz_isoxml", furrow::fuzz::checkIsoxmlInput},
    {"fuzz_gis_import", furrow::fuzz::checkGisImportInput},
};

// The seed corpus must not shrink to nothing unnoticed (a replay of no files cannot fail).
constexpr int kLeastSeedsPerTarget = 3;
constexpr std::string_view kKnownPrefix = "known-";
// What the fuzzers count as a hang (-timeout=2); here without sanitizers, so with room. [ms]
constexpr qint64 kMostMillisecondsPerInput = 2000;
// In a sanitized build every input costs several times as much, and a wall-clock limit would
// only measure the machine's load: there .ci/fuzz replays the same files under libFuzzer's own
// -timeout instead, and this test checks only what the inputs do.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

std::vector<std::filesystem::path> filesIn(const std::filesystem::path &folder)
{
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(folder))
        for (const auto &entry : std::filesystem::directory_iterator(folder))
            if (entry.is_regular_file())
                files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

class FuzzReplayTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("furrow-test");
        QCoreApplication::setApplicationName("furrow-test-fuzz-replay");
    }

    void seedCorpusPresent_data()
    {
        QTest::addColumn<QString>("target");
        for (const Target &target : kTargets)
            QTest::newRow(target.name) << QString::fromLatin1(target.name);
    }
    void seedCorpusPresent()
    {
        QFETCH(QString, target);
        const auto seeds = filesIn(std::filesystem::path(FURROW_FUZZ_DIR) / "corpus" / target.toStdString());
        QVERIFY2(int(seeds.size()) >= kLeastSeedsPerTarget, qPrintable(target));
    }

    void replay_data()
    {
        QTest::addColumn<int>("target");
        QTest::addColumn<QString>("path");
        for (int t = 0; t < int(std::size(kTargets)); ++t)
            for (const char *folder : {"corpus", "regressions"})
                for (const auto &file : filesIn(std::filesystem::path(FURROW_FUZZ_DIR) / folder / kTargets[t].name))
                    QTest::newRow(qPrintable(QStringLiteral("%1/%2/%3").arg(folder, kTargets[t].name,
                                                                           QString::fromStdString(file.filename().string()))))
                        << t << QString::fromStdString(file.string());
    }
    void replay()
    {
        QFETCH(int, target);
        QFETCH(QString, path);
        std::ifstream in(path.toStdString(), std::ios::binary);
        QVERIFY(in);
        const std::vector<char> bytes {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        QElapsedTimer timer;
        timer.start();
        std::string failure =
            kTargets[target].check(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
        const qint64 elapsed = timer.elapsed();
        if (!kSanitized && failure.empty() && elapsed > kMostMillisecondsPerInput)
            failure = "took " + std::to_string(elapsed) + " ms";
        // A finding not fixed yet is named known-*: it must keep failing until it is fixed
        // (then QtTest reports XPASS, and the file is renamed without the prefix).
        if (std::filesystem::path(path.toStdString()).filename().string().starts_with(kKnownPrefix))
            QEXPECT_FAIL("", "a known finding, not fixed yet (tests/fuzz/README.md)", Continue);
        QVERIFY2(failure.empty(), failure.c_str());
    }
};

QTEST_GUILESS_MAIN(FuzzReplayTest)
#include "fuzz_replay_test.moc"
