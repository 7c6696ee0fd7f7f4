// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The promise every reader makes with its Loaded result, checked by the fuzz targets.

#include "io/loaded.h"

#include <string>

namespace furrow::fuzz {

/// Empty when `loaded` keeps Loaded's promise (a value comes with warnings at most, no value
/// comes with an error saying why), otherwise what is wrong.
template <typename T>
std::string checkLoaded(const Loaded<T> &loaded)
{
    if (loaded.ok() && hasErrors(loaded.problems))
        return "a value was returned together with an error";
    if (!loaded.ok() && !hasErrors(loaded.problems))
        return "no value was returned and no error says why";
    return {};
}

} // namespace furrow::fuzz
