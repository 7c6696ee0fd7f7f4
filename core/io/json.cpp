// SPDX-License-Identifier: GPL-3.0-or-later
// The reading is nlohmann/json's (its SAX parser); this file builds Furrow's values from its
// events and words its refusals in Furrow's terms. The writer is Furrow's own, because the
// files must look exactly as they do ("[175, 75]" on one line, shortest round-trip numbers).
#include "io/json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <system_error>
#include <unordered_set>

namespace furrow::json {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD"; // U+FFFD

bool isDigit(unsigned char c) { return c >= '0' && c <= '9'; }
bool isContinuation(unsigned char c) { return (c & 0xC0) == 0x80; }
bool isWhitespace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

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

// The double a JSON number's text means; false when it is beyond the range of a double
// (std::from_chars reports underflow too, which the library would round to zero).
bool toDouble(std::string_view text, double &value)
{
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size();
}

// Line and column of byte offsets asked for in increasing order. Columns count characters:
// UTF-8 continuation bytes do not move them.
class Cursor {
public:
    Cursor(std::string_view text, std::size_t offset) : text_(text), offset_(offset) {}

    Position at(std::size_t offset)
    {
        for (; offset_ < offset && offset_ < text_.size(); ++offset_) {
            const unsigned char c = text_[offset_];
            if (c == '\n') {
                ++line_;
                column_ = 1;
            } else if (!isContinuation(c)) {
                ++column_;
            }
        }
        return {line_, column_};
    }

private:
    std::string_view text_;
    std::size_t offset_;
    int line_ {1};
    int column_ {1};
};

// Hands the library the text byte by byte and counts what it has taken: the SAX interface
// gives events no position, but each event comes right after the library read its token.
class CountingIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char *;
    using reference = const char &;

    CountingIterator(const char *at, std::size_t *taken) : at_(at), taken_(taken) {}
    reference operator*() const { return *at_; }
    CountingIterator &operator++()
    {
        ++at_;
        ++*taken_;
        return *this;
    }
    CountingIterator operator++(int)
    {
        CountingIterator before = *this;
        ++*this;
        return before;
    }
    bool operator==(const CountingIterator &other) const { return at_ == other.at_; }

private:
    const char *at_;
    std::size_t *taken_;
};

// What the grammar allows after the last event: where the diagnosis of a refusal starts.
enum class Expect { Value, FirstItem, ItemSeparator, FirstKey, MemberSeparator, Colon, End };

// The SAX handler (nlohmann::json::sax_parse's interface): builds the Values with their
// positions and JSON paths, and applies what the library does not: the limits, the refusal
// of repeated keys, numbers beyond a double, and RFC 8259's "01" (the library reads 0, 1).
class Reader {
public:
    Reader(std::string_view text, const Limits &limits) : text_(text), limits_(limits)
    {
        if (text_.substr(0, kByteOrderMark.size()) == kByteOrderMark)
            taken_ = end_ = kByteOrderMark.size();
        cursor_ = Cursor(text_, end_);
    }

    Expected<Value, Problem> run()
    {
        // The library ends a text at a NUL byte and skips a byte order mark of its own; Furrow
        // refuses a NUL and a second mark, so the library gets the text up to the first NUL,
        // and none that starts with 0xEF (no JSON value does).
        const std::size_t nul = std::min(text_.find('\0', end_), text_.size());
        bool accepted = false;
        if (at(end_) != '\xEF')
            accepted = nlohmann::json::sax_parse(CountingIterator(text_.data() + end_, &taken_),
                                                 CountingIterator(text_.data() + nul, &taken_), this);
        if (problem_)
            return *problem_;
        if (accepted && nul == text_.size())
            return std::move(root_);
        diagnose();
        return *problem_;
    }

    // The SAX events.
    bool null() { return literal(Value(), "null"); }
    bool boolean(bool value) { return literal(Value(value), value ? "true" : "false"); }
    bool number_integer(std::int64_t) { return number(); }
    bool number_unsigned(std::uint64_t) { return number(); }
    bool number_float(double, const std::string &) { return number(); }
    bool string(std::string &text)
    {
        const std::size_t start = tokenStart();
        end_ = taken_;
        Position position;
        return beginValue(start, position) && endValue(Value(std::move(text)), position);
    }
    bool binary(nlohmann::json::binary_t &) { return false; } // only in binary formats
    bool start_object(std::size_t) { return open(Value::object(), Expect::FirstKey); }
    bool start_array(std::size_t) { return open(Value::array(), Expect::FirstItem); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(std::string &key)
    {
        const std::size_t start = tokenStart();
        end_ = taken_;
        Frame &object = frames_.back();
        object.keyPosition = cursor_.at(start);
        path_.push_back(pointer(std::string(), key).substr(1));
        if (!object.keys.insert(key).second)
            return fail(ProblemCode::JsonDuplicateKey, {}, object.keyPosition, {}, key);
        object.key = std::move(key);
        expect_ = Expect::Colon;
        return true;
    }
    bool parse_error(std::size_t taken, const std::string &, const nlohmann::json::exception &error)
    {
        libraryTaken_ = taken;
        libraryMessage_ = error.what();
        return false;
    }

private:
    struct Frame {
        Value value; ///< the array or object being filled
        Position position;
        std::string key; ///< of the member whose value comes next
        Position keyPosition;
        std::unordered_set<std::string> keys;
    };

    char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

    // Between two events the text holds only white space and the ',' or ':' the library
    // has checked, so the next token starts after them.
    std::size_t tokenStart() const
    {
        std::size_t i = end_;
        while (i < text_.size() && (isWhitespace(text_[i]) || text_[i] == ',' || text_[i] == ':'))
            ++i;
        return i;
    }

    std::size_t skipWhitespace(std::size_t i) const
    {
        while (i < text_.size() && isWhitespace(text_[i]))
            ++i;
        return i;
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
        problem_ = std::move(p);
        return false;
    }

    std::string found(std::size_t i) const
    {
        if (i >= text_.size())
            return "the end of the file";
        const unsigned char c = text_[i];
        if (c < 0x20 || c == 0x7F)
            return "a control character";
        if (c >= 0x80)
            return sequenceLength(text_, i) ? "a non-ASCII character" : "bytes that are not UTF-8 text";
        return std::string("'") + char(c) + "'";
    }

    bool expected(std::size_t i, const std::string &what)
    {
        return fail(ProblemCode::JsonSyntax, "expected " + what + ", found " + found(i), cursor_.at(i));
    }

    void pushIndex() { path_.push_back(std::to_string(frames_.back().value.items().size())); }

    // Every value takes its place in the path and counts against the limit.
    bool beginValue(std::size_t start, Position &position)
    {
        position = cursor_.at(start);
        if (!frames_.empty() && frames_.back().value.isArray())
            pushIndex();
        if (++values_ > limits_.maximumValues)
            return fail(ProblemCode::JsonTooManyValues, {}, position, {double(limits_.maximumValues)});
        return true;
    }

    bool endValue(Value value, Position position)
    {
        value.setPosition(position);
        if (frames_.empty()) {
            root_ = std::move(value);
            expect_ = Expect::End;
            return true;
        }
        Frame &parent = frames_.back();
        if (parent.value.isArray()) {
            parent.value.append(std::move(value));
            expect_ = Expect::ItemSeparator;
        } else {
            parent.value.insert(std::move(parent.key), std::move(value), parent.keyPosition);
            expect_ = Expect::MemberSeparator;
        }
        path_.pop_back();
        return true;
    }

    bool literal(Value value, std::string_view word)
    {
        const std::size_t start = tokenStart();
        end_ = start + word.size();
        Position position;
        return beginValue(start, position) && endValue(std::move(value), position);
    }

    // The number's own text, for an exact round trip (the library gives integers without it).
    bool readNumber(std::size_t start, Position position, std::string_view &text, double &value)
    {
        const char *failure = nullptr;
        std::size_t failedAt = 0;
        const std::size_t length = scanNumber(text_.substr(start), &failure, &failedAt);
        if (length == 0)
            return expected(start + failedAt, failure);
        text = text_.substr(start, length);
        if (!toDouble(text, value))
            return fail(ProblemCode::JsonNumberOutOfRange, printable(text), position);
        return true;
    }

    bool number()
    {
        const std::size_t start = tokenStart();
        Position position;
        std::string_view text;
        double value = 0.0;
        if (!beginValue(start, position) || !readNumber(start, position, text, value))
            return false;
        end_ = start + text.size();
        return endValue(Value::numberWithText(value, std::string(text)), position);
    }

    bool open(Value container, Expect next)
    {
        const std::size_t start = tokenStart();
        end_ = start + 1;
        Position position;
        if (!beginValue(start, position))
            return false;
        if (frames_.size() >= std::size_t(limits_.maximumDepth))
            return fail(ProblemCode::JsonTooDeep, {}, position, {double(limits_.maximumDepth)});
        frames_.push_back(Frame {std::move(container), position});
        expect_ = next;
        return true;
    }

    bool close()
    {
        end_ = tokenStart() + 1;
        Frame frame = std::move(frames_.back());
        frames_.pop_back();
        return endValue(std::move(frame.value), frame.position);
    }

    // The library refused the text after the last event: one step of RFC 8259's grammar from
    // there finds what was expected, what was found and where, in Furrow's words.
    void diagnose()
    {
        std::size_t i = skipWhitespace(end_);
        const char next = at(i);
        switch (expect_) {
        case Expect::End: expected(i, "the end of the file after the value"); break;
        case Expect::Value: valueProblem(i); break;
        case Expect::FirstItem:
            if (next != ']') {
                pushIndex();
                valueProblem(i);
            }
            break;
        case Expect::ItemSeparator:
            if (next == ',') {
                i = skipWhitespace(i + 1);
                if (at(i) == ']')
                    return (void)expected(i, "another value after ',' (JSON allows no trailing comma)");
                pushIndex();
                valueProblem(i);
            } else if (next != ']') {
                expected(i, "',' or ']' after an array item");
            }
            break;
        case Expect::FirstKey:
            if (next != '}')
                keyProblem(i, "'\"' to start a key or '}'");
            break;
        case Expect::MemberSeparator:
            if (next == ',') {
                i = skipWhitespace(i + 1);
                if (at(i) == '}')
                    return (void)expected(i, "another key after ',' (JSON allows no trailing comma)");
                keyProblem(i, "'\"' to start a key");
            } else if (next != '}') {
                expected(i, "',' or '}' after a value in an object");
            }
            break;
        case Expect::Colon:
            if (next != ':')
                expected(i, "':' after the key");
            else
                valueProblem(skipWhitespace(i + 1));
            break;
        }
        if (!problem_)
            libraryProblem();
    }

    void valueProblem(std::size_t i)
    {
        if (++values_ > limits_.maximumValues)
            return (void)fail(ProblemCode::JsonTooManyValues, {}, cursor_.at(i), {double(limits_.maximumValues)});
        const char c = at(i);
        if (c == '"')
            return stringProblem(i);
        for (const std::string_view word : {"true", "false", "null"})
            if (c == word.front()) {
                if (text_.substr(i, word.size()) != word)
                    expected(i, std::string(word));
                return;
            }
        if (c == '+' || c == '.')
            return (void)expected(i, "a number starting with a digit or '-'");
        if (c == '-' || isDigit(c)) {
            std::string_view text;
            double value = 0.0;
            readNumber(i, cursor_.at(i), text, value);
            return;
        }
        if (c != '{' && c != '[')
            expected(i, "a value (an object, array, string, number, true, false or null)");
    }

    void keyProblem(std::size_t i, const char *what)
    {
        if (at(i) == '"')
            stringProblem(i);
        else
            expected(i, what);
    }

    bool hex4(std::size_t i, char32_t &value)
    {
        value = 0;
        for (std::size_t k = i; k < i + 4; ++k) {
            const char c = at(k);
            int digit = -1;
            if (isDigit(c))
                digit = c - '0';
            else if (c >= 'a' && c <= 'f')
                digit = c - 'a' + 10;
            else if (c >= 'A' && c <= 'F')
                digit = c - 'A' + 10;
            if (digit < 0)
                return expected(k, "four hexadecimal digits after \\u");
            value = value * 16 + char32_t(digit);
        }
        return true;
    }

    // The first fault of the string starting at text_[start] (the library's wording names
    // no place inside the string).
    void stringProblem(std::size_t start)
    {
        for (std::size_t i = start + 1;;) {
            if (i >= text_.size()) {
                const Position opened = cursor_.at(start);
                return (void)fail(ProblemCode::JsonSyntax,
                                  "expected '\"' to close the string that starts at line " + std::to_string(opened.line)
                                      + ", column " + std::to_string(opened.column) + ", found the end of the file",
                                  cursor_.at(i));
            }
            const unsigned char c = text_[i];
            if (c == '"')
                return; // a whole string: the fault is not here
            if (c < 0x20)
                return (void)fail(ProblemCode::JsonSyntax,
                                  "expected '\"' or more text in the string, found a control character "
                                  "(a line break or tab in a string must be written \\n or \\t)",
                                  cursor_.at(i));
            if (c >= 0x80) {
                const std::size_t n = sequenceLength(text_, i);
                if (n == 0)
                    return (void)fail(ProblemCode::JsonSyntax,
                                      "expected UTF-8 text in the string, found bytes that are not UTF-8", cursor_.at(i));
                i += n;
                continue;
            }
            if (c != '\\') {
                ++i;
                continue;
            }
            const std::size_t escape = i++;
            if (at(i) != 'u') {
                if (at(i) == '\0' || std::string_view("\"\\/bfnrt").find(at(i)) == std::string_view::npos)
                    return (void)expected(i, "an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\uXXXX) after the backslash");
                ++i;
                continue;
            }
            char32_t unit = 0;
            if (!hex4(i + 1, unit))
                return;
            i += 5;
            if (unit >= 0xDC00 && unit <= 0xDFFF)
                return (void)fail(ProblemCode::JsonSyntax,
                                  "expected a high surrogate (\\uD800 to \\uDBFF) before a low surrogate", cursor_.at(escape));
            if (unit >= 0xD800 && unit <= 0xDBFF) {
                const std::string_view lowSurrogate = "a low surrogate (\\uDC00 to \\uDFFF) after the high surrogate";
                if (text_.substr(i, 2) != "\\u")
                    return (void)expected(i, std::string(lowSurrogate));
                char32_t low = 0;
                if (!hex4(i + 2, low))
                    return;
                i += 6;
                if (low < 0xDC00 || low > 0xDFFF)
                    return (void)fail(ProblemCode::JsonSyntax, "expected " + std::string(lowSurrogate), cursor_.at(escape));
            }
        }
    }

    // Not reached while the library and RFC 8259 agree; if they ever do not, the text is
    // still refused, at the place the library names.
    void libraryProblem()
    {
        const std::size_t base = text_.substr(0, kByteOrderMark.size()) == kByteOrderMark ? kByteOrderMark.size() : 0;
        const std::size_t offset = base + (libraryTaken_ > 0 ? libraryTaken_ - 1 : 0);
        fail(ProblemCode::JsonSyntax, libraryMessage_.empty() ? "expected a JSON text" : libraryMessage_, cursor_.at(offset));
    }

    std::string_view text_;
    Limits limits_;
    std::size_t taken_ {0};  ///< bytes the library has read
    std::size_t end_ {0};    ///< where the last event's token ends
    Cursor cursor_ {text_, 0};
    Expect expect_ {Expect::Value};
    std::size_t values_ {0};
    std::vector<Frame> frames_;
    std::vector<std::string> path_;
    Value root_;
    std::optional<Problem> problem_;
    std::size_t libraryTaken_ {0};
    std::string libraryMessage_;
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

Expected<Value, Problem> parse(std::string_view text, const Limits &limits) { return Reader(text, limits).run(); }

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
    if (!toDouble(text, value))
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
