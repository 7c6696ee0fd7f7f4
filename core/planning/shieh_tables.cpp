// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/shieh_tables.h"

namespace furrow {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;

// The paper prints lengths in mm (Table 2 says metres; they are mm: net time x 900 mm/s).
ShiehFigures figures(double netTime, double turningTime, double netPathMm, double turningPathMm)
{
    return {netTime, turningTime, netPathMm / kMillimetresPerMetre, turningPathMm / kMillimetresPerMetre};
}

constexpr ZoneMethod G = ZoneMethod::Gathering;
constexpr ZoneMethod C = ZoneMethod::Casting;

} // namespace

const std::vector<ShiehTable1Row> &shiehTable1()
{
    // Examples 1 and 2 lost a digit of the net path (4 438 2xx and 4 439 0xx mm): taken at
    // the middle of their range.
    static const std::vector<ShiehTable1Row> rows {
        {1, 1, 21.0, figures(4931.0, 803.0, 4438250.0, 407575.0), ShiehCounts {7, 25, 24}},
        {2, 2, 21.0, figures(4932.0, 836.0, 4439050.0, 427383.0), std::nullopt},
        {3, 3, 21.0, figures(4938.0, 885.0, 4444183.0, 457457.0), std::nullopt},
        {4, 1, 15.0, figures(4920.0, 694.0, 4428716.0, 342602.0), ShiehCounts {5, 30, 29}},
        {5, 1, 27.0, figures(4927.0, 919.0, 4434353.0, 477147.0), ShiehCounts {9, 21, 20}},
    };
    return rows;
}

const std::vector<ShiehTable2Row> &shiehTable2()
{
    static const std::vector<ShiehTable2Row> rows {
        {6, {C, G, C}, 12.0, 1, figures(5726.0, 829.0, 5153100.0, 567085.0)},
        {8, {C, G, C}, 12.0, 2, figures(5266.0, 1479.0, 5153100.0, 1121627.0)},
        {9, {G, C, G, C}, 12.0, 1, figures(5726.0, 737.0, 4905100.0, 484669.0)},
        {10, {G, C}, 12.0, 1, figures(5450.0, 958.0, 4905100.0, 1026526.0)},
        {11, {G}, 12.0, 1, figures(5175.0, 1329.0, 4657100.0, 1026526.0)},
        {12, {G}, 18.0, 1, figures(5195.0, 1010.0, 4675500.0, 802912.0)},
        {13, {G}, 24.0, 1, figures(5215.0, 925.0, 4693900.0, 627297.0)},
    };
    return rows;
}

Field shiehRectangleField()
{
    Field field;
    field.name = "Shieh 1993, Table 2 rectangle";
    field.boundary = {{25.0, 25.0}, {205.0, 25.0}, {205.0, 145.0}, {25.0, 145.0}};
    return field;
}

PlanSettings shiehTable2Settings(const ShiehTable2Row &row)
{
    PlanSettings settings;
    settings.method = Method::Return;
    settings.zones = row.zones;
    settings.headlandWidth = row.headlandWidth;
    settings.startNode = row.startNode;
    return settings;
}

} // namespace furrow
