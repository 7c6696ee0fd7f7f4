// SPDX-License-Identifier: GPL-3.0-or-later
// What the Debian package installs: a valid desktop entry that names the installed program,
// icon and project MIME type; an icon that renders; every file in its place after
// `cmake --install`; the installed example project loads.
#include "io/project_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QSettings>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {

const QString kSourceDir = QStringLiteral(FURROW_SOURCE_DIR);
const QString kDesktopFile = kSourceDir + QStringLiteral("/packaging/furrow.desktop");
const QString kMimeFile = kSourceDir + QStringLiteral("/packaging/furrow-mime.xml");
const QString kIconFile = kSourceDir + QStringLiteral("/resources/icons/furrow.svg");
constexpr int kProcessTimeout = 120000; // [ms] a hung tool fails the test instead of hanging it

// The [Desktop Entry] group: key -> value (the format is simple enough to read by hand,
// and QSettings would unescape ';' lists).
QMap<QString, QString> readDesktopEntry(const QString &path)
{
    QMap<QString, QString> entry;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return entry;
    bool inGroup = false;
    while (!file.atEnd()) {
        const QString line = QString::fromUtf8(file.readLine()).trimmed();
        if (line.startsWith(QLatin1Char('[')))
            inGroup = line == QStringLiteral("[Desktop Entry]");
        else if (inGroup && line.contains(QLatin1Char('=')) && !line.startsWith(QLatin1Char('#')))
            entry.insert(line.section(QLatin1Char('='), 0, 0), line.section(QLatin1Char('='), 1));
    }
    return entry;
}

struct MimeType {
    QString type;
    QStringList globs;
};

QList<MimeType> readMimeTypes(const QString &path)
{
    QList<MimeType> types;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return types;
    QXmlStreamReader xml(&file);
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QStringLiteral("mime-type"))
            types.append({xml.attributes().value(QStringLiteral("type")).toString(), {}});
        else if (xml.name() == QStringLiteral("glob") && !types.isEmpty())
            types.last().globs << xml.attributes().value(QStringLiteral("pattern")).toString();
    }
    if (xml.hasError())
        qWarning("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return xml.hasError() ? QList<MimeType> {} : types;
}

} // namespace

class PackagingTest : public QObject {
    Q_OBJECT

private slots:
    void desktopEntryIsValid();
    void desktopEntryNamesWhatIsInstalled();
    void iconRenders();
    void installPutsEveryFileInPlace();
    void packageRecommendsFonts();
};

void PackagingTest::desktopEntryIsValid()
{
    const QString validator = QStringLiteral(FURROW_DESKTOP_FILE_VALIDATE);
    QVERIFY2(!validator.isEmpty() && QFileInfo(validator).isExecutable(),
             "desktop-file-validate not found: install the Debian package desktop-file-utils");
    QProcess process;
    process.start(validator, {kDesktopFile});
    QVERIFY(process.waitForFinished(kProcessTimeout));
    const QString output = QString::fromLocal8Bit(process.readAllStandardOutput() + process.readAllStandardError());
    QVERIFY2(process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0, qPrintable(output));
    QVERIFY2(!output.contains(QStringLiteral("error:")), qPrintable(output));
}

void PackagingTest::desktopEntryNamesWhatIsInstalled()
{
    const QMap<QString, QString> entry = readDesktopEntry(kDesktopFile);
    QCOMPARE(entry.value(QStringLiteral("Type")), QStringLiteral("Application"));
    QCOMPARE(entry.value(QStringLiteral("Exec")).section(QLatin1Char(' '), 0, 0), QStringLiteral(FURROW_GUI_NAME));
    QCOMPARE(entry.value(QStringLiteral("Icon")), QFileInfo(kIconFile).completeBaseName());

    const QList<MimeType> types = readMimeTypes(kMimeFile);
    QCOMPARE(types.size(), 1);
    QCOMPARE(types.first().globs, QStringList {QStringLiteral("*.furrow")});
    const QStringList declared = entry.value(QStringLiteral("MimeType")).split(QLatin1Char(';'), Qt::SkipEmptyParts);
    QVERIFY2(declared.contains(types.first().type), qPrintable(entry.value(QStringLiteral("MimeType"))));
}

void PackagingTest::iconRenders()
{
    QSvgRenderer renderer(kIconFile);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.defaultSize().width(), renderer.defaultSize().height()); // icons are square
    // At the smallest size a menu shows it, the middle of the icon is drawn (the field).
    QImage image(QSize(16, 16), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    renderer.render(&painter);
    painter.end();
    QVERIFY(qAlpha(image.pixel(8, 8)) == 255);
    QVERIFY(qAlpha(image.pixel(0, 0)) == 0); // and the corners are left free
}

void PackagingTest::installPutsEveryFileInPlace()
{
    QTemporaryDir prefix;
    QVERIFY(prefix.isValid());
    QProcess process;
    process.start(QStringLiteral(FURROW_CMAKE_COMMAND),
                  {QStringLiteral("--install"), QStringLiteral(FURROW_BINARY_DIR), QStringLiteral("--prefix"), prefix.path()});
    QVERIFY(process.waitForFinished(kProcessTimeout));
    QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());

    const QDir root(prefix.path());
    for (const char *file : {"bin/furrow", "bin/furrow-cli"})
        QVERIFY2(QFileInfo(root.filePath(QLatin1String(file))).isExecutable(), file);
    for (const char *file : {"share/applications/furrow.desktop", "share/icons/hicolor/scalable/apps/furrow.svg",
                             "share/mime/packages/furrow.xml", "share/doc/furrow/copyright",
                             "share/furrow/examples/shieh1993-hexagon.furrow"})
        QVERIFY2(QFileInfo::exists(root.filePath(QLatin1String(file))), file);

    // The installed example is a project Furrow opens without a problem.
    const std::string example = QFile::encodeName(root.filePath(QStringLiteral("share/furrow/examples/shieh1993-hexagon.furrow"))).toStdString();
    const furrow::Loaded<furrow::Project> loaded = furrow::loadProject(example);
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(loaded.value->field.boundary.size(), std::size_t(6));
}

void PackagingTest::packageRecommendsFonts()
{
    // The .deb as CPack builds it, and its control file as dpkg reads it.
    QTemporaryDir output;
    QVERIFY(output.isValid());
    const QString cpack = QFileInfo(QStringLiteral(FURROW_CMAKE_COMMAND)).dir().filePath(QStringLiteral("cpack"));
    QProcess process;
    process.setWorkingDirectory(QStringLiteral(FURROW_BINARY_DIR));
    process.start(cpack, {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("-B"), output.path()});
    QVERIFY(process.waitForFinished(kProcessTimeout));
    QVERIFY2(process.exitCode() == 0, (process.readAllStandardOutput() + process.readAllStandardError()).constData());
    const QStringList packages = QDir(output.path()).entryList({QStringLiteral("*.deb")}, QDir::Files);
    QCOMPARE(packages.size(), 1);

    process.start(QStringLiteral("dpkg-deb"), {QStringLiteral("--field"), QDir(output.path()).filePath(packages.first()),
                                               QStringLiteral("Recommends")});
    QVERIFY(process.waitForFinished(kProcessTimeout));
    QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
    const QStringList recommends = QString::fromUtf8(process.readAllStandardOutput()).trimmed().split(QStringLiteral(", "));
    // Without a CJK font the Traditional Chinese translation shows as empty boxes.
    QVERIFY2(recommends.contains(QStringLiteral("fonts-noto-cjk")), qPrintable(recommends.join(QLatin1Char(','))));
    QVERIFY2(recommends.contains(QStringLiteral("qt6-translations-l10n")), qPrintable(recommends.join(QLatin1Char(','))));
}

QTEST_GUILESS_MAIN(PackagingTest)
#include "packaging_test.moc"
