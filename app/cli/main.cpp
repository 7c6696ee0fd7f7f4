// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli: Furrow without a display. Argument parsing and output only; every
// computation is a call into core/.
#include "cli_common.h"
#include "report_output.h"

#include <QCoreApplication>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

void printHelp()
{
    const QString help = furrow::cli::FurrowCli::tr(
        "Usage: furrow-cli COMMAND [OPTIONS]\n"
        "\n"
        "Plans the tillage path of a tractor in a field (Shieh 1993, Trendafilov 2018).\n"
        "\n"
        "Commands:\n"
        "  validate FILE...   check fields (.csv .geojson .shp .gpkg .kml .gml .xml) and projects\n"
        "                     (.furrow); prints every problem and exits 2 if any file has an error\n"
        "  turns              CSV of every headland turn over a range of headland angles\n"
        "                     (furrow-cli turns --help)\n"
        "  plan               plan the path over a field (furrow-cli plan --help)\n"
        "  import FILE        a field from a GIS file (Shapefile, GeoPackage, KML, GML,\n"
        "                     GeoJSON) as a project (furrow-cli import --help)\n"
        "  batch FILE...      plan many projects or fields at once into one summary CSV\n"
        "                     (furrow-cli batch --help)\n"
        "\n"
        "Options:\n"
        "  --help             show this help\n"
        "  --version          show the version\n"
        "\n"
        "Exit status: 0 success, 2 invalid input, 1 other failure.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

} // namespace

int main(int argc, char *argv[])
{
    // A QApplication only for a command that paints (a PDF report); the rest need no display.
    const std::unique_ptr<QCoreApplication> app = furrow::cli::makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("furrow-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(FURROW_VERSION));

    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i)
        args.emplace_back(argv[i]);
    if (args.empty()) {
        printHelp();
        return furrow::cli::kExitBadInput;
    }
    const std::string command = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
        if (command == "--help" || command == "-h" || command == "help") {
            printHelp();
            return furrow::cli::kExitOk;
        }
        if (command == "--version") {
            std::printf("furrow-cli %s\n", FURROW_VERSION);
            return furrow::cli::kExitOk;
        }
        if (command == "validate")
            return furrow::cli::runValidate(rest);
        if (command == "turns")
            return furrow::cli::runTurns(rest);
        if (command == "plan")
            return furrow::cli::runPlan(rest);
        if (command == "import")
            return furrow::cli::runImport(rest);
        if (command == "batch")
            return furrow::cli::runBatch(rest);
        throw furrow::cli::UsageError {
            furrow::cli::FurrowCli::tr("unknown command “%1”; try furrow-cli --help").arg(QString::fromStdString(command)).toUtf8().toStdString()};
    } catch (const furrow::cli::UsageError &error) {
        std::fprintf(stderr, "furrow-cli: %s\n", error.message.c_str());
        return furrow::cli::kExitBadInput;
    } catch (const std::exception &error) {
        std::fprintf(stderr, "furrow-cli: %s\n", error.what());
        return furrow::cli::kExitFailure;
    }
}
