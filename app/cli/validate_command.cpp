// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli validate FILE...: reads each file as Furrow would open it and reports every
// problem; the reading and checking are core's (io/field_import.h openFile).
#include "cli_common.h"

#include "io/field_import.h"

#include <QCoreApplication>
#include <QLocale>

#include <cstdio>

namespace furrow::cli {

namespace {

constexpr double kSquareMetresPerHectare = 10'000.0;

void printValidateHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli validate FILE...\n"
        "\n"
        "Checks field files (.csv with x,y in metres; .geojson or .json in WGS 84 longitude/\n"
        "latitude; .shp, .gpkg, .kml, .gml with one polygon; ISOXML TASKDATA.XML) and\n"
        "projects (.furrow). Every problem is printed to standard error as\n"
        "FILE:LINE:COLUMN at JSON-PATH: error|warning: MESSAGE; a valid file gets a line\n"
        "FILE: OK (field NAME, N corners, AREA ha) on standard output.\n"
        "\n"
        "Options:\n"
        "  --help   show this help\n"
        "\n"
        "Exit status: 0 when every file is valid (warnings allowed), 2 when any file has an error.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

} // namespace

int runValidate(const std::vector<std::string> &args)
{
    const Arguments arguments(args, {}, {"--help"});
    if (arguments.flag("--help")) {
        printValidateHelp();
        return kExitOk;
    }
    if (arguments.positional().empty())
        throw UsageError {FurrowCli::tr("validate needs at least one file; try furrow-cli validate --help").toUtf8().toStdString()};

    const QLocale locale;
    bool anyError = false;
    for (const std::string &path : arguments.positional()) {
        const Loaded<Project> loaded = openFile(path);
        const bool error = printProblems(loaded.problems, path) || !loaded.ok();
        anyError = anyError || error;
        if (error)
            continue;
        const Field &field = loaded.value->field;
        const QString name = field.name.empty() ? FurrowCli::tr("without a name") : QString::fromStdString(field.name);
        const QString line = FurrowCli::tr("%1: OK (field %2, %3 corners, %4 ha)")
                                 .arg(QString::fromStdString(path), name)
                                 .arg(field.boundary.size())
                                 .arg(locale.toString(field.area() / kSquareMetresPerHectare, 'f', 2));
        std::printf("%s\n", line.toUtf8().constData());
    }
    std::fflush(stdout);
    return anyError ? kExitBadInput : kExitOk;
}

} // namespace furrow::cli
