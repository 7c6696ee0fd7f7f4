// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/report_csv.h"

#include "io/cell_table.h"
#include "io/pass_table.h"
#include "model/names.h"
#include "turns/turn_catalogue.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <set>

namespace furrow {

namespace {

constexpr std::string_view kTurnsKey = "turns";
constexpr std::string_view kTurnColumnPrefix = "turns_";

std::string countText(int value) { return std::to_string(value); }

// Every turn name of any row: the catalogue's order first; a name the catalogue does not
// know (none today) after them, so no count is ever dropped.
std::vector<std::string> turnNames(const std::vector<SummaryRow> &rows)
{
    std::set<std::string> occurring;
    for (const SummaryRow &row : rows)
        if (row.figures)
            for (const auto &[turnName, count] : row.figures->statistics.turns)
                occurring.insert(turnName);
    std::vector<std::string> names;
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        if (occurring.erase(name(entry.type)) > 0)
            names.emplace_back(name(entry.type));
    names.insert(names.end(), occurring.begin(), occurring.end());
    return names;
}

void appendEnd(std::vector<std::string> &fields, const std::optional<PassEndTurn> &end)
{
    if (!end) {
        fields.insert(fields.end(), 6, std::string());
        return;
    }
    fields.push_back(csvNumber(degrees(end->alpha)));
    fields.emplace_back(name(end->type));
    fields.emplace_back(name(end->side));
    fields.push_back(csvNumber(end->length));
    fields.push_back(csvNumber(end->time));
    fields.emplace_back(reasonKey(end->reason));
}

} // namespace

std::string csvField(std::string_view text)
{
    if (text.find_first_of(",\"\r\n") == std::string_view::npos)
        return std::string(text);
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

std::string csvRecord(const std::vector<std::string> &fields)
{
    std::string record;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0)
            record += ',';
        record += csvField(fields[i]);
    }
    record += kCsvLineEnd;
    return record;
}

std::string csvNumber(double value)
{
    if (!std::isfinite(value))
        return std::string();
    char buffer[64];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    assert(error == std::errc());
    return std::string(buffer, end);
}

std::string summaryCsv(const std::vector<SummaryRow> &rows, const SummaryCsvOptions &options)
{
    const std::vector<std::string> turns = turnNames(rows);
    // The keys come from a plan's entries; any figures give the same keys in the same order.
    const std::vector<SummaryEntry> keys = summaryEntries(PlanFigures {});

    std::vector<std::string> header {options.nameKey};
    for (const SummaryEntry &entry : keys) {
        if (entry.key != kTurnsKey) {
            header.push_back(entry.key);
            continue;
        }
        for (const std::string &turnName : turns)
            header.push_back(std::string(kTurnColumnPrefix) + turnName);
    }
    if (options.problemColumn)
        header.emplace_back("problem");

    std::string out = csvRecord(header);
    for (const SummaryRow &row : rows) {
        std::vector<std::string> fields {row.name};
        if (!row.figures) {
            fields.resize(header.size() - (options.problemColumn ? 1 : 0));
        } else {
            for (const SummaryEntry &entry : summaryEntries(*row.figures)) {
                if (const int *count = std::get_if<int>(&entry.value)) {
                    fields.push_back(countText(*count));
                } else if (const double *number = std::get_if<double>(&entry.value)) {
                    fields.push_back(csvNumber(*number));
                } else if (const std::string *word = std::get_if<std::string>(&entry.value)) {
                    fields.push_back(*word);
                } else {
                    const auto &counts = std::get<std::map<std::string, int>>(entry.value);
                    for (const std::string &turnName : turns) {
                        const auto it = counts.find(turnName);
                        fields.push_back(countText(it == counts.end() ? 0 : it->second));
                    }
                }
            }
        }
        if (options.problemColumn)
            fields.push_back(row.problem);
        out += csvRecord(fields);
    }
    return out;
}

const std::vector<std::string> &passTableColumns(bool withCells)
{
    static const std::vector<std::string> columns = [] {
        std::vector<std::string> c {"pass", "zone", "position", "length_m"};
        for (const char *end : {"start_", "end_"})
            for (const char *field : {"alpha_deg", "turn", "side", "turn_length_m", "turn_time_s", "reason"})
                c.push_back(std::string(end) + field);
        return c;
    }();
    // Last, so that the columns of a plan without cells keep their places.
    static const std::vector<std::string> withCellColumn = [] {
        std::vector<std::string> c = columns;
        c.emplace_back("cell");
        return c;
    }();
    return withCells ? withCellColumn : columns;
}

std::string passTableCsv(const Plan &plan)
{
    const bool withCells = !plan.cells.empty();
    const std::vector<int> cells = cellOfPass(plan);
    std::string out = csvRecord(passTableColumns(withCells));
    for (const PassRow &row : passTable(plan)) {
        std::vector<std::string> fields {countText(row.number), countText(row.zone), countText(row.position),
                                         csvNumber(row.length)};
        appendEnd(fields, row.start);
        appendEnd(fields, row.end);
        if (withCells) {
            const std::size_t pass = std::size_t(row.number - 1);
            const int cell = pass < cells.size() ? cells[pass] : -1;
            fields.push_back(cell >= 0 ? countText(cell + 1) : std::string());
        }
        out += csvRecord(fields);
    }
    return out;
}

const std::vector<std::string> &cellTableColumns()
{
    static const std::vector<std::string> columns {"cell", "order", "method", "headland_m", "area_m2",
                                                   "passes", "turns", "loops", "length_m", "time_s",
                                                   "transit_length_m", "transit_time_s",
                                                   // Last, so that the columns before keep their places.
                                                   "direction_deg"};
    return columns;
}

std::string cellTableCsv(const Plan &plan)
{
    std::string out = csvRecord(cellTableColumns());
    for (const CellRow &row : cellTable(plan))
        out += csvRecord({countText(row.cell + 1), row.order >= 0 ? countText(row.order + 1) : std::string(),
                          name(row.method), csvNumber(row.headlandWidth), csvNumber(row.area),
                          countText(row.passes), countText(row.turns), countText(row.loops), csvNumber(row.length),
                          csvNumber(row.time), csvNumber(row.transitLength), csvNumber(row.transitTime),
                          csvNumber(degrees(row.direction))});
    return out;
}

} // namespace furrow
