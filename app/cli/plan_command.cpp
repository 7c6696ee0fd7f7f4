// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan: plans a field and prints its figures or writes its path and the report's
// CSVs. Argument parsing and output only; the plan comes from core/planning.
#include "cli_common.h"
#include "report_output.h"

#include "io/field_import.h"
#include "io/file_access.h"
#include "io/gis_export.h"
#include "io/isoxml.h"
#include "io/plan_export.h"
#include "io/project_file.h"
#include "io/report_csv.h"
#include "model/names.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "text/problem_text.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace furrow::cli {

namespace {

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

void printHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli plan [PROJECT.furrow] [OPTIONS]\n"
        "\n"
        "Plans the tractor's path over a field: headland loops, passes and every turn\n"
        "(Shieh 1993; trailed turns of Trendafilov 2018 at each pass end's own angle). A\n"
        "field that is not convex or holds obstacles is planned on convex cells joined by\n"
        "transits.\n"
        "Without a project, the machine and plan come from --preset (default shieh1993).\n"
        "\n"
        "  --field FILE               the field: .csv (x,y in metres), .geojson, a GIS file\n"
        "                             with one polygon (.shp .gpkg .kml .gml; several: use\n"
        "                             furrow-cli import) or an ISOXML TASKDATA.XML (its first\n"
        "                             partfield, or the one --partfield names)\n"
        "  --part N                   the part of a multipolygon in the field file, from 1:\n"
        "                             each part is a field of its own, planned alone\n"
        "  --partfield N|NAME         the ISOXML partfield to plan: its position in the file,\n"
        "                             from 1, or its designator\n"
        "  --holes obstacles|refuse   the field file's holes become its obstacles (default)\n"
        "                             or refuse the file\n"
        "  --preset NAME              shieh1993 or trendafilov2018: machine and plan settings\n"
        "  --method continuous|return\n"
        "  --headland M|auto          return method: headland width; auto = the least k·B\n"
        "                             every chosen turn fits; continuous: the band of loops\n"
        "                             around a central return-plowed region (auto: loops only)\n"
        "  --zones LIST               one method per zone: gathering,casting,sequencing\n"
        "  --start-node N             the node where the rotation starts (1-based)\n"
        "  --continuous-turns any|l|delta|alpha\n"
        "  --return-turns any|u|reverse|figure8|omega|oblong_pear|shortened_pear|eight\n"
        "  --policy paper|fastest     Shieh's rules, or the quickest turn that fits\n"
        "  --direction edge|auto|DEG  passes along node 1→2, the quickest direction, or an angle\n"
        "  --cell-directions field|per_cell\n"
        "                             on a field planned on convex cells (not convex, or with\n"
        "                             obstacles): every cell's passes in the plan's direction\n"
        "                             (default), or each cell's in the direction that plans it\n"
        "                             best; no effect on a convex field without obstacles\n"
        "                             (summary: cell_directions)\n"
        "  --cover-remainder yes|no   work the strip Shieh's rule 7 leaves with one more pass\n"
        "                             (default yes; the shieh1993 preset: no, as Table 1)\n"
        "  --boundary hard|soft       hard: the turns keep the whole machine, tractor and\n"
        "                             implement, inside (a warning says where none can); soft\n"
        "                             (default): a passable edge (a farm road), only the path\n"
        "                             is kept inside and turns may cross it\n"
        "  --boundary-margin M        the strip along the boundary kept clear, metres (default 0)\n"
        "                             (summary: boundary, boundary_margin_m, and\n"
        "                             boundary_excursion_m, how far the machine gets past it)\n"
        "  --summary json             print the plan's figures as one JSON object\n"
        "  --path-csv FILE            write the path: x_m,y_m,heading_deg,kind,gear,piece\n"
        "  --summary-csv FILE         write the summary as CSV: a name column, the keys of\n"
        "                             --summary json, the turn counts as turns_<name>\n"
        "  --pass-csv FILE            write one row per pass: its length, and at each end\n"
        "                             the headland angle and the turn with its length, time\n"
        "                             and reason; on cells, the pass's cell\n"
        "  --cells-csv FILE           write one row per convex cell of a field planned on\n"
        "                             cells: its order, method, headland, area, passes, turns,\n"
        "                             loops, length, time, the transit to it and its direction\n"
        "                             (a field planned whole: the header only)\n"
        "                             (CSV files: RFC 4180, CRLF, C locale)\n"
        "  --report-pdf FILE          write the plan's report as a PDF: map, inputs, figures,\n"
        "                             the per-pass table and the charts (--paper a4|letter)\n"
        "  --isoxml DIR               write DIR/TASKDATA.XML (ISO 11783-10 v4.3) for a tractor\n"
        "                             terminal: boundary, headland, one guidance line per pass\n"
        "  --kml FILE                 write the boundary, headland, passes, turns and path as\n"
        "                             styled placemarks for Google Earth (a field in local\n"
        "                             metres needs --reference)\n"
        "  --geojson FILE             the same as a GeoJSON FeatureCollection with properties\n"
        "                             (kind, pass, turn, length_m, time_s; WGS 84, or the\n"
        "                             field's own metres under a local CRS)\n"
        "  --shapefile DIR|FILE.shp   the same as one Shapefile per layer: DIR/boundary.shp,\n"
        "                             headland, passes, turns, path; or FILE_boundary.shp, ...\n"
        "  --gpkg FILE                the same as a GeoPackage, one layer per kind\n"
        "  --reference LON,LAT        where a field drawn in local metres lies on the Earth:\n"
        "                             the WGS 84 degrees of its (0,0), for exports that need\n"
        "                             longitude and latitude (ignored for a geo-referenced field)\n"
        "  machine: --implement-width M, --kinematic-length M, --radius M, --spacing M,\n"
        "    --curve-speed KMH, --straight-speed KMH, --reverse-speed KMH, --shift-time S,\n"
        "    --tractor-length M, --tractor-width M, --forward-speed KMH, --turn-speed KMH,\n"
        "    --implement-offset M, --hitch mounted|trailed,\n"
        "    --setup-time S (coming back to set up at one unworked place, default 60)\n"
        "  The automatic choices (--direction auto, an automatic headland) minimise the total\n"
        "  time plus the time to work the unworked land afterwards: its area / (implement\n"
        "  width x forward speed) + the set-up time per unworked place (summary: cleanup_time_s,\n"
        "  objective_s). The automatic headland weighs the least k x width that fits and the next\n"
        "  two; --direction auto every direction its search plans in full.\n"
        "\n"
        "Exit status: 0 planned, 2 invalid field, machine, option or file, an output file that\n"
        "cannot be written, or no plan possible.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

template <typename T, typename Parse>
T parseChoice(const std::string &option, const std::string &text, Parse parse, const std::string &allowed)
{
    if (const auto value = parse(text))
        return *value;
    throw UsageError {utf8(FurrowCli::tr("%1 expects one of %2, not “%3”")
                               .arg(QString::fromStdString(option), QString::fromStdString(allowed),
                                    QString::fromStdString(text)))};
}

std::optional<double> widthOption(const Arguments &args, const std::string &option)
{
    const auto text = args.value(option);
    if (!text || *text == "auto")
        return std::nullopt;
    if (const auto number = parseNumber(*text))
        return number;
    throw UsageError {utf8(FurrowCli::tr("%1 expects metres or “auto”, not “%2”")
                               .arg(QString::fromStdString(option), QString::fromStdString(*text)))};
}

// --reference LON,LAT: degrees in the C locale, longitude first as in GeoJSON.
std::optional<Vec2> referenceOption(const Arguments &args)
{
    const auto text = args.value("--reference");
    if (!text)
        return std::nullopt;
    const std::size_t comma = text->find(',');
    if (comma != std::string::npos) {
        const auto longitude = parseNumber(text->substr(0, comma));
        const auto latitude = parseNumber(text->substr(comma + 1));
        if (longitude && latitude && std::isfinite(*longitude) && std::isfinite(*latitude))
            return Vec2(*longitude, *latitude);
    }
    throw UsageError {utf8(FurrowCli::tr("--reference expects LONGITUDE,LATITUDE in degrees, not “%1”")
                               .arg(QString::fromStdString(*text)))};
}

// How the --field file is read: its holes, the part of a multipolygon, the ISOXML partfield
// (--partfield N from 1, or the designator of one).
FieldFileChoice fieldFileChoice(const Arguments &args)
{
    FieldFileChoice choice;
    choice.holesAsObstacles = holesAsObstacles(args);
    choice.part = partOption(args);
    if (const auto partfield = args.value("--partfield")) {
        const bool position = !partfield->empty()
            && std::all_of(partfield->begin(), partfield->end(), [](char c) { return c >= '0' && c <= '9'; });
        if (partfield->empty())
            throw UsageError {utf8(FurrowCli::tr("--partfield expects a position from 1 or a partfield's designator"))};
        if (position) {
            const std::optional<int> n = args.integer("--partfield");
            if (*n < 1)
                throw UsageError {utf8(FurrowCli::tr("--partfield counts from 1, not %1").arg(*n))};
            choice.partfieldIndex = std::size_t(*n - 1);
        } else {
            choice.partfieldName = *partfield;
        }
    }
    return choice;
}

// Each file replaced whole or not at all; a path that cannot be written is the input's fault.
bool writeOutput(const std::string &path, const std::string &text)
{
    return !printProblems(writeFileAtomically(path, text), path);
}

} // namespace

int runPlan(const std::vector<std::string> &argv)
{
    std::set<std::string> options = machineOptions();
    for (const char *o : {"--field", "--method", "--headland", "--zones", "--start-node", "--continuous-turns",
                          "--return-turns", "--policy", "--direction", "--summary", "--path-csv", "--summary-csv",
                          "--pass-csv", "--cells-csv", "--cover-remainder", "--report-pdf", "--paper", "--isoxml", "--reference",
                          "--kml", "--geojson", "--shapefile", "--gpkg", "--boundary", "--boundary-margin", "--holes",
                          "--cell-directions", "--part", "--partfield"})
        options.insert(o);
    const Arguments args(argv, options, {"--help"});
    if (args.flag("--help")) {
        printHelp();
        return kExitOk;
    }
    if (args.positional().size() > 1)
        throw UsageError {utf8(FurrowCli::tr("plan takes one project file; got %1 files").arg(args.positional().size()))};

    Project project;
    const Preset fallback = findPreset(args.value("--preset").value_or("shieh1993")).value_or(shiehPreset());
    project.machine = fallback.machine;
    project.settings = fallback.settings;
    project.field = shiehHexagonField();
    bool haveField = false;
    if (!args.positional().empty()) {
        const std::string &file = args.positional().front();
        Loaded<Project> loaded = loadProject(file);
        if (printProblems(loaded.problems, file) || !loaded.ok())
            return kExitBadInput;
        project = *loaded.value;
        haveField = true;
        if (args.value("--preset")) {
            project.machine = fallback.machine;
            project.settings = fallback.settings;
        }
    }
    const std::optional<std::string> fieldFile = args.value("--field");
    for (const char *option : {"--part", "--partfield"})
        if (!fieldFile && args.value(option))
            throw UsageError {utf8(FurrowCli::tr("%1 chooses within the --field file; give --field FILE")
                                       .arg(QString::fromLatin1(option)))};
    if (fieldFile) {
        // Each option chooses within one kind of file; given for another, it would be ignored.
        const bool isoxml = fileExtension(*fieldFile) == ".xml";
        if (isoxml && args.value("--part"))
            throw UsageError {utf8(FurrowCli::tr("--part chooses a part of a multipolygon in a GeoJSON or GIS file; "
                                                 "an ISOXML file's partfield is chosen with --partfield"))};
        if (!isoxml && args.value("--partfield"))
            throw UsageError {utf8(FurrowCli::tr("--partfield chooses a partfield of an ISOXML file (.xml)"))};
        const Loaded<Field> loaded = loadField(*fieldFile, fieldFileChoice(args));
        if (printProblems(loaded.problems, *fieldFile) || !loaded.ok()) {
            printPartHint(loaded.problems);
            return kExitBadInput;
        }
        project.field = *loaded.value;
        haveField = true;
    }
    if (!haveField)
        throw UsageError {utf8(FurrowCli::tr("plan needs a field: give a project file or --field FILE"))};

    project.machine = machineFromArguments(args, "shieh1993", &project.machine);
    PlanSettings &s = project.settings;
    if (const auto v = args.value("--method"))
        s.method = parseChoice<Method>("--method", *v, parseMethod, allowedMethods());
    if (args.value("--headland")) {
        if (s.method == Method::Return)
            s.headlandWidth = widthOption(args, "--headland");
        else
            s.bandWidth = widthOption(args, "--headland");
    }
    if (const auto v = args.value("--zones")) {
        s.zones.clear();
        std::stringstream list(*v);
        std::string item;
        while (std::getline(list, item, ','))
            s.zones.push_back(parseChoice<ZoneMethod>("--zones", item, parseZoneMethod, allowedZoneMethods()));
    }
    if (const auto n = args.integer("--start-node"))
        s.startNode = *n;
    if (const auto v = args.value("--continuous-turns"))
        s.continuousTurns = parseChoice<ContinuousTurns>("--continuous-turns", *v, parseContinuousTurns, allowedContinuousTurns());
    if (const auto v = args.value("--return-turns"))
        s.returnTurns = parseChoice<ReturnTurns>("--return-turns", *v, parseReturnTurns, allowedReturnTurns());
    if (const auto v = args.value("--policy"))
        s.policy = parseChoice<TurnPolicy>("--policy", *v, parseTurnPolicy, allowedTurnPolicies());
    if (const auto v = args.value("--direction")) {
        if (*v == "edge")
            s.direction.mode = DrivingDirection::Mode::GuidingEdge;
        else if (*v == "auto")
            s.direction.mode = DrivingDirection::Mode::Auto;
        else if (const auto degreesValue = parseNumber(*v)) {
            s.direction.mode = DrivingDirection::Mode::Angle;
            s.direction.angle = radians(*degreesValue);
        } else {
            throw UsageError {utf8(FurrowCli::tr("--direction expects edge, auto or an angle in degrees, not “%1”")
                                       .arg(QString::fromStdString(*v)))};
        }
    }
    if (const auto v = args.value("--cover-remainder")) {
        if (*v != "yes" && *v != "no")
            throw UsageError {utf8(FurrowCli::tr("--cover-remainder expects yes or no, not “%1”").arg(QString::fromStdString(*v)))};
        s.coverRemainder = *v == "yes";
    }
    if (const auto v = args.value("--boundary"))
        s.boundary = parseChoice<BoundaryKind>("--boundary", *v, parseBoundaryKind, allowedBoundaryKinds());
    if (const auto margin = args.number("--boundary-margin"))
        s.boundaryMargin = *margin;
    if (const auto v = args.value("--cell-directions"))
        s.cellDirections = parseChoice<CellDirections>("--cell-directions", *v, parseCellDirections, allowedCellDirections());
    const std::optional<Vec2> reference = referenceOption(args);
    if (const auto v = args.value("--summary"); v && *v != "json")
        throw UsageError {utf8(FurrowCli::tr("--summary expects json, not “%1”").arg(QString::fromStdString(*v)))};

    const auto plan = planField(project.field, project.machine, project.settings);
    if (!plan.ok()) {
        printProblems(plan.error());
        return kExitBadInput;
    }
    printProblems(plan.value().warnings);
    if (const auto file = args.value("--path-csv"); file && !writeOutput(*file, pathCsv(plan.value())))
        return kExitBadInput;
    if (const auto file = args.value("--summary-csv")) {
        // The row is named as the window names the project; a bare field file by its stem.
        std::string name = !project.name.empty() ? project.name : project.field.name;
        if (name.empty() && args.value("--field"))
            name = fileStem(*args.value("--field"));
        if (!writeOutput(*file, summaryCsv({{name, planFigures(plan.value()), std::string()}})))
            return kExitBadInput;
    }
    if (const auto file = args.value("--pass-csv"); file && !writeOutput(*file, passTableCsv(plan.value())))
        return kExitBadInput;
    if (const auto file = args.value("--cells-csv")) {
        if (!writeOutput(*file, cellTableCsv(plan.value())))
            return kExitBadInput;
        // Not an error: the file is what the plan has, but a user who asked for cells hears why
        // there are none.
        if (plan.value().cells.empty())
            std::fprintf(stderr, "%s\n",
                         FurrowCli::tr("furrow-cli: %1: the field is convex and has no obstacles, so it is planned "
                                       "whole, without cells: the file holds the header only")
                             .arg(QString::fromStdString(*file))
                             .toUtf8()
                             .constData());
    }
    if (const auto directory = args.value("--isoxml")) {
        IsoxmlExportOptions isoxml;
        isoxml.referencePoint = reference;
        if (printProblems(writeIsoxml(*directory, plan.value(), isoxml), *directory))
            return kExitBadInput;
    }
    // GIS files: the same features in each format (io/gis_export.h).
    GisExportOptions gis;
    gis.referencePoint = reference;
    gis.name = project.name;
    for (const auto &[option, format] : {std::pair {"--kml", GisFormat::Kml}, std::pair {"--geojson", GisFormat::GeoJson},
                                         std::pair {"--shapefile", GisFormat::Shapefile},
                                         std::pair {"--gpkg", GisFormat::GeoPackage}})
        if (const auto file = args.value(option); file && printProblems(writeGisExport(format, *file, plan.value(), gis), *file))
            return kExitBadInput;
    if (const auto file = args.value("--report-pdf");
        file && !writeReportPdf(project, args.positional().empty() ? std::string() : args.positional().front(), *file,
                                args.value("--paper").value_or("a4")))
        return kExitBadInput;
    const bool writesFiles = args.value("--path-csv") || args.value("--summary-csv") || args.value("--pass-csv")
                          || args.value("--cells-csv") || args.value("--report-pdf")
                          || args.value("--isoxml") || args.value("--kml") || args.value("--geojson")
                          || args.value("--shapefile") || args.value("--gpkg");
    if (args.value("--summary") || !writesFiles)
        std::fputs(planSummaryJson(plan.value()).c_str(), stdout);
    return kExitOk;
}

} // namespace furrow::cli
