# SPDX-License-Identifier: GPL-3.0-or-later
# tests of furrow-cli turns: the built program is run through QProcess (FURROW_CLI_PATH)
furrow_add_test(test_turns_command SOURCES test_turns_command.cpp)
add_dependencies(test_turns_command furrow-cli)
