// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

#include <optional>

class QLocale;

namespace furrow {

/// The unit areas are shown in (the preference "preferences/areaUnit"). Files and core
/// always hold square metres; this is only how people read them.
enum class AreaUnit {
    SquareMetres,
    Hectares,
};

/// The QSettings key of the area unit, whose values are areaUnitCode()'s.
inline constexpr char kAreaUnitSettingsKey[] = "preferences/areaUnit";
inline constexpr AreaUnit kDefaultAreaUnit = AreaUnit::Hectares;

/// "m2" or "ha": the unit in settings.
QString areaUnitCode(AreaUnit unit);
/// The unit of a code; nothing for a code that names none (a hand-edited settings file).
std::optional<AreaUnit> areaUnitFromCode(const QString &code);
/// "square metres (m²)", for people.
QString areaUnitName(AreaUnit unit);

/// The unit areas are shown in now: the one last given to setAreaUnit(), else the one in
/// QSettings (read once), else kDefaultAreaUnit.
AreaUnit areaUnit();
/// Shows areas in `unit` from now on (it does not write QSettings: the preferences do) and
/// tells DisplayUnits::instance()'s listeners when the unit changes.
void setAreaUnit(AreaUnit unit);

/// "1.33 ha", "0.0870 ha", "13,300 m²", "4.25 m²": an area in square metres, in `unit`.
QString areaText(double squareMetres, AreaUnit unit, const QLocale &locale);
/// The same in areaUnit().
QString areaText(double squareMetres, const QLocale &locale);

/// Announces changes of the display units, so that what shows an area redraws it.
class DisplayUnits : public QObject {
    Q_OBJECT

public:
    static DisplayUnits *instance();

signals:
    void areaUnitChanged(furrow::AreaUnit unit);

private:
    DisplayUnits() = default;
};

} // namespace furrow
