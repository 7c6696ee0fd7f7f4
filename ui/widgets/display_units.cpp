// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/display_units.h"

#include <QLocale>
#include <QSettings>

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

constexpr double kSquareMetresPerHectare = 10'000.0;
// Below a hectare, enough decimals for this many significant digits ("0.0870 ha"), as
// unworked corners of a few square metres must not read "0.00 ha".
constexpr int kSignificantDigitsBelowOneHectare = 3;
constexpr int kMostHectareDecimals = 6; // 0.01 m², the smallest area the figures show
constexpr int kHectareDecimals = 2;
// Square metres: whole ones, except below this, where the decimals still matter. [m²]
constexpr double kSquareMetresShownWithDecimals = 10.0;
constexpr int kSmallSquareMetreDecimals = 2;

std::optional<AreaUnit> &chosenAreaUnit()
{
    static std::optional<AreaUnit> unit;
    return unit;
}

int hectareDecimals(double hectares)
{
    if (!(hectares > 0.0) || hectares >= 1.0 || !std::isfinite(hectares))
        return kHectareDecimals;
    const int leadingZeros = -static_cast<int>(std::floor(std::log10(hectares))) - 1;
    return std::clamp(leadingZeros + kSignificantDigitsBelowOneHectare, kHectareDecimals, kMostHectareDecimals);
}

} // namespace

QString areaUnitCode(AreaUnit unit)
{
    switch (unit) {
    case AreaUnit::SquareMetres:
        return QStringLiteral("m2");
    case AreaUnit::Hectares:
        return QStringLiteral("ha");
    }
    return QStringLiteral("ha");
}

std::optional<AreaUnit> areaUnitFromCode(const QString &code)
{
    for (const AreaUnit unit : {AreaUnit::SquareMetres, AreaUnit::Hectares})
        if (code == areaUnitCode(unit))
            return unit;
    return std::nullopt;
}

QString areaUnitName(AreaUnit unit)
{
    switch (unit) {
    case AreaUnit::SquareMetres:
        return DisplayUnits::tr("square metres (m²)");
    case AreaUnit::Hectares:
        return DisplayUnits::tr("hectares (ha)");
    }
    return {};
}

AreaUnit areaUnit()
{
    std::optional<AreaUnit> &chosen = chosenAreaUnit();
    if (!chosen)
        chosen = areaUnitFromCode(QSettings().value(QLatin1String(kAreaUnitSettingsKey)).toString())
                     .value_or(kDefaultAreaUnit);
    return *chosen;
}

void setAreaUnit(AreaUnit unit)
{
    const AreaUnit before = areaUnit();
    chosenAreaUnit() = unit;
    if (unit != before)
        emit DisplayUnits::instance()->areaUnitChanged(unit);
}

QString areaText(double squareMetres, AreaUnit unit, const QLocale &locale)
{
    if (unit == AreaUnit::Hectares) {
        const double hectares = squareMetres / kSquareMetresPerHectare;
        return DisplayUnits::tr("%1 ha").arg(locale.toString(hectares, 'f', hectareDecimals(hectares)));
    }
    const int decimals = std::abs(squareMetres) < kSquareMetresShownWithDecimals ? kSmallSquareMetreDecimals : 0;
    return DisplayUnits::tr("%1 m²").arg(locale.toString(squareMetres, 'f', decimals));
}

QString areaText(double squareMetres, const QLocale &locale) { return areaText(squareMetres, areaUnit(), locale); }

DisplayUnits *DisplayUnits::instance()
{
    // Lives as long as the program: views connect to it, whatever their order of teardown.
    static DisplayUnits units;
    return &units;
}

} // namespace furrow
