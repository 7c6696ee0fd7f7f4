// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// JSON (RFC 8259) values for Furrow's own files and GeoJSON, read with nlohmann/json's SAX
// parser and written by Furrow's own writer. Every value remembers the line and column where
// it starts, so that a problem found later (a wrong type, a field vertex that repeats) can
// name the place in the file; nlohmann/json stays an implementation detail of json.cpp.

#include "model/problem.h"
#include "util/expected.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace furrow::json {

/// Where a value starts in the text; 1-based, columns count characters (not bytes).
struct Position {
    int line {0};
    int column {0};
};

enum class Type { Null, Boolean, Number, String, Array, Object };

struct Member;

class Value {
public:
    Value() = default; ///< null
    // Defined below Member: building data_ needs Member complete (clang with libstdc++).
    explicit Value(bool value);
    explicit Value(double value);
    explicit Value(int value);
    explicit Value(std::string value);
    explicit Value(const char *value);

    /// A number written exactly as `text`, which must be a JSON number meaning `value`.
    static Value numberWithText(double value, std::string text);
    static Value array();
    static Value object();

    Type type() const { return Type(data_.index()); }
    bool isNull() const { return type() == Type::Null; }
    bool isBoolean() const { return type() == Type::Boolean; }
    bool isNumber() const { return type() == Type::Number; }
    bool isString() const { return type() == Type::String; }
    bool isArray() const { return type() == Type::Array; }
    bool isObject() const { return type() == Type::Object; }

    // Accessors; calling one for the wrong type is a programming error (asserts).
    bool boolean() const;
    double number() const;
    /// The number as it was written in the file (empty for numbers made in code).
    const std::string &numberText() const;
    const std::string &string() const;
    const std::vector<Value> &items() const;
    const std::vector<Member> &members() const;

    /// The member called `key` of an object; nullptr if absent or not an object.
    const Value *find(std::string_view key) const;

    /// Building values to write.
    Value &append(Value value);
    Value &insert(std::string key, Value value, Position keyPosition = {});

    Position position() const { return position_; }
    void setPosition(Position position) { position_ = position; }

private:
    struct Number {
        double value;
        std::string text;
    };
    // The order is that of Type.
    std::variant<std::monostate, bool, Number, std::string, std::vector<Value>, std::vector<Member>> data_;
    Position position_;
};

struct Member {
    std::string key;
    Position keyPosition;
    Value value;
};

inline Value::Value(bool value) : data_(value) {}
inline Value::Value(double value) : data_(Number {value, std::string()}) {}
inline Value::Value(int value) : Value(double(value)) {}
inline Value::Value(std::string value) : data_(std::move(value)) {}
inline Value::Value(const char *value) : data_(std::string(value)) {}

/// Guards that let no input hang the reader, exhaust the stack or the memory.
struct Limits {
    int maximumDepth {128};                 ///< nested arrays and objects
    std::size_t maximumValues {1'000'000};  ///< values in one text
};

/// Parses a whole JSON text (an optional UTF-8 byte order mark is skipped). On failure the
/// problem carries the line, column and JSON path where reading stopped, and what was
/// expected there; `file` is left empty for the caller.
Expected<Value, Problem> parse(std::string_view text, const Limits &limits = {});

/// Pretty-printed JSON with two-space indents and a final newline. Arrays of plain values
/// stay on one line ("[175, 75]"). Numbers use the C locale and the shortest text that reads
/// back to the same double; a non-finite number is written as null (JSON has no NaN).
std::string write(const Value &value);

/// The shortest decimal text that reads back to exactly `value` (C locale, std::to_chars).
std::string formatNumber(double value);

/// A whole text as a JSON number (strict RFC 8259 grammar, std::from_chars); nothing when
/// the text is not one or is out of the range of a double.
std::optional<double> parseNumber(std::string_view text);

/// JSON Pointer (RFC 6901) of a member or an item below `parent`.
std::string pointer(const std::string &parent, std::string_view key);
std::string pointer(const std::string &parent, std::size_t index);

/// Text safe to show in a message: at most `maximumCharacters` characters, control
/// characters and broken UTF-8 replaced by U+FFFD.
std::string printable(std::string_view text, std::size_t maximumCharacters = 40);

/// Number of characters (UTF-8 code points) in `text`, for columns.
int characterCount(std::string_view text);

} // namespace furrow::json
