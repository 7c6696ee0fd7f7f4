// SPDX-License-Identifier: GPL-3.0-or-later
// Every character of the Bulgarian and Traditional Chinese translations is drawn with a
// real glyph in the window's font, through the font fallback Qt takes from fontconfig: no
// empty boxes (glyph 0, ".notdef"). On a machine without a CJK font (Debian: fonts-noto-cjk,
// which .ci/install-deps installs and the package recommends) the Chinese characters fail.
#include <QApplication>
#include <QFile>
#include <QFontDatabase>
#include <QGlyphRun>
#include <QSet>
#include <QTest>
#include <QTextLayout>
#include <QXmlStreamReader>

namespace {

const QString kTranslationsDir = QStringLiteral(FURROW_TRANSLATIONS_DIR);
// Beyond this many, the failure lists only the first missing characters.
constexpr int kMissingCharactersListed = 40;

// Every character (code point) of the translations in a .ts file, in the order first seen;
// the .ts files are what lrelease compiles into the .qm files the window loads.
QList<char32_t> translatedCharacters(const QString &path, QString *error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = file.errorString();
        return {};
    }
    QList<char32_t> characters;
    QSet<char32_t> seen;
    QXmlStreamReader xml(&file);
    int inTranslation = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()
            && (xml.name() == QLatin1String("translation") || xml.name() == QLatin1String("numerusform")))
            ++inTranslation;
        else if (xml.isEndElement()
                 && (xml.name() == QLatin1String("translation") || xml.name() == QLatin1String("numerusform")))
            --inTranslation;
        else if (xml.isCharacters() && inTranslation > 0)
            for (const char32_t c : xml.text().toString().toUcs4())
                if (!seen.contains(c)) {
                    seen.insert(c);
                    characters.append(c);
                }
    }
    if (xml.hasError())
        *error = xml.errorString();
    return characters;
}

// Whether the character is drawn: laid out in `font` the way a label lays out text (Qt
// picks a fallback family for a glyph the font lacks), every glyph is a real one.
bool isDrawn(char32_t character, const QFont &font, QString *family)
{
    QTextLayout layout(QString::fromUcs4(&character, 1), font);
    layout.beginLayout();
    layout.createLine();
    layout.endLayout();
    const QList<QGlyphRun> runs = layout.glyphRuns();
    if (runs.isEmpty())
        return false;
    for (const QGlyphRun &run : runs) {
        *family = run.rawFont().familyName();
        const QList<quint32> glyphs = run.glyphIndexes();
        if (glyphs.isEmpty() || glyphs.contains(0u))
            return false;
    }
    return true;
}

} // namespace

class TranslationFontsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void everyCharacterHasAGlyph_data();
    void everyCharacterHasAGlyph();
};

void TranslationFontsTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-translation-fonts"));
}

void TranslationFontsTest::everyCharacterHasAGlyph_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("fewestCharacters");
    QTest::addColumn<int>("scriptValue");
    // The counts say the files were read: the Cyrillic alphabet, hundreds of Han characters.
    QTest::newRow("Bulgarian") << "furrow_bg.ts" << 50 << int(QFontDatabase::Cyrillic);
    QTest::newRow("Traditional Chinese") << "furrow_zh_TW.ts" << 300 << int(QFontDatabase::TraditionalChinese);
}

void TranslationFontsTest::everyCharacterHasAGlyph()
{
    QFETCH(QString, file);
    QFETCH(int, fewestCharacters);
    QFETCH(int, scriptValue);
    const auto script = QFontDatabase::WritingSystem(scriptValue);
    QString error;
    const QList<char32_t> characters = translatedCharacters(kTranslationsDir + QLatin1Char('/') + file, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(characters.size() >= fewestCharacters, qPrintable(QString::number(characters.size())));

    const QFont font = QApplication::font(); // what the window's widgets draw with
    QStringList missing;
    QSet<QString> families;
    int checked = 0;
    for (const char32_t c : characters) {
        const QChar::Category category = QChar::category(c);
        // Spaces and format characters draw nothing; there is nothing to miss.
        if (QChar::isSpace(c) || category == QChar::Other_Control || category == QChar::Other_Format)
            continue;
        ++checked;
        QString family;
        if (isDrawn(c, font, &family))
            families.insert(family);
        else if (missing.size() < kMissingCharactersListed)
            missing << QStringLiteral("U+%1 %2").arg(uint(c), 4, 16, QLatin1Char('0')).arg(QString::fromUcs4(&c, 1));
    }
    QVERIFY(checked >= fewestCharacters);
    QVERIFY2(missing.isEmpty(),
             qPrintable(QStringLiteral("Empty boxes in %1: the font %2, nor any fallback (fonts with %3: %4), "
                                       "has a glyph for %5. Debian: install fonts-noto-cjk")
                            .arg(file, font.family(), QFontDatabase::writingSystemName(script),
                                 QFontDatabase::families(script).join(QStringLiteral(", ")),
                                 missing.join(QLatin1Char(' ')))));
    // And the fonts say they cover the language (fontconfig's language coverage).
    QVERIFY2(!QFontDatabase::families(script).isEmpty(), qPrintable(QFontDatabase::writingSystemName(script)));
    qInfo("%s: %d characters drawn with %s", qPrintable(file), checked, qPrintable(QStringList(families.values()).join(QStringLiteral(", "))));
}

QTEST_MAIN(TranslationFontsTest)
#include "translation_fonts_test.moc"
