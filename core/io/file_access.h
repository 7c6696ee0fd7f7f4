// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"
#include "util/expected.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace furrow {

/// Field and project files larger than this are refused unread: no real field needs more,
/// and it bounds the memory any file can take. [bytes]
inline constexpr std::uintmax_t kMaximumFileBytes = 50'000'000;

/// The whole content of a regular file. Directories, devices, pipes, missing or unreadable
/// files and files over `limit` give a problem naming `path` (FileUnreadable carries the
/// system's reason).
Expected<std::string, Problem> readFileContents(const std::string &path, std::uintmax_t limit = kMaximumFileBytes);

/// Replaces `path` with `contents` atomically: a temporary file in the same directory is
/// written, flushed to disk (fsync) and renamed over `path`. On any failure the temporary
/// file is removed and an existing file at `path` is left as it was. Returns the problems
/// (FileWriteFailed with the system's reason), empty on success.
Problems writeFileAtomically(const std::string &path, std::string_view contents);

/// "field" for "/data/field.csv".
std::string fileStem(const std::string &path);
/// ".csv" for "/data/Field.CSV" (lower case, with the dot; empty if none).
std::string fileExtension(const std::string &path);

} // namespace furrow
