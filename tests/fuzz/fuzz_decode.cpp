// SPDX-License-Identifier: GPL-3.0-or-later
// fuzz_decode INPUT [PROJECT.furrow]: writes what fuzz_planner decodes from INPUT (its field,
// machine and settings) as a project, to PROJECT or to standard output, so that a finding can
// be planned with furrow-cli, timed in the g++ build and looked at in the window.
#include "fuzz_inputs.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: %s FUZZ_PLANNER_INPUT [PROJECT.furrow]\n", argv[0]);
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "%s: cannot read the input\n", argv[1]);
        return 2;
    }
    const std::vector<char> bytes {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::string json = furrow::fuzz::plannerInputAsProject(
        reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
    if (argc == 2) {
        std::fwrite(json.data(), 1, json.size(), stdout);
        return 0;
    }
    std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
    out << json;
    if (!out.flush()) {
        std::fprintf(stderr, "%s: cannot write the project\n", argv[2]);
        return 2;
    }
    return 0;
}
