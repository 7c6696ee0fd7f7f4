// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The report's CSV files: the summary (one row per plan or scenario) and the per-pass table.
// The one CSV writer of Furrow: the command line and the window both call it.
//
// RFC 4180: a header row always; fields holding a comma, a double quote, CR or LF are
// quoted with their quotes doubled; records end in CRLF (the RFC's line end; spreadsheets
// and CSV readers take it, and it survives being opened on any system). Numbers in the C
// locale, the shortest text that reads back to the same double (std::to_chars); text UTF-8.
// The sampled path stays pathCsv() in io/plan_export.h.

#include "io/plan_export.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furrow {

inline constexpr std::string_view kCsvLineEnd = "\r\n";

/// A field as RFC 4180 writes it: quoted, quotes doubled, when it holds , " CR or LF.
std::string csvField(std::string_view text);
/// One record: the fields (csvField) joined by commas, with kCsvLineEnd.
std::string csvRecord(const std::vector<std::string> &fields);
/// A number in the C locale with every digit needed to read back the same double; empty
/// for NaN and infinities, which no CSV reader agrees on.
std::string csvNumber(double value);

/// One row of the summary: a plan or a scenario.
struct SummaryRow {
    std::string name;                   ///< the plan's or scenario's name, as people read it
    std::optional<PlanFigures> figures; ///< nothing: not planned (its figures are left empty)
    std::string problem;                ///< why it could not be planned, in words; else empty
};

struct SummaryCsvOptions {
    std::string nameKey {"name"}; ///< header of the first column: "name", "scenario"
    bool problemColumn {false};   ///< a last column "problem" with SummaryRow::problem
};

/// The summary as CSV: the name column, then the keys of summaryEntries() in their order,
/// the turn counts as one column "turns_<name>" per turn type that occurs in any row (in the
/// order of the turn catalogue; 0 where a planned row has none of that type), and with
/// options.problemColumn a last column "problem".
std::string summaryCsv(const std::vector<SummaryRow> &rows, const SummaryCsvOptions &options = {});

/// The columns of passTableCsv(), in order; a plan planned on cells (Plan::cells) has a last
/// column "cell" (1-based into Plan::cells, as cellTableCsv() numbers them).
const std::vector<std::string> &passTableColumns(bool withCells = false);

/// The per-pass table (passTable()) as CSV, one row per pass in driving order: pass, zone,
/// position (across the field, 0 at the guiding edge), length_m, then start_ and end_ for each
/// end: alpha_deg (PassEndTurn::alpha in degrees), turn (name as in files), side,
/// turn_length_m, turn_time_s (with gear shifts), reason (reasonKey()); empty where no turn
/// is made. Zones and passes count from 1.
std::string passTableCsv(const Plan &plan);

/// The columns of cellTableCsv(), in order.
const std::vector<std::string> &cellTableColumns();

/// The per-cell table (cellTable()) of a plan planned on convex cells, one row per cell, the
/// planned ones in driving order: cell (1-based into Plan::cells), order (1-based, empty for a
/// cell not planned), method, headland_m, area_m2, passes, turns, loops, length_m, time_s
/// (the cell's own pieces with their gear shifts), transit_length_m, transit_time_s (from the
/// previous cell; 0 for the first), direction_deg (of the cell's passes, in [0, 180)). Only
/// the header for a plan without cells.
std::string cellTableCsv(const Plan &plan);

} // namespace furrow
