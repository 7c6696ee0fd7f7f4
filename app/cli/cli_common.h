// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"

#include <QCoreApplication>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace furrow::cli {

/// The translation context of furrow-cli's own strings (lupdate files them under FurrowCli).
class FurrowCli {
    Q_DECLARE_TR_FUNCTIONS(FurrowCli)
};

/// Exit codes of furrow-cli.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< something went wrong that is not the input's fault
inline constexpr int kExitBadInput = 2; ///< an invalid field, machine, option or file

/// Thrown for a bad command line; main() prints it and exits 2.
struct UsageError {
    std::string message;
};

/// The arguments of one subcommand: `--name value`, `--name=value` and positional values.
class Arguments {
public:
    Arguments(std::vector<std::string> args, std::set<std::string> valueOptions, std::set<std::string> flags = {});

    std::optional<std::string> value(const std::string &option) const;
    bool flag(const std::string &option) const;
    const std::vector<std::string> &positional() const { return positional_; }

    /// A number in the C locale; UsageError naming the option if it is not one.
    std::optional<double> number(const std::string &option) const;
    std::optional<int> integer(const std::string &option) const;

private:
    std::vector<std::pair<std::string, std::string>> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positional_;
};

/// Parses a whole string as a finite or non-finite double in the C locale.
std::optional<double> parseNumber(const std::string &text);

/// Options that set up a machine, shared by `turns` and `plan`.
std::set<std::string> machineOptions();

/// The machine: the named preset (or `fallbackPreset` when none is named), then each
/// option given on top. Speeds on the command line are in km/h. Throws UsageError.
Machine machineFromArguments(const Arguments &args, const std::string &fallbackPreset, const Machine *base = nullptr);

/// `--holes obstacles|refuse`: whether a field file's holes become the field's obstacles
/// (the default: the planner plans around them on convex cells) or refuse the file.
/// Throws UsageError for another word.
bool holesAsObstacles(const Arguments &args);

/// `--part N`: the part of a multipolygon, counted from 1 on the command line; 0-based here.
/// Throws UsageError naming the option for a value below 1 or not a whole number.
std::optional<int> partOption(const Arguments &args);

/// Prints problems to stderr, one line each; returns whether any is an error.
bool printProblems(const Problems &problems, const std::string &file = std::string());

/// After the problems of a field file: how to choose a part of a multipolygon with --part
/// when the file's was refused for having several, or for lacking the one asked; and an
/// ISOXML partfield with --partfield when the one asked is not there.
void printPartHint(const Problems &problems);

// Subcommands.
int runValidate(const std::vector<std::string> &args);
int runTurns(const std::vector<std::string> &args);
int runPlan(const std::vector<std::string> &args);
int runImport(const std::vector<std::string> &args);
int runBatch(const std::vector<std::string> &args);

} // namespace furrow::cli
