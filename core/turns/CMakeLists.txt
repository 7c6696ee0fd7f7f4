# SPDX-License-Identifier: GPL-3.0-or-later
# The turn library: one file per family, the catalogue that dispatches to them.
target_sources(furrow_core PRIVATE
    turn.h turn.cpp
    turn_checks.h
    pass_end_turns.h pass_end_turns.cpp
    corner_turns.h corner_turns.cpp
    overshoot_corner.h overshoot_corner.cpp
    trailed_turns.h trailed_turns.cpp
    turn_catalogue.h turn_catalogue.cpp
)
