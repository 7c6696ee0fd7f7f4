// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <optional>

namespace furrow {

/// The result of reading a file: the value when it could be read, and every problem found
/// (warnings may come with a value; errors come without one).
template <typename T>
struct Loaded {
    std::optional<T> value;
    Problems problems;

    bool ok() const { return value.has_value(); }
};

} // namespace furrow
