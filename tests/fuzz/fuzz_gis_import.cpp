// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_main.h"

FURROW_FUZZ_TARGET(checkGisImportInput)
