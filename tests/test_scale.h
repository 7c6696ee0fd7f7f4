// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace furrow::testing {

/// How many random cases a property test tries: `full`, or the percentage of it that
/// FURROW_TEST_SCALE gives (never fewer than `least`). The sanitized suite of .ci/sanitize
/// sets it, as every case costs several times as much there and the plain suite tries them all.
inline int scaledCount(int full, int least)
{
    bool ok = false;
    const int percent = qEnvironmentVariableIntValue("FURROW_TEST_SCALE", &ok);
    if (!ok || percent <= 0 || percent >= 100)
        return full;
    return std::max(least, int(std::lround(full * percent / 100.0)));
}

} // namespace furrow::testing
