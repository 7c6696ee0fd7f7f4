// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli import FILE -o FIELD.furrow: a field from a GIS vector file made into a project.
// Argument parsing and output only; the reading is core's (io/gis_import.h).
#include "cli_common.h"

#include "io/gis_import.h"
#include "io/project_file.h"
#include "model/presets.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>
#include <cstdio>

namespace furrow::cli {

namespace {

constexpr double kSquareMetresPerHectare = 10'000.0;

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

void printImportHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli import FILE [OPTIONS] -o FIELD.furrow\n"
        "\n"
        "Reads a field from a GIS vector file through GDAL/OGR: Shapefile (.shp), GeoPackage\n"
        "(.gpkg), KML, GML or GeoJSON, in any coordinate reference system, and writes it as\n"
        "a project with the default machine and plan (the Shieh 1993 preset). A layer that\n"
        "does not say its coordinate reference system is refused. A boundary recorded by GPS\n"
        "is simplified; when its dents are within the convex tolerance, its convex hull is\n"
        "planned and the area that adds is reported; deeper dents are the field's own and\n"
        "kept (a field that is not convex is planned on convex cells). A polygon's holes\n"
        "are its obstacles. Each part of a multipolygon is a field of its own: choose one\n"
        "with --part (without it, a multipolygon of several parts is refused).\n"
        "\n"
        "  --list                 print the layers and their polygon features; write nothing\n"
        "  --layer NAME           the layer holding the field\n"
        "  --feature N            the feature in that layer, counted from 1 as --list shows\n"
        "                         (default: the only polygon of the layer or the file)\n"
        "  --part N               the part of a multipolygon feature, counted from 1 as\n"
        "                         --list shows\n"
        "  --simplify M           simplify the boundary within M metres (default 0.1; 0 keeps\n"
        "                         every corner)\n"
        "  --convex-tolerance M   plan the convex hull over dents up to M metres deep\n"
        "                         (default 0.5; 0 keeps every dent)\n"
        "  --holes obstacles|refuse  a polygon's holes become the field's obstacles, planned\n"
        "                         around (default), or refuse the feature\n"
        "  -o, --output FILE      the project to write (written atomically)\n"
        "  --help                 show this help\n"
        "\n"
        "Exit status: 0 success, 2 when the file, the feature or an option is refused.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

// A non-negative length option; UsageError otherwise.
double tolerance(const Arguments &arguments, const std::string &option, double fallback)
{
    const std::optional<double> value = arguments.number(option);
    if (!value)
        return fallback;
    if (!std::isfinite(*value) || *value < 0.0)
        throw UsageError {utf8(FurrowCli::tr("%1 expects a length of 0 m or more, not %2")
                                   .arg(QString::fromStdString(option), QString::number(*value)))};
    return *value;
}

QString displayName(const std::string &name)
{
    return name.empty() ? FurrowCli::tr("without a name") : FurrowCli::tr("“%1”").arg(QString::fromStdString(name));
}

void printListing(const GisContents &contents)
{
    const QLocale locale;
    for (const GisLayer &layer : contents.layers) {
        const QString crs = layer.crs.empty() ? FurrowCli::tr("no coordinate reference system")
                                              : QString::fromStdString(layer.crs);
        const QString heading = FurrowCli::tr("layer “%1” (%2): %n polygons", nullptr, int(layer.polygons.size()))
                                    .arg(QString::fromStdString(layer.name), crs);
        std::printf("%s\n", heading.toUtf8().constData());
        for (const GisFeature &f : layer.polygons) {
            const QString area = f.area ? FurrowCli::tr("%1 ha").arg(locale.toString(*f.area / kSquareMetresPerHectare, 'f', 2))
                                        : FurrowCli::tr("area unknown");
            const QString line = FurrowCli::tr("  feature %1: %2, %3, %4 corners, %5")
                                     .arg(f.featureIndex + 1)
                                     .arg(displayName(f.name), QString::fromStdString(f.geometryType))
                                     .arg(f.corners)
                                     .arg(area);
            std::printf("%s\n", line.toUtf8().constData());
            for (const GisPart &part : f.partList) {
                const QString partArea = part.area
                    ? FurrowCli::tr("%1 ha").arg(locale.toString(*part.area / kSquareMetresPerHectare, 'f', 2))
                    : FurrowCli::tr("area unknown");
                const QString partLine = FurrowCli::tr("    part %1 of %2: %3 corners, %4")
                                             .arg(part.partIndex + 1)
                                             .arg(f.parts)
                                             .arg(part.corners)
                                             .arg(partArea);
                std::printf("%s\n", partLine.toUtf8().constData());
            }
        }
    }
    if (contents.truncated) {
        const QString note = FurrowCli::tr("(only the first %1 polygons are listed)").arg(kMaximumListedPolygons);
        std::printf("%s\n", note.toUtf8().constData());
    }
}

} // namespace

int runImport(const std::vector<std::string> &args)
{
    // "-o" is the short form of --output, as compilers and GDAL's tools take it.
    std::vector<std::string> expanded = args;
    for (std::string &arg : expanded)
        if (arg == "-o")
            arg = "--output";
    const Arguments arguments(expanded, {"--layer", "--feature", "--part", "--simplify", "--convex-tolerance", "--output", "--holes"},
                              {"--help", "--list"});
    if (arguments.flag("--help")) {
        printImportHelp();
        return kExitOk;
    }
    if (arguments.positional().size() != 1)
        throw UsageError {utf8(FurrowCli::tr("import needs one GIS file; try furrow-cli import --help"))};
    const std::string file = arguments.positional().front();

    if (arguments.flag("--list")) {
        const Loaded<GisContents> contents = listGisFile(file);
        if (printProblems(contents.problems, file) || !contents.ok())
            return kExitBadInput;
        printListing(*contents.value);
        std::fflush(stdout);
        return kExitOk;
    }

    const std::optional<std::string> output = arguments.value("--output");
    if (!output || output->empty())
        throw UsageError {utf8(FurrowCli::tr("import needs the project to write: -o FIELD.furrow"))};
    GisChoice choice;
    choice.layer = arguments.value("--layer").value_or(std::string());
    if (const std::optional<int> feature = arguments.integer("--feature")) {
        if (*feature < 1)
            throw UsageError {utf8(FurrowCli::tr("--feature counts from 1, not %1").arg(*feature))};
        choice.featureIndex = *feature - 1;
    }
    choice.part = partOption(arguments);
    choice.holesAsObstacles = holesAsObstacles(arguments);
    choice.cleanup.simplifyTolerance = tolerance(arguments, "--simplify", kDefaultSimplifyTolerance);
    choice.cleanup.convexTolerance = tolerance(arguments, "--convex-tolerance", kDefaultConvexTolerance);

    const GisImport imported = importGisField(file, choice);
    const bool refused = printProblems(imported.problems, file) || !imported.ok();
    if (refused) {
        printPartHint(imported.problems);
        QString what = QString::fromStdString(file);
        if (imported.feature)
            what = FurrowCli::tr("%1, layer “%2”, feature %3 (%4)")
                       .arg(what, QString::fromStdString(imported.feature->layer))
                       .arg(imported.feature->featureIndex + 1)
                       .arg(displayName(imported.feature->name));
        const QString line = FurrowCli::tr("furrow-cli: %1: not imported").arg(what);
        std::fprintf(stderr, "%s\n", line.toUtf8().constData());
        return kExitBadInput;
    }

    const Preset preset = shiehPreset();
    Project project;
    project.name = imported.field->name;
    project.field = *imported.field;
    project.machine = preset.machine;
    project.settings = preset.settings;
    if (printProblems(saveProject(project, *output), *output))
        return kExitBadInput;

    const QLocale locale;
    const QString area = locale.toString(project.field.area() / kSquareMetresPerHectare, 'f', 2);
    const QString done = imported.part
        ? FurrowCli::tr("%1: layer “%2”, feature %3, part %4 of %5 (%6): %7 corners, %8 ha written to %9")
              .arg(QString::fromStdString(file), QString::fromStdString(imported.feature->layer))
              .arg(imported.feature->featureIndex + 1)
              .arg(*imported.part + 1)
              .arg(imported.feature->parts)
              .arg(displayName(imported.feature->name))
              .arg(project.field.boundary.size())
              .arg(area, QString::fromStdString(*output))
        : FurrowCli::tr("%1: layer “%2”, feature %3 (%4): %5 corners, %6 ha written to %7")
              .arg(QString::fromStdString(file), QString::fromStdString(imported.feature->layer))
              .arg(imported.feature->featureIndex + 1)
              .arg(displayName(imported.feature->name))
              .arg(project.field.boundary.size())
              .arg(area, QString::fromStdString(*output));
    std::printf("%s\n", done.toUtf8().constData());
    std::fflush(stdout);
    return kExitOk;
}

} // namespace furrow::cli
