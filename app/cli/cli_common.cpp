// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_common.h"

#include "model/names.h"
#include "model/presets.h"
#include "text/problem_text.h"

#include <QCoreApplication>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace furrow::cli {

namespace {

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

} // namespace

Arguments::Arguments(std::vector<std::string> args, std::set<std::string> valueOptions, std::set<std::string> flags)
{
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
            std::string option = arg;
            std::optional<std::string> inlineValue;
            if (const auto eq = arg.find('='); eq != std::string::npos) {
                option = arg.substr(0, eq);
                inlineValue = arg.substr(eq + 1);
            }
            if (flags.count(option)) {
                if (inlineValue)
                    throw UsageError {utf8(FurrowCli::tr("%1 takes no value").arg(QString::fromStdString(option)))};
                flags_.insert(option);
            } else if (valueOptions.count(option)) {
                if (!inlineValue) {
                    if (i + 1 >= args.size())
                        throw UsageError {utf8(FurrowCli::tr("%1 needs a value").arg(QString::fromStdString(option)))};
                    inlineValue = args[++i];
                }
                values_.emplace_back(option, *inlineValue);
            } else {
                throw UsageError {utf8(FurrowCli::tr("unknown option %1").arg(QString::fromStdString(option)))};
            }
        } else {
            positional_.push_back(arg);
        }
    }
}

std::optional<std::string> Arguments::value(const std::string &option) const
{
    std::optional<std::string> found;
    for (const auto &[name, value] : values_)
        if (name == option)
            found = value; // the last one given wins
    return found;
}

bool Arguments::flag(const std::string &option) const { return flags_.count(option) > 0; }

std::optional<double> parseNumber(const std::string &text)
{
    const char *begin = text.data();
    const char *end = begin + text.size();
    if (begin != end && *begin == '+')
        ++begin;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end || begin == end)
        return std::nullopt;
    return value;
}

std::optional<double> Arguments::number(const std::string &option) const
{
    const auto text = value(option);
    if (!text)
        return std::nullopt;
    const auto parsed = parseNumber(*text);
    if (!parsed)
        throw UsageError {utf8(FurrowCli::tr("%1 expects a number (with a decimal point), not “%2”")
                                   .arg(QString::fromStdString(option), QString::fromStdString(*text)))};
    return parsed;
}

bool holesAsObstacles(const Arguments &args)
{
    const std::string holes = args.value("--holes").value_or("obstacles");
    if (holes != "obstacles" && holes != "refuse")
        throw UsageError {utf8(FurrowCli::tr("--holes expects obstacles or refuse, not “%1”").arg(QString::fromStdString(holes)))};
    return holes == "obstacles";
}

std::optional<int> Arguments::integer(const std::string &option) const
{
    const auto text = value(option);
    if (!text)
        return std::nullopt;
    int result = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), result);
    if (ec != std::errc() || ptr != text->data() + text->size() || text->empty())
        throw UsageError {utf8(FurrowCli::tr("%1 expects a whole number, not “%2”")
                                   .arg(QString::fromStdString(option), QString::fromStdString(*text)))};
    return result;
}

std::set<std::string> machineOptions()
{
    return {"--preset", "--implement-width", "--kinematic-length", "--radius", "--spacing",
            "--curve-speed", "--straight-speed", "--reverse-speed", "--shift-time",
            "--tractor-length", "--tractor-width", "--forward-speed", "--turn-speed",
            "--implement-offset", "--hitch", "--setup-time"};
}

Machine machineFromArguments(const Arguments &args, const std::string &fallbackPreset, const Machine *base)
{
    Machine m;
    if (const auto presetName = args.value("--preset")) {
        const auto preset = findPreset(*presetName);
        if (!preset) {
            QStringList names;
            for (const Preset &p : presets())
                names << QString::fromStdString(p.key) + QStringLiteral(" (“") + QString::fromStdString(p.name) + QStringLiteral("”)");
            throw UsageError {utf8(FurrowCli::tr("unknown preset “%1”; known presets: %2")
                                       .arg(QString::fromStdString(*presetName), names.join(QStringLiteral(", "))))};
        }
        m = preset->machine;
    } else if (base) {
        m = *base;
    } else {
        m = findPreset(fallbackPreset).value().machine;
    }
    auto set = [&](const char *option, double &target, double scale = 1.0) {
        if (const auto v = args.number(option))
            target = *v * scale;
    };
    set("--implement-width", m.implementWidth);
    set("--kinematic-length", m.kinematicLength);
    set("--radius", m.turningRadius);
    set("--spacing", m.passSpacing);
    set("--reverse-speed", m.reverseSpeed, kMetresPerSecondPerKmh);
    set("--shift-time", m.gearShiftTime);
    set("--tractor-length", m.tractorLength);
    set("--tractor-width", m.tractorWidth);
    set("--forward-speed", m.forwardSpeed, kMetresPerSecondPerKmh);
    set("--turn-speed", m.turningSpeed, kMetresPerSecondPerKmh);
    set("--implement-offset", m.implementOffset);
    set("--setup-time", m.unworkedSetUpTime);
    if (const auto v = args.number("--curve-speed"))
        m.curveSpeed = *v * kMetresPerSecondPerKmh;
    if (const auto v = args.number("--straight-speed"))
        m.straightSpeed = *v * kMetresPerSecondPerKmh;
    if (const auto hitch = args.value("--hitch")) {
        const auto parsed = parseHitch(*hitch);
        if (!parsed)
            throw UsageError {utf8(FurrowCli::tr("--hitch expects one of %1, not “%2”")
                                       .arg(QString::fromStdString(allowedHitches()), QString::fromStdString(*hitch)))};
        m.hitch = *parsed;
    }
    return m;
}

std::optional<int> partOption(const Arguments &args)
{
    const std::optional<int> part = args.integer("--part");
    if (!part)
        return std::nullopt;
    if (*part < 1)
        throw UsageError {utf8(FurrowCli::tr("--part counts from 1, not %1").arg(*part))};
    return *part - 1;
}

void printPartHint(const Problems &problems)
{
    for (const Problem &p : problems) {
        if (p.code == ProblemCode::IsoxmlPartfieldNotFound) {
            const int partfields = p.values.size() > 1 ? int(p.values[1]) : 0;
            const QString hint = FurrowCli::tr("furrow-cli: --partfield expects a position from 1 to %1 or a "
                                               "partfield's designator")
                                     .arg(partfields);
            std::fprintf(stderr, "%s\n", hint.toUtf8().constData());
            return;
        }
        const bool several = p.code == ProblemCode::GisMultiPolygon || p.code == ProblemCode::GeoJsonMultiPolygon;
        if (!several && p.code != ProblemCode::MultiPolygonPartNotFound)
            continue;
        const int parts = p.values.empty() ? 0 : int(p.values.front());
        const QString hint = several
            ? FurrowCli::tr("furrow-cli: choose the part to plan with --part N, from 1 to %1").arg(parts)
            : FurrowCli::tr("furrow-cli: --part expects a part from 1 to %1").arg(parts);
        std::fprintf(stderr, "%s\n", hint.toUtf8().constData());
        return;
    }
}

bool printProblems(const Problems &problems, const std::string &file)
{
    bool error = false;
    for (Problem p : problems) {
        if (p.file.empty())
            p.file = file;
        std::fprintf(stderr, "%s\n", ProblemText::line(p).toUtf8().constData());
        error = error || p.isError();
    }
    return error;
}

} // namespace furrow::cli
