// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <system_error>
#include <unordered_set>

namespace furrow::json {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD"; // U+FFFD

bool isDigit(unsigned char c) { return c >= '0' && c <= '9'; }
bool isContinuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// Length of the well-formed UTF-8 sequence at text[i] (Unicode 15, table 3-7), 0 if broken.
std::size_t sequenceLength(std::string_view text, std::size_t i)
{
    const auto byte = [&](std::size_t k) -> int { return i + k < text.size() ? (unsigned char)text[i + k] : -1; };
    const int c = byte(0);
    auto inRange = [](int b, int low, int high) { return b >= low && b <= high; };
    if (c < 0)
        return 0;
    if (c < 0x80)
        return 1;
    if (inRange(c, 0xC2, 0xDF))
        return inRange(byte(1), 0x80, 0xBF) ? 2 : 0;
    if (inRange(c, 0xE0, 0xEF)) {
        const int low = c == 0xE0 ? 0xA0 : 0x80;
        const int high = c == 0xED ? 0x9F : 0xBF; // ED A0.. would encode a surrogate
        return inRange(byte(1), low, high) && inRange(byte(2), 0x80, 0xBF) ? 3 : 0;
    }
    if (inRange(c, 0xF0, 0xF4)) {
        const int low = c == 0xF0 ? 0x90 : 0x80;
        const int high = c == 0xF4 ? 0x8F : 0xBF; // beyond U+10FFFF
        return inRange(byte(1), low, high) && inRange(byte(2), 0x80, 0xBF) && inRange(byte(3), 0x80, 0xBF) ? 4 : 0;
    }
    return 0;
}

void appendUtf8(std::string &out, char32_t c)
{
    if (c < 0x80) {
        out += char(c);
    } else if (c < 0x800) {
        out += char(0xC0 | (c >> 6));
        out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += char(0xE0 | (c >> 12));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    } else {
        out += char(0xF0 | (c >> 18));
        out += char(0x80 | ((c >> 12) & 0x3F));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    }
}

// Length of `text`'s longest prefix that is a JSON number (RFC 8259, section 6), or 0 when
// a number starts but breaks off: then `failure` says what was expected and `failedAt` where.
std::size_t scanNumber(std::string_view text, const char **failure, std::size_t *failedAt)
{
    std::size_t i = 0;
    const auto at = [&](std::size_t k) -> unsigned char { return k < text.size() ? text[k] : '\0'; };
    const auto broken = [&](const char *what) {
        *failure = what;
        *failedAt = i;
        return std::size_t(0);
    };
    if (at(i) == '-')
        ++i;
    if (at(i) == '0') {
        ++i;
        if (isDigit(at(i)))
            return broken("a number without leading zeros");
    } else if (isDigit(at(i))) {
        while (isDigit(at(i)))
            ++i;
    } else {
        return broken("a digit after '-'");
    }
    if (at(i) == '.') {
        ++i;
        if (!isDigit(at(i)))
            return broken("a digit after the decimal point");
        while (isDigit(at(i)))
            ++i;
    }
    if (at(i) == 'e' || at(i) == 'E') {
        ++i;
        if (at(i) == '+' || at(i) == '-')
            ++i;
        if (!isDigit(at(i)))
            return broken("a digit in the exponent");
        while (isDigit(at(i)))
            ++i;
    }
    return i;
}

class Parser {
public:
    Parser(std::string_view text, const Limits &limits) : text_(text), limits_(limits) {}

    Expected<Value, Problem> run()
    {
        if (text_.substr(0, kByteOrderMark.size()) == kByteOrderMark)
            pos_ = kByteOrderMark.size();
        Value root;
        skipWhitespace();
        if (parseValue(root)) {
            skipWhitespace();
            if (!atEnd())
                expected("the end of the file after the value");
        }
        if (error_)
            return *error_;
        return root;
    }

private:
    bool atEnd() const { return pos_ >= text_.size(); }
    unsigned char peek() const { return atEnd() ? '\0' : (unsigned char)text_[pos_]; }
    Position here() const { return {line_, column_}; }

    void advance()
    {
        const unsigned char c = text_[pos_++];
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if (!isContinuation(c)) {
            ++column_;
        }
    }

    void skipWhitespace()
    {
        while (!atEnd()) {
            const unsigned char c = peek();
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
                return;
            advance();
        }
    }

    std::string currentPath() const
    {
        std::string path;
        for (const std::string &segment : path_)
            path += '/' + segment;
        return path;
    }

    bool fail(ProblemCode code, std::string detail, Position at, std::vector<double> values = {}, std::string subject = {})
    {
        Problem p {code};
        p.detail = std::move(detail);
        p.values = std::move(values);
        p.subject = std::move(subject);
        p.line = at.line;
        p.column = at.column;
        p.jsonPath = currentPath();
        error_ = std::move(p);
        return false;
    }

    std::string found() const
    {
        if (atEnd())
            return "the end of the file";
        const unsigned char c = peek();
        if (c < 0x20 || c == 0x7F)
            return "a control character";
        if (c >= 0x80)
            return sequenceLength(text_, pos_) ? "a non-ASCII character" : "bytes that are not UTF-8 text";
        return std::string("'") + char(c) + "'";
    }

    bool expected(const std::string &what) { return fail(ProblemCode::JsonSyntax, "expected " + what + ", found " + found(), here()); }

    bool parseValue(Value &out)
    {
        if (++values_ > limits_.maximumValues)
            return fail(ProblemCode::JsonTooManyValues, {}, here(), {double(limits_.maximumValues)});
        const Position start = here();
        bool ok = false;
        switch (peek()) {
        case '{': ok = parseObject(out); break;
        case '[': ok = parseArray(out); break;
        case '"': {
            std::string text;
            ok = parseString(text);
            out = Value(std::move(text));
            break;
        }
        case 't': ok = parseLiteral("true", Value(true), out); break;
        case 'f': ok = parseLiteral("false", Value(false), out); break;
        case 'n': ok = parseLiteral("null", Value(), out); break;
        case '+':
        case '.':
            return expected("a number starting with a digit or '-'");
        default:
            if (peek() == '-' || isDigit(peek()))
                ok = parseNumberValue(out);
            else
                return expected("a value (an object, array, string, number, true, false or null)");
        }
        out.setPosition(start);
        return ok;
    }

    bool parseLiteral(std::string_view word, Value value, Value &out)
    {
        if (text_.substr(pos_, word.size()) != word)
            return expected(std::string(word));
        for (std::size_t i = 0; i < word.size(); ++i)
            advance();
        out = std::move(value);
        return true;
    }

    bool parseNumberValue(Value &out)
    {
        const Position start = here();
        const char *failure = nullptr;
        std::size_t failedAt = 0;
        const std::size_t length = scanNumber(text_.substr(pos_), &failure, &failedAt);
        if (length == 0) {
            for (std::size_t i = 0; i < failedAt; ++i)
                advance();
            return expected(failure);
        }
        const std::string_view text = text_.substr(pos_, length);
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || ptr != text.data() + text.size())
            return fail(ProblemCode::JsonNumberOutOfRange, printable(text), start);
        for (std::size_t i = 0; i < length; ++i)
            advance();
        out = Value::numberWithText(value, std::string(text));
        return true;
    }

    bool parseString(std::string &out)
    {
        const Position start = here();
        advance(); // opening quote
        while (true) {
            if (atEnd())
                return fail(ProblemCode::JsonSyntax,
                            "expected '\"' to close the string that starts at line " + std::to_string(start.line)
                                + ", column " + std::to_string(start.column) + ", found the end of the file",
                            here());
            const unsigned char c = peek();
            if (c == '"') {
                advance();
                return true;
            }
            if (c < 0x20)
                return fail(ProblemCode::JsonSyntax,
                            "expected '\"' or more text in the string, found a control character "
                            "(a line break or tab in a string must be written \\n or \\t)",
                            here());
            if (c == '\\') {
                if (!parseEscape(out))
                    return false;
                continue;
            }
            if (c >= 0x80) {
                const std::size_t n = sequenceLength(text_, pos_);
                if (n == 0)
                    return fail(ProblemCode::JsonSyntax, "expected UTF-8 text in the string, found bytes that are not UTF-8",
                                here());
                out.append(text_.substr(pos_, n));
                for (std::size_t i = 0; i < n; ++i)
                    advance();
                continue;
            }
            out += char(c);
            advance();
        }
    }

    bool parseHex4(char32_t &value)
    {
        value = 0;
        for (int i = 0; i < 4; ++i) {
            const unsigned char c = peek();
            int digit = -1;
            if (isDigit(c))
                digit = c - '0';
            else if (c >= 'a' && c <= 'f')
                digit = c - 'a' + 10;
            else if (c >= 'A' && c <= 'F')
                digit = c - 'A' + 10;
            if (digit < 0)
                return expected("four hexadecimal digits after \\u");
            value = value * 16 + char32_t(digit);
            advance();
        }
        return true;
    }

    bool parseEscape(std::string &out)
    {
        const Position start = here();
        advance(); // backslash
        const unsigned char c = peek();
        const char *simple = nullptr;
        switch (c) {
        case '"': simple = "\""; break;
        case '\\': simple = "\\"; break;
        case '/': simple = "/"; break;
        case 'b': simple = "\b"; break;
        case 'f': simple = "\f"; break;
        case 'n': simple = "\n"; break;
        case 'r': simple = "\r"; break;
        case 't': simple = "\t"; break;
        case 'u': break;
        default:
            return expected("an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\uXXXX) after the backslash");
        }
        advance();
        if (simple) {
            out += simple;
            return true;
        }
        char32_t unit = 0;
        if (!parseHex4(unit))
            return false;
        if (unit >= 0xDC00 && unit <= 0xDFFF)
            return fail(ProblemCode::JsonSyntax, "expected a high surrogate (\\uD800 to \\uDBFF) before a low surrogate", start);
        if (unit >= 0xD800 && unit <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u")
                return expected("a low surrogate (\\uDC00 to \\uDFFF) after the high surrogate");
            advance();
            advance();
            char32_t low = 0;
            if (!parseHex4(low))
                return false;
            if (low < 0xDC00 || low > 0xDFFF)
                return fail(ProblemCode::JsonSyntax, "expected a low surrogate (\\uDC00 to \\uDFFF) after the high surrogate",
                            start);
            unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
        }
        appendUtf8(out, unit);
        return true;
    }

    bool enter()
    {
        if (++depth_ > limits_.maximumDepth)
            return fail(ProblemCode::JsonTooDeep, {}, here(), {double(limits_.maximumDepth)});
        return true;
    }

    bool parseArray(Value &out)
    {
        if (!enter())
            return false;
        advance(); // [
        out = Value::array();
        skipWhitespace();
        if (peek() == ']') {
            advance();
            --depth_;
            return true;
        }
        for (std::size_t index = 0;; ++index) {
            path_.push_back(std::to_string(index));
            Value item;
            if (!parseValue(item))
                return false;
            out.append(std::move(item));
            path_.pop_back();
            skipWhitespace();
            if (peek() == ',') {
                advance();
                skipWhitespace();
                if (peek() == ']')
                    return expected("another value after ',' (JSON allows no trailing comma)");
                continue;
            }
            if (peek() == ']') {
                advance();
                --depth_;
                return true;
            }
            return expected("',' or ']' after an array item");
        }
    }

    bool parseObject(Value &out)
    {
        if (!enter())
            return false;
        advance(); // {
        out = Value::object();
        std::unordered_set<std::string> keys;
        skipWhitespace();
        if (peek() == '}') {
            advance();
            --depth_;
            return true;
        }
        while (true) {
            if (peek() != '"')
                return expected(keys.empty() ? "'\"' to start a key or '}'" : "'\"' to start a key");
            const Position keyPosition = here();
            std::string key;
            if (!parseString(key))
                return false;
            path_.push_back(pointer(std::string(), key).substr(1));
            if (!keys.insert(key).second)
                return fail(ProblemCode::JsonDuplicateKey, {}, keyPosition, {}, key);
            skipWhitespace();
            if (peek() != ':')
                return expected("':' after the key");
            advance();
            skipWhitespace();
            Value value;
            if (!parseValue(value))
                return false;
            out.insert(std::move(key), std::move(value), keyPosition);
            path_.pop_back();
            skipWhitespace();
            if (peek() == ',') {
                advance();
                skipWhitespace();
                if (peek() == '}')
                    return expected("another key after ',' (JSON allows no trailing comma)");
                continue;
            }
            if (peek() == '}') {
                advance();
                --depth_;
                return true;
            }
            return expected("',' or '}' after a value in an object");
        }
    }

    std::string_view text_;
    Limits limits_;
    std::size_t pos_ {0};
    int line_ {1};
    int column_ {1};
    int depth_ {0};
    std::size_t values_ {0};
    std::vector<std::string> path_;
    std::optional<Problem> error_;
};

void appendEscaped(std::string &out, std::string_view text)
{
    out += '"';
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = text[i];
        if (c >= 0x80) {
            const std::size_t n = sequenceLength(text, i);
            if (n == 0) {
                out += kReplacementCharacter; // broken UTF-8 would make the file unreadable
                ++i;
            } else {
                out.append(text.substr(i, n));
                i += n;
            }
            continue;
        }
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20) {
                static const char *hex = "0123456789abcdef";
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 0xF];
            } else {
                out += char(c);
            }
        }
        ++i;
    }
    out += '"';
}

bool isContainer(const Value &value) { return value.isArray() || value.isObject(); }

void writeValue(std::string &out, const Value &value, int indent)
{
    const std::string inner(std::size_t(indent + 2), ' ');
    switch (value.type()) {
    case Type::Null: out += "null"; return;
    case Type::Boolean: out += value.boolean() ? "true" : "false"; return;
    case Type::Number:
        if (!std::isfinite(value.number()))
            out += "null";
        else if (!value.numberText().empty())
            out += value.numberText();
        else
            out += formatNumber(value.number());
        return;
    case Type::String: appendEscaped(out, value.string()); return;
    case Type::Array: {
        const auto &items = value.items();
        if (items.empty()) {
            out += "[]";
            return;
        }
        bool flat = true;
        for (const Value &item : items)
            flat = flat && !isContainer(item);
        out += flat ? "[" : "[\n";
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (!flat)
                out += inner;
            writeValue(out, items[i], indent + 2);
            if (i + 1 < items.size())
                out += flat ? ", " : ",\n";
        }
        if (!flat)
            out += '\n' + std::string(std::size_t(indent), ' ');
        out += ']';
        return;
    }
    case Type::Object: {
        const auto &members = value.members();
        if (members.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        for (std::size_t i = 0; i < members.size(); ++i) {
            out += inner;
            appendEscaped(out, members[i].key);
            out += ": ";
            writeValue(out, members[i].value, indent + 2);
            out += i + 1 < members.size() ? ",\n" : "\n";
        }
        out += std::string(std::size_t(indent), ' ') + '}';
        return;
    }
    }
}

} // namespace

Value Value::numberWithText(double value, std::string text)
{
    Value v;
    v.data_ = Number {value, std::move(text)};
    return v;
}

Value Value::array()
{
    Value v;
    v.data_ = std::vector<Value>();
    return v;
}

Value Value::object()
{
    Value v;
    v.data_ = std::vector<Member>();
    return v;
}

bool Value::boolean() const { return std::get<bool>(data_); }
double Value::number() const { return std::get<Number>(data_).value; }
const std::string &Value::numberText() const { return std::get<Number>(data_).text; }
const std::string &Value::string() const { return std::get<std::string>(data_); }
const std::vector<Value> &Value::items() const { return std::get<std::vector<Value>>(data_); }
const std::vector<Member> &Value::members() const { return std::get<std::vector<Member>>(data_); }

const Value *Value::find(std::string_view key) const
{
    if (!isObject())
        return nullptr;
    for (const Member &member : members())
        if (member.key == key)
            return &member.value;
    return nullptr;
}

Value &Value::append(Value value)
{
    auto &items = std::get<std::vector<Value>>(data_);
    items.push_back(std::move(value));
    return items.back();
}

Value &Value::insert(std::string key, Value value, Position keyPosition)
{
    auto &members = std::get<std::vector<Member>>(data_);
    members.push_back(Member {std::move(key), keyPosition, std::move(value)});
    return members.back().value;
}

Expected<Value, Problem> parse(std::string_view text, const Limits &limits) { return Parser(text, limits).run(); }

std::string write(const Value &value)
{
    std::string out;
    writeValue(out, value, 0);
    out += '\n';
    return out;
}

std::string formatNumber(double value)
{
    char buffer[64];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    assert(ec == std::errc());
    return std::string(buffer, ptr);
}

std::optional<double> parseNumber(std::string_view text)
{
    const char *failure = nullptr;
    std::size_t failedAt = 0;
    if (text.empty() || scanNumber(text, &failure, &failedAt) != text.size())
        return std::nullopt;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

std::string pointer(const std::string &parent, std::string_view key)
{
    std::string out = parent + '/';
    for (const char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string pointer(const std::string &parent, std::size_t index) { return parent + '/' + std::to_string(index); }

std::string printable(std::string_view text, std::size_t maximumCharacters)
{
    std::string out;
    std::size_t characters = 0;
    for (std::size_t i = 0; i < text.size();) {
        if (characters == maximumCharacters) {
            out += "\xE2\x80\xA6"; // …
            break;
        }
        const unsigned char c = text[i];
        const std::size_t n = sequenceLength(text, i);
        if (n == 0 || c < 0x20 || c == 0x7F) {
            out += kReplacementCharacter;
            i += std::max<std::size_t>(n, 1);
        } else {
            out.append(text.substr(i, n));
            i += n;
        }
        ++characters;
    }
    return out;
}

int characterCount(std::string_view text)
{
    int count = 0;
    for (const char c : text)
        if (!isContinuation((unsigned char)c))
            ++count;
    return count;
}

} // namespace furrow::json
