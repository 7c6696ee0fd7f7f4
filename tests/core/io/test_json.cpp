// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json.h"

#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <locale>
#include <random>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

// A global C++ locale with a decimal comma: the writer must not follow it.
struct CommaDecimal : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
};

} // namespace

class TestJson : public QObject {
    Q_OBJECT

private slots:
    void valuesAndPositions();
    void stringsAndEscapes_data();
    void stringsAndEscapes();
    void syntaxErrors_data();
    void syntaxErrors();
    void numbersAreStrict_data();
    void numbersAreStrict();
    void deepNestingIsRefusedWithoutRecursingFurther();
    void valueCountIsLimited();
    void writerIsPrettyAndExact();
    void writerRoundTripsRandomDoubles();
    void writerIgnoresTheGlobalLocale();
    void writerEscapesAndRepairsText();
    void pointersEscapeKeys();
    void bytesTheLibraryWouldStopAtAreRefused_data();
    void bytesTheLibraryWouldStopAtAreRefused();
    void numbersKeepTheTextTheyWereWrittenIn();
};

void TestJson::valuesAndPositions()
{
    // "é" is two bytes but one column.
    const std::string text = "{\n  \"é\": [1, true,\n\tnull, \"x\"],\n  \"b\": {\"c\": -2.5e3}\n}";
    const auto parsed = json::parse(text);
    QVERIFY(parsed.ok());
    const json::Value &root = parsed.value();
    QVERIFY(root.isObject());
    QCOMPARE(root.members().size(), std::size_t(2));
    const json::Member &first = root.members()[0];
    QCOMPARE(first.key, std::string("é"));
    QCOMPARE(first.keyPosition.line, 2);
    QCOMPARE(first.keyPosition.column, 3);
    const auto &items = first.value.items();
    QCOMPARE(first.value.position().line, 2);
    QCOMPARE(first.value.position().column, 8);
    QCOMPARE(items.size(), std::size_t(4));
    QCOMPARE(items[0].number(), 1.0);
    QCOMPARE(items[1].boolean(), true);
    QVERIFY(items[2].isNull());
    QCOMPARE(items[2].position().line, 3);
    QCOMPARE(items[2].position().column, 2); // after a tab
    QCOMPARE(items[3].string(), std::string("x"));
    const json::Value *c = root.find("b")->find("c");
    QVERIFY(c);
    QCOMPARE(c->number(), -2500.0);
    QCOMPARE(c->numberText(), std::string("-2.5e3"));
    QCOMPARE(c->position().line, 4);
    QCOMPARE(c->position().column, 14);
    QVERIFY(!root.find("missing"));

    // A byte order mark is skipped and does not count as a column.
    const auto withMark = json::parse("\xEF\xBB\xBF  [7]");
    QVERIFY(withMark.ok());
    QCOMPARE(withMark.value().position().column, 3);
}

void TestJson::stringsAndEscapes_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QByteArray>("expected");
    QTest::newRow("simple escapes") << QByteArray(R"("a\"b\\c\/d\b\f\n\r\t")") << QByteArray("a\"b\\c/d\b\f\n\r\t");
    QTest::newRow("BMP escape") << QByteArray(R"("\u00e9\u20AC")") << QByteArray("é€");
    QTest::newRow("surrogate pair") << QByteArray(R"("\ud83d\ude9c")") << QByteArray("🚜");
    QTest::newRow("raw UTF-8") << QByteArray("\"Пловдив 🚜\"") << QByteArray("Пловдив 🚜");
    QTest::newRow("empty") << QByteArray("\"\"") << QByteArray("");
}

void TestJson::stringsAndEscapes()
{
    QFETCH(QByteArray, json);
    QFETCH(QByteArray, expected);
    const auto parsed = json::parse(json.toStdString());
    QVERIFY(parsed.ok());
    QCOMPARE(QByteArray::fromStdString(parsed.value().string()), expected);
    // Written and read again it is the same text.
    const auto again = json::parse(json::write(parsed.value()));
    QVERIFY(again.ok());
    QCOMPARE(QByteArray::fromStdString(again.value().string()), expected);
}

void TestJson::syntaxErrors_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("detail"); // a part of what the detail says

    using C = ProblemCode;
    QTest::newRow("empty text") << QByteArray("") << C::JsonSyntax << 1 << 1 << "" << "expected a value";
    QTest::newRow("missing comma") << QByteArray("{\"a\": 1\n \"b\": 2}") << C::JsonSyntax << 2 << 2 << ""
                                   << "expected ',' or '}' after a value in an object, found '\"'";
    QTest::newRow("missing colon") << QByteArray("{\"a\" 1}") << C::JsonSyntax << 1 << 6 << "/a" << "expected ':'";
    QTest::newRow("trailing comma in array") << QByteArray("[1, 2,]") << C::JsonSyntax << 1 << 7 << ""
                                             << "no trailing comma";
    QTest::newRow("trailing comma in object") << QByteArray("{\"a\": {\"b\": 1,}}") << C::JsonSyntax << 1 << 15 << "/a"
                                              << "no trailing comma";
    QTest::newRow("single quotes") << QByteArray("{'a': 1}") << C::JsonSyntax << 1 << 2 << "" << "found '''";
    QTest::newRow("unclosed string") << QByteArray("[\"abc") << C::JsonSyntax << 1 << 6 << "/0"
                                     << "close the string that starts at line 1, column 2";
    QTest::newRow("raw newline in string") << QByteArray("[\"a\nb\"]") << C::JsonSyntax << 1 << 4 << "/0"
                                           << "control character";
    QTest::newRow("bad escape") << QByteArray("[\"a\\x\"]") << C::JsonSyntax << 1 << 5 << "/0" << "an escape";
    QTest::newRow("short unicode escape") << QByteArray("[\"\\u12G4\"]") << C::JsonSyntax << 1 << 7 << "/0"
                                          << "four hexadecimal digits";
    QTest::newRow("lone low surrogate") << QByteArray("[\"\\udc00\"]") << C::JsonSyntax << 1 << 3 << "/0"
                                        << "high surrogate";
    QTest::newRow("lone high surrogate") << QByteArray("[\"\\ud800x\"]") << C::JsonSyntax << 1 << 9 << "/0"
                                         << "low surrogate";
    QTest::newRow("broken UTF-8") << QByteArray("{\"name\": \"a\xC3(\"}") << C::JsonSyntax << 1 << 12 << "/name"
                                  << "not UTF-8";
    QTest::newRow("overlong UTF-8") << QByteArray("[\"\xC0\xAF\"]") << C::JsonSyntax << 1 << 3 << "/0" << "not UTF-8";
    QTest::newRow("encoded surrogate") << QByteArray("[\"\xED\xA0\x80\"]") << C::JsonSyntax << 1 << 3 << "/0"
                                       << "not UTF-8";
    QTest::newRow("binary") << QByteArray("\x00\x01\x02", 3) << C::JsonSyntax << 1 << 1 << "" << "control character";
    QTest::newRow("two values") << QByteArray("{} {}") << C::JsonSyntax << 1 << 4 << "" << "the end of the file";
    QTest::newRow("bare word") << QByteArray("[True]") << C::JsonSyntax << 1 << 2 << "/0" << "found 'T'";
    QTest::newRow("broken literal") << QByteArray("[nul]") << C::JsonSyntax << 1 << 2 << "/0" << "expected null";
    QTest::newRow("NaN") << QByteArray("{\"x\": NaN}") << C::JsonSyntax << 1 << 7 << "/x" << "found 'N'";
    QTest::newRow("unclosed array") << QByteArray("{\"a\": [1, 2") << C::JsonSyntax << 1 << 12 << "/a"
                                    << "found the end of the file";
    QTest::newRow("key not a string") << QByteArray("{1: 2}") << C::JsonSyntax << 1 << 2 << "" << "to start a key";
    QTest::newRow("duplicate key") << QByteArray("{\"m\": {\"a\": 1, \"a\": 2}}") << C::JsonDuplicateKey << 1 << 16
                                   << "/m/a" << "";
    QTest::newRow("number too large") << QByteArray("{\"r\": [1e400]}") << C::JsonNumberOutOfRange << 1 << 8 << "/r/0"
                                      << "1e400";
    QTest::newRow("number too small") << QByteArray("[-1e-400]") << C::JsonNumberOutOfRange << 1 << 2 << "/0" << "-1e-400";
}

void TestJson::syntaxErrors()
{
    QFETCH(QByteArray, json);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, path);
    QFETCH(QString, detail);
    const auto parsed = json::parse(std::string_view(json.constData(), std::size_t(json.size())));
    QVERIFY(!parsed.ok());
    const Problem &p = parsed.error();
    QCOMPARE(p.code, code);
    QCOMPARE(p.line, line);
    QCOMPARE(p.column, column);
    QCOMPARE(QString::fromStdString(p.jsonPath), path);
    QVERIFY2(QString::fromStdString(p.detail).contains(detail), p.detail.c_str());
    QVERIFY(p.isError());
}

void TestJson::numbersAreStrict_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("valid");
    QTest::addColumn<double>("value");
    QTest::newRow("integer") << "42" << true << 42.0;
    QTest::newRow("negative zero") << "-0" << true << -0.0;
    QTest::newRow("fraction") << "0.125" << true << 0.125;
    QTest::newRow("exponent") << "1E-3" << true << 0.001;
    QTest::newRow("signed exponent") << "2.5e+2" << true << 250.0;
    QTest::newRow("leading zero") << "01" << false << 0.0;
    QTest::newRow("leading plus") << "+1" << false << 0.0;
    QTest::newRow("no integer part") << ".5" << false << 0.0;
    QTest::newRow("no fraction digits") << "1." << false << 0.0;
    QTest::newRow("no exponent digits") << "1e" << false << 0.0;
    QTest::newRow("hexadecimal") << "0x10" << false << 0.0;
    QTest::newRow("infinity") << "inf" << false << 0.0;
    QTest::newRow("decimal comma") << "1,5" << false << 0.0;
    QTest::newRow("space inside") << "1 " << false << 0.0;
    QTest::newRow("out of range") << "1e309" << false << 0.0;
}

void TestJson::numbersAreStrict()
{
    QFETCH(QString, text);
    QFETCH(bool, valid);
    QFETCH(double, value);
    const std::optional<double> parsed = json::parseNumber(text.toStdString());
    QCOMPARE(parsed.has_value(), valid);
    if (valid) {
        QCOMPARE(*parsed, value);
        QCOMPARE(std::signbit(*parsed), std::signbit(value));
    }
}

void TestJson::deepNestingIsRefusedWithoutRecursingFurther()
{
    // Far deeper than the limit: must stop at the limit, not overflow the stack.
    const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
    const auto parsed = json::parse(deep);
    QVERIFY(!parsed.ok());
    QCOMPARE(parsed.error().code, ProblemCode::JsonTooDeep);
    QCOMPARE(parsed.error().column, json::Limits {}.maximumDepth + 1);
    QCOMPARE(parsed.error().values, std::vector<double> {double(json::Limits {}.maximumDepth)});

    // At the limit it is fine.
    const int depth = json::Limits {}.maximumDepth;
    const auto atLimit = json::parse(std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'));
    QVERIFY(atLimit.ok());
    const auto objects = json::parse(std::string(200'000, '{'));
    QVERIFY(!objects.ok());
    QCOMPARE(objects.error().code, ProblemCode::JsonSyntax); // "{{": a key was expected first
}

void TestJson::valueCountIsLimited()
{
    json::Limits limits;
    limits.maximumValues = 1000;
    std::string many = "[";
    for (int i = 0; i < 1000; ++i)
        many += i ? ",0" : "0";
    many += "]";
    const auto refused = json::parse(many, limits); // 1001 values with the array itself
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().code, ProblemCode::JsonTooManyValues);
    QCOMPARE(refused.error().jsonPath, std::string("/999"));
    limits.maximumValues = 1001;
    QVERIFY(json::parse(many, limits).ok());
}

void TestJson::writerIsPrettyAndExact()
{
    json::Value root = json::Value::object();
    root.insert("name", json::Value("field"));
    json::Value boundary = json::Value::array();
    for (const auto &[x, y] : {std::pair {0.1, 2.0}, std::pair {-3.5, 1e-7}}) {
        json::Value corner = json::Value::array();
        corner.append(json::Value(x));
        corner.append(json::Value(y));
        boundary.append(std::move(corner));
    }
    root.insert("boundary", std::move(boundary));
    root.insert("empty", json::Value::array());
    root.insert("none", json::Value::object());
    root.insert("flag", json::Value(false));
    root.insert("nothing", json::Value());
    root.insert("not a number", json::Value(std::nan("")));
    const std::string expected = "{\n"
                                 "  \"name\": \"field\",\n"
                                 "  \"boundary\": [\n"
                                 "    [0.1, 2],\n"
                                 "    [-3.5, 1e-07]\n"
                                 "  ],\n"
                                 "  \"empty\": [],\n"
                                 "  \"none\": {},\n"
                                 "  \"flag\": false,\n"
                                 "  \"nothing\": null,\n"
                                 "  \"not a number\": null\n"
                                 "}\n";
    QCOMPARE(QString::fromStdString(json::write(root)), QString::fromStdString(expected));
}

void TestJson::writerRoundTripsRandomDoubles()
{
    std::mt19937_64 random(20240601);
    for (int i = 0; i < 100'000; ++i) {
        // Any finite bit pattern: subnormals, huge and tiny exponents, negative zero.
        double value = std::bit_cast<double>(random());
        if (!std::isfinite(value))
            continue;
        const std::string text = json::formatNumber(value);
        const std::optional<double> back = json::parseNumber(text);
        QVERIFY2(back.has_value(), text.c_str());
        QCOMPARE(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(value));
    }
    QCOMPARE(json::formatNumber(0.1), std::string("0.1"));
    QCOMPARE(json::formatNumber(1.0 / 3.0), std::string("0.3333333333333333"));
    QCOMPARE(json::formatNumber(175.0), std::string("175"));
}

void TestJson::writerIgnoresTheGlobalLocale()
{
    const std::locale previous = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
    json::Value value = json::Value::array();
    value.append(json::Value(1234.5));
    const std::string written = json::write(value);
    std::locale::global(previous);
    QCOMPARE(written, std::string("[1234.5]\n"));
}

void TestJson::writerEscapesAndRepairsText()
{
    const std::string text = std::string("quote\" back\\ tab\t nul") + '\0' + "\x01 é \xFF end";
    const std::string written = json::write(json::Value(text));
    QCOMPARE(written, std::string("\"quote\\\" back\\\\ tab\\t nul\\u0000\\u0001 é \xEF\xBF\xBD end\"\n"));
    const auto back = json::parse(written);
    QVERIFY(back.ok());
    QCOMPARE(back.value().string(), std::string("quote\" back\\ tab\t nul") + '\0' + "\x01 é \xEF\xBF\xBD end");
}

void TestJson::pointersEscapeKeys()
{
    QCOMPARE(json::pointer("/machine", "a/b~c"), std::string("/machine/a~1b~0c"));
    QCOMPARE(json::pointer("/field/boundary", std::size_t(3)), std::string("/field/boundary/3"));
    QCOMPARE(json::printable("ab\x01\xFF" "cdef", 4), std::string("ab\xEF\xBF\xBD\xEF\xBF\xBD\xE2\x80\xA6"));
}

void TestJson::bytesTheLibraryWouldStopAtAreRefused_data()
{
    // nlohmann/json ends a text at a NUL byte, skips a byte order mark at the start and reads
    // "01" as two numbers; RFC 8259 allows none of these.
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("detail");
    QTest::newRow("NUL after the value") << QByteArray("[1]\0[2]", 7) << 4 << ""
                                         << "expected the end of the file after the value, found a control character";
    QTest::newRow("NUL between items") << QByteArray("[1\0]", 4) << 3 << "" << "',' or ']' after an array item";
    QTest::newRow("NUL in a string") << QByteArray("[\"a\0b\"]", 7) << 4 << "/0" << "found a control character";
    QTest::newRow("NUL in a key") << QByteArray("{\"a\0\": 1}", 9) << 4 << "" << "found a control character";
    QTest::newRow("two byte order marks") << QByteArray("\xEF\xBB\xBF\xEF\xBB\xBF[]") << 1 << ""
                                          << "expected a value (an object, array, string, number, true, false or null), "
                                             "found a non-ASCII character";
    QTest::newRow("leading zero in an array") << QByteArray("[1, 01]") << 6 << "/1" << "a number without leading zeros";
    QTest::newRow("leading zero at the top") << QByteArray("-00") << 3 << "" << "a number without leading zeros";
}

void TestJson::bytesTheLibraryWouldStopAtAreRefused()
{
    QFETCH(QByteArray, json);
    QFETCH(int, column);
    QFETCH(QString, path);
    QFETCH(QString, detail);
    const auto parsed = json::parse(std::string_view(json.constData(), std::size_t(json.size())));
    QVERIFY(!parsed.ok());
    QCOMPARE(parsed.error().code, ProblemCode::JsonSyntax);
    QCOMPARE(parsed.error().line, 1);
    QCOMPARE(parsed.error().column, column);
    QCOMPARE(QString::fromStdString(parsed.error().jsonPath), path);
    QVERIFY2(QString::fromStdString(parsed.error().detail).contains(detail), parsed.error().detail.c_str());
}

void TestJson::numbersKeepTheTextTheyWereWrittenIn()
{
    // The library hands integers over as int64/uint64 without their text; the file's own
    // text must survive, "-0" and integers beyond 64 bits included.
    const std::string text = "[-0, 175, 18446744073709551616, -9223372036854775809, 1.50, 2E+1, 4.9e-324]";
    const auto parsed = json::parse(text);
    QVERIFY(parsed.ok());
    const auto &items = parsed.value().items();
    const std::vector<std::string> written {"-0", "175", "18446744073709551616", "-9223372036854775809", "1.50", "2E+1",
                                            "4.9e-324"};
    QCOMPARE(items.size(), written.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        QCOMPARE(items[i].numberText(), written[i]);
    QVERIFY(std::signbit(items[0].number()));
    QCOMPARE(items[2].number(), 18446744073709551616.0);
    QCOMPARE(items[6].number(), std::numeric_limits<double>::denorm_min());
    QCOMPARE(items[5].position().column, 61);
    QCOMPARE(json::write(parsed.value()), text + "\n");
}

QTEST_GUILESS_MAIN(TestJson)
#include "test_json.moc"
