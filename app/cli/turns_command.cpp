// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_common.h"

#include <cstdio>

namespace furrow::cli {

int runTurns(const std::vector<std::string> &)
{
    std::fprintf(stderr, "furrow-cli: the turns command is being written in this session\n");
    return kExitFailure;
}

} // namespace furrow::cli
