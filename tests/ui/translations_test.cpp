// SPDX-License-Identifier: GPL-3.0-or-later
// The compiled translations: Bulgarian and Traditional Chinese reach the menus, the field
// view's labels and the problem messages; English supplies the plural forms.
#include "model/problem.h"
#include "text/problem_text.h"
#include "widgets/field_painter.h"
#include "workbench/main_window.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QFile>
#include <QMenu>
#include <QXmlStreamReader>
#include <QMenuBar>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>

using namespace furrow;

namespace {

QString qmFile(const QString &language) { return QStringLiteral(FURROW_QM_DIR "/furrow_%1.qm").arg(language); }

// Every entry of a menu and of its submenus (File ▸ Open Example, Export, Edit ▸ Snap to
// Grid, …), each submenu's title before its entries.
void addMenuTexts(const QMenu &menu, QStringList &texts)
{
    for (QAction *action : menu.actions()) {
        if (action->isSeparator())
            continue;
        texts << action->text();
        if (QMenu *submenu = action->menu())
            addMenuTexts(*submenu, texts);
    }
}

// Every entry of every menu of the window, with the menu titles.
QStringList menuTexts(const MainWindow &window)
{
    QStringList texts;
    for (QAction *menuAction : window.menuBar()->actions()) {
        texts << menuAction->text();
        if (QMenu *menu = menuAction->menu())
            addMenuTexts(*menu, texts);
    }
    return texts;
}

Problem notConvexAt(int index)
{
    Problem p {ProblemCode::FieldNotConvex};
    p.index = index;
    return p;
}

} // namespace

class TranslationsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void translatesWindowAndMessages_data();
    void translatesWindowAndMessages();
    void englishHasPluralForms();
    void translationFilesAreComplete_data();
    void translationFilesAreComplete();

private:
    QStringList englishMenus_;
};

void TranslationsTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-translations-test"));
    MainWindow window;
    englishMenus_ = menuTexts(window);
    QVERIFY(englishMenus_.size() >= 10);
}

void TranslationsTest::translatesWindowAndMessages_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("fileMenu");
    QTest::addColumn<QString>("notConvex");
    QTest::addColumn<QString>("corners");
    QTest::newRow("Bulgarian") << "bg" << "&Файл"
                               << "Нивата не е изпъкнала: при ъгъл 4 границата завива в обратна посока. "
                                  "Тя се планира на изпъкнали клетки, свързани с преходи."
                               << "6 ъгъла";
    QTest::newRow("Traditional Chinese") << "zh_TW" << "檔案(&F)"
                                         << "田區不是凸多邊形：邊界在節點 4 處朝反方向轉折。將分成多個凸區塊規劃，並以區塊間移動相連。"
                                         << "6 個節點";
}

void TranslationsTest::translatesWindowAndMessages()
{
    QFETCH(QString, language);
    QFETCH(QString, fileMenu);
    QFETCH(QString, notConvex);
    QFETCH(QString, corners);
    QTranslator translator;
    QVERIFY2(translator.load(qmFile(language)), qPrintable(qmFile(language)));
    QVERIFY(QCoreApplication::installTranslator(&translator));

    MainWindow window;
    const QStringList menus = menuTexts(window);
    QCOMPARE(menus.first(), fileMenu);
    // Every menu entry is translated: none is left in English.
    QCOMPARE(menus.size(), englishMenus_.size());
    // A file format's name alone (File ▸ Export ▸ GeoJSON…) may read the same.
    const QStringList formatNames {QStringLiteral("GeoJSON"), QStringLiteral("KML"), QStringLiteral("ISOXML"),
                                   QStringLiteral("CSV"), QStringLiteral("PDF")};
    for (qsizetype i = 0; i < menus.size(); ++i) {
        QString bare = englishMenus_[i];
        bare.remove(QLatin1Char('&')).remove(QChar(0x2026));
        if (formatNames.contains(bare))
            continue;
        QVERIFY2(menus[i] != englishMenus_[i], qPrintable(englishMenus_[i]));
    }

    QCOMPARE(ProblemText::message(notConvexAt(3)), notConvex);
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 6), corners);
    QVERIFY(FieldPainter::tr("guiding edge (corner 1 → 2)") != QStringLiteral("guiding edge (corner 1 → 2)"));
    QVERIFY(ProjectDocument::tr("Untitled") != QStringLiteral("Untitled"));
    // The plan's figures and the path's legend.
    QVERIFY(StatisticsPanel::tr("Net working path") != QStringLiteral("Net working path"));
    QVERIFY(StatisticsPanel::tr("Turning time (with gear shifts)") != QStringLiteral("Turning time (with gear shifts)"));
    QVERIFY(FieldPainter::tr("working path") != QStringLiteral("working path"));
    QVERIFY(QCoreApplication::removeTranslator(&translator));
}

void TranslationsTest::englishHasPluralForms()
{
    QTranslator translator;
    QVERIFY(translator.load(qmFile(QStringLiteral("en"))));
    QVERIFY(QCoreApplication::installTranslator(&translator));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 1), QStringLiteral("1 corner"));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 6), QStringLiteral("6 corners"));
    QCOMPARE(StatisticsPanel::tr("%1 (%n place(s))", nullptr, 1).arg(QStringLiteral("Corner tips")),
             QStringLiteral("Corner tips (1 place)"));
    QCOMPARE(StatisticsPanel::tr("%1 (%n place(s))", nullptr, 34).arg(QStringLiteral("Corner slivers")),
             QStringLiteral("Corner slivers (34 places)"));
    QVERIFY(QCoreApplication::removeTranslator(&translator));
}

void TranslationsTest::translationFilesAreComplete_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<bool>("everyMessage"); // English needs only its plural forms
    QTest::newRow("Bulgarian") << "bg" << true;
    QTest::newRow("Traditional Chinese") << "zh_TW" << true;
    QTest::newRow("English") << "en" << false;
}

void TranslationsTest::translationFilesAreComplete()
{
    QFETCH(QString, language);
    QFETCH(bool, everyMessage);
    QFile file(QStringLiteral(FURROW_TS_DIR "/furrow_%1.ts").arg(language));
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(file.fileName()));
    QXmlStreamReader xml(&file);
    QString context;
    QString source;
    bool numerus = false;
    int messages = 0;
    QStringList unfinished;
    QStringList obsolete;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (xml.name() == QLatin1String("message")) {
            ++messages;
            numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation")) {
            const QStringView type = xml.attributes().value(QLatin1String("type"));
            const QString where = context + QLatin1String(": ") + source;
            if (type == QLatin1String("obsolete") || type == QLatin1String("vanished"))
                obsolete << where;
            else if (type == QLatin1String("unfinished") && (everyMessage || numerus))
                unfinished << where;
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(messages > 100);
    QVERIFY2(unfinished.isEmpty(), qPrintable(QStringLiteral("%1 unfinished, e.g. %2")
                                                  .arg(unfinished.size()).arg(unfinished.mid(0, 5).join(QLatin1String(" | ")))));
    QVERIFY2(obsolete.isEmpty(), qPrintable(QStringLiteral("%1 obsolete, e.g. %2")
                                                .arg(obsolete.size()).arg(obsolete.mid(0, 5).join(QLatin1String(" | ")))));
}

QTEST_MAIN(TranslationsTest)
#include "translations_test.moc"
