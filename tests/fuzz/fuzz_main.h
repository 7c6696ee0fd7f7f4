// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// libFuzzer's entry point for one target: a broken promise is reported and aborts, so that
// libFuzzer keeps the input as a crash.

#include "fuzz_inputs.h"

#include <cstdio>
#include <cstdlib>

#define FURROW_FUZZ_TARGET(check)                                                                  \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)              \
    {                                                                                              \
        const std::string failure = furrow::fuzz::check(data, size);                               \
        if (!failure.empty()) {                                                                    \
            std::fprintf(stderr, "furrow fuzz: %s\n", failure.c_str());                            \
            std::abort();                                                                          \
        }                                                                                          \
        return 0;                                                                                  \
    }
