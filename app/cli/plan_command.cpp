// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_common.h"

#include <cstdio>

namespace furrow::cli {

int runPlan(const std::vector<std::string> &)
{
    std::fprintf(stderr, "furrow-cli: the plan command is being written in this session\n");
    return kExitFailure;
}

} // namespace furrow::cli
