// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the readers of core/io share: collecting problems with their place in the file.

#include "io/json.h"
#include "model/problem.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace furrow {

/// A file reports at most this many problems: a binary file read as CSV would otherwise
/// give one per line.
inline constexpr std::size_t kMaximumProblemsPerFile = 100;
/// More corners than this are refused before validation, against hostile input. Surveyed
/// boundaries have hundreds; a GPS trace at 10 Hz has 200 000 in 5.5 hours, which
/// validation checks in about 0.1 s (its R-tree is O(n log n) unless many long edges
/// overlap each other's boxes, as in a star of 250 000 spikes: about 150 s).
inline constexpr std::size_t kMaximumFieldVertices = 250'000;

/// The problems of one file, each stamped with the file's name.
class ProblemList {
public:
    explicit ProblemList(std::string file) : file_(std::move(file)) {}

    /// Adds a problem; past kMaximumProblemsPerFile, one TooManyProblems closes the list.
    void add(Problem problem);
    void add(const Problems &problems);
    /// Whether reading should stop because the list is closed.
    bool full() const { return full_; }
    bool hasErrors() const { return furrow::hasErrors(problems_); }
    std::size_t errorCount() const;
    const std::string &file() const { return file_; }
    Problems take() { return std::move(problems_); }

private:
    std::string file_;
    Problems problems_;
    bool full_ {false};
};

/// A problem at a JSON value: its line, column and path.
Problem problemAt(ProblemCode code, const json::Value &value, const std::string &path);

/// Whether the text holds nothing but white space (and perhaps a byte order mark).
bool isBlank(std::string_view text);

} // namespace furrow
