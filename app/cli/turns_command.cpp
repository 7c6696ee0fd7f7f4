// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli turns: every headland turn of the turn library over a range of headland
// angles, as CSV. Argument parsing and formatting only; the turns come from core/turns.
#include "cli_common.h"

#include "geometry/vec2.h"
#include "text/problem_text.h"
#include "turns/turn_catalogue.h"

#include <QCoreApplication>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace furrow::cli {

namespace {

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

constexpr const char *kHeader =
    "alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,headland_min_m,passes,headland_m,time_s,feasible";
constexpr int kDecimals = 6;               // at least 4 are promised
constexpr double kLargestAlpha = 90.0;     // [deg]
constexpr std::size_t kMaximumAngles = 100000;
constexpr double kStepRounding = 1e-9;     // relative to the step

void printHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli turns [OPTIONS] --alpha FROM:TO:STEP\n"
        "\n"
        "Prints CSV with one row for every headland angle α and every turn of the turn\n"
        "library: its curved, straight and reverse parts, length, gear shifts, the minimum\n"
        "headland it needs, the passes k (the least whole number with k·B ≥ that minimum),\n"
        "the real headland k·B and the time. A turn that cannot be built for the machine has\n"
        "feasible=0 and empty figures; the reason is printed to stderr once per turn.\n"
        "\n"
        "  --alpha FROM:TO:STEP  headland angles in degrees, e.g. 20:90:10 (or one angle, 60);\n"
        "                        every angle must lie in [-90, 90] and not be 0. α is the angle\n"
        "                        between the headland boundary and the passes (90 for a\n"
        "                        rectangular field); negative α mirrors the turns.\n"
        "  --preset NAME         start from a preset (shieh1993, trendafilov2018);\n"
        "                        default trendafilov2018\n"
        "  --implement-width M   working width B\n"
        "  --kinematic-length M  kinematic length l_a of a trailed unit\n"
        "  --radius M            turning radius R\n"
        "  --spacing M           spacing s between neighbouring passes\n"
        "  --curve-speed KMH     speed on the arcs of a turn\n"
        "  --straight-speed KMH  speed on the forward straights of a turn\n"
        "  --reverse-speed KMH   reverse speed\n"
        "  --shift-time S        time of one gear shift between forward and reverse\n"
        "  also: --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,\n"
        "        --implement-offset M, --hitch mounted|trailed\n"
        "  --help                show this help\n"
        "\n"
        "How each turn uses α:\n"
        "  u, reverse, figure8, omega (pass-end turns, Shieh 1993): the two passes meet a\n"
        "    boundary slanted at α, so their ends are s/tan α apart; the shorter leg is\n"
        "    extended by that straight (rule 5). At 90 they are the square turns.\n"
        "  l, delta, alpha, outer_corner (corner turns, Shieh 1993): built at the exterior\n"
        "    angle φ = α of the loop's corner; at 90 they are Shieh's 90-degree corners.\n"
        "  oblong_pear, shortened_pear, eight (trailed unit, Trendafilov 2018): at α, both\n"
        "    directions (left and right); the others are mirror images and say 'any'.\n"
        "\n"
        "Columns: " "alpha_deg,turn,direction,curved_m,straight_m,reverse_m,length_m,gear_shifts,\n"
        "headland_min_m,passes,headland_m,time_s,feasible (lengths in m, time in s, C locale).\n"
        "\n"
        "Exit status: 0 success, 2 invalid option or machine.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

void appendNumber(std::string &out, double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, kDecimals);
    out.append(buffer, result.ptr);
}

void appendInteger(std::string &out, int value)
{
    char buffer[16];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

// The angles of --alpha, in degrees. Throws UsageError.
std::vector<double> alphaRange(const std::string &text)
{
    const auto bad = [&text]() {
        return UsageError {utf8(FurrowCli::tr("--alpha expects FROM:TO:STEP in degrees (for example 20:90:10) or one angle, not “%1”")
                                    .arg(QString::fromStdString(text)))};
    };
    std::vector<double> parts;
    std::size_t begin = 0;
    while (true) {
        const std::size_t colon = text.find(':', begin);
        const auto number = parseNumber(text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
        if (!number || !std::isfinite(*number))
            throw bad();
        parts.push_back(*number);
        if (colon == std::string::npos)
            break;
        begin = colon + 1;
    }
    if (parts.size() == 1)
        parts = {parts[0], parts[0], 1.0};
    if (parts.size() != 3)
        throw bad();
    const double from = parts[0];
    const double to = parts[1];
    const double step = parts[2];
    if (!(step > 0.0))
        throw UsageError {utf8(FurrowCli::tr("--alpha: the step must be greater than 0; it is %1").arg(step))};
    if (from > to)
        throw UsageError {utf8(FurrowCli::tr("--alpha: FROM (%1) is greater than TO (%2)").arg(from).arg(to))};
    if (from < -kLargestAlpha || to > kLargestAlpha)
        throw UsageError {utf8(FurrowCli::tr("--alpha: headland angles lie between -90 and 90 degrees; %1:%2 goes beyond")
                                   .arg(from).arg(to))};
    const double count = std::floor((to - from) / step + kStepRounding) + 1.0;
    if (count > double(kMaximumAngles))
        throw UsageError {utf8(FurrowCli::tr("--alpha: %1 gives %2 angles; at most %3 are allowed")
                                   .arg(QString::fromStdString(text)).arg(count, 0, 'f', 0).arg(kMaximumAngles))};
    std::vector<double> angles;
    for (std::size_t i = 0; i < std::size_t(count); ++i) {
        const double alpha = std::min(from + double(i) * step, to);
        if (std::abs(alpha) <= kStepRounding * step)
            throw UsageError {utf8(FurrowCli::tr("--alpha: %1 includes 0, which is not a headland angle (the passes "
                                      "would run along the boundary); leave it out, e.g. -90:-10:10 and 10:90:10")
                                       .arg(QString::fromStdString(text)))};
        angles.push_back(alpha);
    }
    return angles;
}

} // namespace

int runTurns(const std::vector<std::string> &args)
{
    std::set<std::string> options = machineOptions();
    options.insert("--alpha");
    const Arguments arguments(args, options, {"--help"});
    if (arguments.flag("--help")) {
        printHelp();
        return kExitOk;
    }
    if (!arguments.positional().empty())
        throw UsageError {utf8(FurrowCli::tr("turns takes no file or other argument: “%1”; try furrow-cli turns --help")
                                   .arg(QString::fromStdString(arguments.positional().front())))};
    const auto alphaText = arguments.value("--alpha");
    if (!alphaText)
        throw UsageError {utf8(FurrowCli::tr("turns needs --alpha FROM:TO:STEP (degrees); try furrow-cli turns --help"))};
    const std::vector<double> angles = alphaRange(*alphaText);
    const Machine machine = machineFromArguments(arguments, "trendafilov2018");
    if (printProblems(validate(machine)))
        return kExitBadInput;

    std::string csv = kHeader;
    csv += '\n';
    std::set<std::string> explained; // one reason per turn and direction on stderr
    for (const double alphaDegrees : angles) {
        for (const TurnCatalogueEntry &entry : turnCatalogue()) {
            const std::vector<TurnSide> sides = entry.sided ? std::vector<TurnSide> {TurnSide::Left, TurnSide::Right}
                                                            : std::vector<TurnSide> {TurnSide::Any};
            for (const TurnSide side : sides) {
                const auto turn = buildTurn(entry.type, machine, radians(alphaDegrees), side);
                appendNumber(csv, alphaDegrees);
                csv += ',';
                csv += name(entry.type);
                csv += ',';
                csv += name(side);
                if (!turn) {
                    csv += ",,,,,,,,,,0\n";
                    const std::string key = std::string(name(entry.type)) + ' ' + name(side);
                    if (explained.insert(key).second) {
                        const QString reason = FurrowCli::tr("%1 %2 is not feasible (first at α = %3°): %4")
                                                   .arg(QString::fromLatin1(name(entry.type)),
                                                        QString::fromLatin1(name(side)))
                                                   .arg(alphaDegrees)
                                                   .arg(ProblemText::message(turn.error()));
                        std::fprintf(stderr, "furrow-cli: %s\n", reason.toUtf8().constData());
                    }
                    continue;
                }
                for (const double value : {turn->curvedLength, turn->straightLength, turn->reverseLength, turn->length}) {
                    csv += ',';
                    appendNumber(csv, value);
                }
                csv += ',';
                appendInteger(csv, turn->gearShifts);
                csv += ',';
                appendNumber(csv, turn->headlandDepth);
                csv += ',';
                appendInteger(csv, turn->passes);
                csv += ',';
                appendNumber(csv, turn->headlandWidth);
                csv += ',';
                appendNumber(csv, turn->time);
                csv += ",1\n";
            }
        }
    }
    std::fputs(csv.c_str(), stdout);
    return kExitOk;
}

} // namespace furrow::cli
