# SPDX-License-Identifier: GPL-3.0-or-later
# tests of the turn library (core/turns)
furrow_add_test(test_trailed_turns SOURCES test_trailed_turns.cpp turn_invariants.h)
furrow_add_test(test_pass_end_turns SOURCES test_pass_end_turns.cpp turn_invariants.h)
furrow_add_test(test_corner_turns SOURCES test_corner_turns.cpp turn_invariants.h)
furrow_add_test(test_turn_catalogue SOURCES test_turn_catalogue.cpp turn_invariants.h LIBRARIES furrow_text)
furrow_add_test(test_overshoot_corner SOURCES test_overshoot_corner.cpp)
