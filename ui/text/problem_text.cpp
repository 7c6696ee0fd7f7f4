// SPDX-License-Identifier: GPL-3.0-or-later
#include "text/problem_text.h"

#include "model/machine.h"

#include <QLocale>

#include <cmath>

namespace furrow {

namespace {

bool endsWith(const std::string &text, const char *suffix)
{
    const std::string s(suffix);
    return text.size() >= s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0;
}

// A parameter's value in the unit people use for it, with that unit.
QString valueWithUnit(const std::string &subject, double value)
{
    const QLocale locale;
    // Speeds are m/s inside and in files; people read km/h.
    if (endsWith(subject, "_mps"))
        return ProblemText::tr("%1 km/h").arg(locale.toString(toKmh(value), 'g', 6));
    if (endsWith(subject, "_s"))
        return ProblemText::tr("%1 s").arg(locale.toString(value, 'g', 6));
    if (endsWith(subject, "_deg"))
        return ProblemText::tr("%1°").arg(locale.toString(value, 'g', 6));
    if (endsWith(subject, "_m"))
        return ProblemText::tr("%1 m").arg(locale.toString(value, 'g', 6));
    return locale.toString(value, 'g', 6);
}

double valueAt(const Problem &p, std::size_t i) { return i < p.values.size() ? p.values[i] : 0.0; }

QString vertex(int index) { return QString::number(index + 1); }

// A turn named as in files ("oblong_pear"), as people call it.
QString turnLabel(const std::string &key)
{
    struct Label { const char *key; const char *text; };
    static const Label labels[] = {
        {"u", QT_TRANSLATE_NOOP("ProblemText", "U turn")},
        {"reverse", QT_TRANSLATE_NOOP("ProblemText", "reverse (▽) turn")},
        {"figure8", QT_TRANSLATE_NOOP("ProblemText", "figure-8 turn")},
        {"omega", QT_TRANSLATE_NOOP("ProblemText", "Ω turn")},
        {"l", QT_TRANSLATE_NOOP("ProblemText", "L turn")},
        {"delta", QT_TRANSLATE_NOOP("ProblemText", "Δ turn")},
        {"alpha", QT_TRANSLATE_NOOP("ProblemText", "α turn")},
        {"outer_corner", QT_TRANSLATE_NOOP("ProblemText", "outer-corner turn")},
        {"oblong_pear", QT_TRANSLATE_NOOP("ProblemText", "oblong pear-shaped turn")},
        {"shortened_pear", QT_TRANSLATE_NOOP("ProblemText", "shortened pear-shaped turn")},
        {"eight", QT_TRANSLATE_NOOP("ProblemText", "eight-shaped turn")},
        {"keyhole", QT_TRANSLATE_NOOP("ProblemText", "keyhole turn")},
    };
    for (const Label &label : labels)
        if (key == label.key)
            return ProblemText::tr(label.text);
    return ProblemText::tr("“%1” turn").arg(QString::fromStdString(key));
}

} // namespace

QString ProblemText::turnName(const std::string &key) { return turnLabel(key); }

QString ProblemText::parameterLabel(const std::string &subject)
{
    struct Label { const char *key; const char *text; };
    static const Label labels[] = {
        {"tractor_length_m", QT_TR_NOOP("tractor length")},
        {"tractor_width_m", QT_TR_NOOP("tractor width")},
        {"forward_speed_mps", QT_TR_NOOP("forward (working) speed")},
        {"reverse_speed_mps", QT_TR_NOOP("reverse speed")},
        {"turning_speed_mps", QT_TR_NOOP("turning speed")},
        {"gear_shift_time_s", QT_TR_NOOP("gear-shift time")},
        {"unworked_setup_time_s", QT_TR_NOOP("set-up time per unworked place")},
        {"turning_radius_m", QT_TR_NOOP("turning radius")},
        {"implement_width_m", QT_TR_NOOP("implement width")},
        {"pass_spacing_m", QT_TR_NOOP("pass spacing")},
        {"implement_offset_m", QT_TR_NOOP("implement-to-tractor distance")},
        {"kinematic_length_m", QT_TR_NOOP("kinematic length")},
        {"curve_speed_mps", QT_TR_NOOP("speed on the curved parts of a turn")},
        {"straight_speed_mps", QT_TR_NOOP("speed on the straight parts of a turn")},
        {"headland_width_m", QT_TR_NOOP("headland width")},
        {"band_width_m", QT_TR_NOOP("band width")},
        {"boundary_margin_m", QT_TR_NOOP("boundary margin")},
        {"boundary", QT_TR_NOOP("boundary (hard or soft)")},
        {"direction_deg", QT_TR_NOOP("driving direction")},
        {"start_node", QT_TR_NOOP("start node")},
        {"zones", QT_TR_NOOP("zones")},
        {"alpha_deg", QT_TR_NOOP("headland angle α")},
        {"exterior_angle_deg", QT_TR_NOOP("exterior angle of the corner")},
        {"turn_offset_m", QT_TR_NOOP("offset between the pass ends")},
    };
    for (const Label &label : labels)
        if (subject == label.key)
            return tr(label.text);
    return QString::fromStdString(subject);
}

QString ProblemText::message(const Problem &p)
{
    const QLocale locale;
    const QString what = parameterLabel(p.subject);
    const QString detail = QString::fromStdString(p.detail);
    switch (p.code) {
    case ProblemCode::FieldTooFewVertices:
        return tr("The field boundary needs at least 3 different corners; it has %n.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::FieldCoordinateNotFinite:
        return tr("Corner %1 of the field has a coordinate that is not a number.").arg(vertex(p.index));
    case ProblemCode::FieldRepeatedVertex:
        return tr("Corner %1 of the field is the same point as corner %2; remove one of them.")
            .arg(vertex(p.index), vertex(p.otherIndex));
    case ProblemCode::FieldSelfIntersection:
        return tr("The field boundary crosses itself: the edge from corner %1 meets the edge from corner %2.")
            .arg(vertex(p.index), vertex(p.otherIndex));
    case ProblemCode::FieldZeroArea:
        return tr("The field has no area to work (%1 m²): its corners lie on one line or too close together.")
            .arg(locale.toString(valueAt(p, 0), 'g', 3));
    case ProblemCode::FieldNotConvex:
        return tr("The field is not convex: the boundary turns the wrong way at corner %1. "
                  "It is planned on convex cells joined by transits.").arg(vertex(p.index));
    case ProblemCode::FieldTooLarge:
        return tr("The field is %1 km across, more than the %2 km a field can be; are the coordinates in metres?")
            .arg(locale.toString(valueAt(p, 0) / 1000.0, 'f', 1), locale.toString(valueAt(p, 1) / 1000.0, 'f', 0));
    case ProblemCode::ParameterNotFinite:
        return tr("The %1 is not a number.").arg(what);
    case ProblemCode::ParameterNotPositive:
        return tr("The %1 must be greater than zero; it is %2.").arg(what, valueWithUnit(p.subject, valueAt(p, 0)));
    case ProblemCode::ParameterNegative:
        return tr("The %1 cannot be negative; it is %2.").arg(what, valueWithUnit(p.subject, valueAt(p, 0)));
    case ProblemCode::ParameterTooLarge:
        return tr("The %1 of %2 is more than the largest sensible value, %3.")
            .arg(what, valueWithUnit(p.subject, valueAt(p, 0)), valueWithUnit(p.subject, valueAt(p, 1)));
    case ProblemCode::SpacingWiderThanImplement:
        return tr("The pass spacing (%1) is wider than the implement (%2): strips between the passes would stay unworked.")
            .arg(valueWithUnit("_m", valueAt(p, 0)), valueWithUnit("_m", valueAt(p, 1)));
    case ProblemCode::TrailedWithoutKinematicLength:
        return tr("A trailed implement needs a kinematic length greater than zero.");
    case ProblemCode::ZonesEmpty:
        return tr("The plan needs at least one zone.");
    case ProblemCode::StartNodeOutOfRange:
        if (valueAt(p, 1) < 0)
            return tr("The start node must be 1 or more; it is %1.").arg(int(valueAt(p, 0)));
        return tr("The start node is %1, but the field has only %2 corners.").arg(int(valueAt(p, 0))).arg(int(valueAt(p, 1)));
    case ProblemCode::FileUnreadable:
        return tr("The file cannot be read: %1.").arg(detail);
    case ProblemCode::FileWriteFailed:
        return tr("The file cannot be written: %1.").arg(detail);
    case ProblemCode::FileEmpty:
        return tr("The file is empty.");
    case ProblemCode::FileTooLarge:
        return tr("The file is %1 MB, more than the %2 MB a field or project file can be.")
            .arg(locale.toString(valueAt(p, 0) / 1e6, 'f', 1), locale.toString(valueAt(p, 1) / 1e6, 'f', 0));
    case ProblemCode::FileFormatUnknown:
        return tr("Furrow does not know files of type “%1”; use .furrow, .csv, .geojson, a GIS file (.shp, .gpkg, .kml, "
                  ".gml) or ISOXML (.xml).").arg(detail);
    case ProblemCode::JsonSyntax:
        return tr("This is not valid JSON: %1.").arg(detail);
    case ProblemCode::JsonWrongType:
        return tr("Expected %1 here.").arg(detail);
    case ProblemCode::JsonMissingKey:
        return tr("The key “%1” is missing.").arg(QString::fromStdString(p.subject));
    case ProblemCode::JsonUnknownValue:
        return tr("“%1” is not allowed here; use one of: %2.").arg(detail, QString::fromStdString(p.subject));
    case ProblemCode::SchemaVersionMissing:
        return tr("The file does not say which version of the Furrow format it uses (key “schema_version”).");
    case ProblemCode::SchemaVersionUnsupported:
        return tr("The file uses version %1 of the Furrow format; this Furrow reads up to version %2. "
                  "Open it with a newer Furrow.").arg(locale.toString(valueAt(p, 0), 'g', 6)).arg(int(valueAt(p, 1)));
    case ProblemCode::CsvBadNumber:
        return tr("“%1” is not a number; expected x and y in metres.").arg(detail);
    case ProblemCode::CsvWrongColumnCount:
        return tr("Expected 2 values (x,y in metres); found %n.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::CsvNoVertices:
        return tr("The file holds no corners; expected lines of x,y in metres.");
    case ProblemCode::GeoJsonUnsupportedType:
        return tr("GeoJSON type “%1” cannot be a field; expected a Polygon, a Feature or a FeatureCollection.").arg(detail);
    case ProblemCode::GeoJsonCoordinateOutOfRange: {
        // No group separators: "360,175" would read as a decimal in half the world.
        QLocale plain = locale;
        plain.setNumberOptions(QLocale::OmitGroupSeparator);
        return tr("Longitude %1, latitude %2 is not a place on Earth; expected WGS 84 degrees, longitude first.")
            .arg(plain.toString(valueAt(p, 0), 'g', 10), plain.toString(valueAt(p, 1), 'g', 10));
    }
    case ProblemCode::GeoJsonHoles:
        return tr("The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.", nullptr,
                  int(valueAt(p, 0)));
    case ProblemCode::GeoJsonMultiPolygon:
    case ProblemCode::GisMultiPolygon:
        return tr("The feature is a multipolygon of %n separate parts; a plan covers one part: choose the part "
                  "(1 to %n) to read as the field.",
                  nullptr, int(valueAt(p, 0)));
    case ProblemCode::MultiPolygonPartNotFound:
        return tr("There is no part %1: the feature has %n parts.", nullptr, int(valueAt(p, 0))).arg(p.index + 1);
    case ProblemCode::GeoJsonSeveralPolygons:
        return tr("The file holds %n polygons; the first one was taken as the field.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::ProjectionFailed:
        return tr("The coordinates could not be projected to a local plane: %1.").arg(detail);
    case ProblemCode::JsonDuplicateKey:
        return tr("The key “%1” appears twice; keep one of them.").arg(QString::fromStdString(p.subject));
    case ProblemCode::JsonUnknownKey:
        return tr("The key “%1” is not known here and was ignored; check its spelling.")
            .arg(QString::fromStdString(p.subject));
    case ProblemCode::JsonNumberOutOfRange:
        return tr("The number %1 is too large or too small to use.").arg(detail);
    case ProblemCode::JsonTooDeep:
        return tr("The file nests deeper than %1 levels; it is not a field or project file.").arg(int(valueAt(p, 0)));
    case ProblemCode::JsonTooManyValues:
        return tr("The file holds more than %1 values; it is too large to be a field or project file.")
            .arg(locale.toString(valueAt(p, 0), 'f', 0));
    case ProblemCode::SchemaVersionUnknown:
        return tr("The file says it uses version %1 of the Furrow format, which does not exist; "
                  "expected a whole number from 1.").arg(locale.toString(valueAt(p, 0), 'g', 6));
    case ProblemCode::TooManyVertices:
        return tr("The field has %1 corners, more than the %2 Furrow can plan; simplify the boundary.")
            .arg(locale.toString(valueAt(p, 0), 'f', 0), locale.toString(valueAt(p, 1), 'f', 0));
    case ProblemCode::TooManyProblems:
        return tr("Reading stopped after %n problems.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::GeoJsonNoPolygon:
        return tr("The GeoJSON file holds no polygon; a field needs a Polygon or MultiPolygon.");
    case ProblemCode::XmlSyntax:
        return tr("This is not valid XML: %1.").arg(detail);
    case ProblemCode::IsoxmlNotTaskData:
        return tr("The XML file holds “%1”, not ISOXML task data (ISO11783_TaskData).").arg(detail);
    case ProblemCode::IsoxmlNoPartfield:
        return tr("The ISOXML task data holds no partfield (PFD).");
    case ProblemCode::IsoxmlPartfieldNotFound:
        if (!p.subject.empty())
            return tr("No partfield is called “%1”; the file holds %n partfields.", nullptr, int(valueAt(p, 1)))
                .arg(QString::fromStdString(p.subject));
        return tr("There is no partfield %1; the file holds %n partfields.", nullptr, int(valueAt(p, 1)))
            .arg(int(valueAt(p, 0)));
    case ProblemCode::IsoxmlSeveralPartfields:
        return tr("The file holds %n partfields; the first one, “%1”, was taken as the field.", nullptr,
                  int(valueAt(p, 0)))
            .arg(detail);
    case ProblemCode::IsoxmlNoBoundary:
        return tr("The partfield “%1” has no boundary (a PLN of type 1 with an outer line string).")
            .arg(QString::fromStdString(p.subject));
    case ProblemCode::IsoxmlSeveralBoundaries:
        return tr("The partfield's boundary has %n separate parts; Furrow plans a field of one part only.", nullptr,
                  int(valueAt(p, 0)));
    case ProblemCode::IsoxmlHoles:
        return tr("The partfield's boundary has a hole (a line string of type 2), which was not to be read: read "
                  "holes and obstacles to plan around it as an obstacle.");
    case ProblemCode::IsoxmlBadAttribute:
        if (detail.isEmpty())
            return tr("The attribute %1 is missing.").arg(QString::fromStdString(p.subject));
        return tr("The attribute %1 is “%2”, not a valid value; a point needs its latitude (C) and longitude (D) "
                  "in degrees.").arg(QString::fromStdString(p.subject), detail);
    case ProblemCode::ExportNeedsGeoReference:
        return tr("%1 needs longitude and latitude, but this field is drawn in local metres; give a reference "
                  "point (longitude, latitude) for its origin.").arg(detail);
    case ProblemCode::GisUnreadable:
        return tr("The file cannot be read as a GIS vector file (Shapefile, GeoPackage, KML, GML, GeoJSON): %1.")
            .arg(detail);
    case ProblemCode::GisNoPolygon:
        if (!p.subject.empty())
            return tr("The layer “%1” holds no polygon; a field needs one.").arg(QString::fromStdString(p.subject));
        return tr("The file holds no polygon; a field needs one.");
    case ProblemCode::GisSeveralPolygons:
        if (!p.subject.empty())
            return tr("The layer “%1” holds %n polygons; choose the feature to import.", nullptr, int(valueAt(p, 0)))
                .arg(QString::fromStdString(p.subject));
        return tr("The file holds %n polygons; choose the layer and feature to import.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::GisLayerNotFound:
        return tr("The file has no layer “%1”; its layers are: %2.").arg(QString::fromStdString(p.subject), detail);
    case ProblemCode::GisLayerNeeded:
        return tr("The file has %n layers (%1); say which layer the feature is in.", nullptr, int(valueAt(p, 0)))
            .arg(detail);
    case ProblemCode::GisFeatureNotFound:
        return tr("The layer “%1” has no feature %2; it has %n features.", nullptr, int(valueAt(p, 0)))
            .arg(QString::fromStdString(p.subject), vertex(p.index));
    case ProblemCode::GisFeatureNotPolygon:
        return tr("Feature %1 of the layer “%2” is a %3, not a polygon; a field needs a polygon.")
            .arg(vertex(p.index), QString::fromStdString(p.subject), detail);
    case ProblemCode::GisPolygonHoles:
        return tr("The polygon has %n holes, which were not to be read: read holes as obstacles to plan around them.", nullptr,
                  int(valueAt(p, 0)));
    case ProblemCode::GisNoReference:
        return tr("The layer “%1” does not say which coordinate reference system it is in (a Shapefile's .prj may be "
                  "missing), so its size and place are unknown; give it one, or import the field as a CSV in metres.")
            .arg(QString::fromStdString(p.subject));
    case ProblemCode::BoundarySimplified:
        return tr("The boundary's %1 corners were simplified to %2 (within %3).")
            .arg(locale.toString(valueAt(p, 0), 'f', 0), locale.toString(valueAt(p, 1), 'f', 0),
                 valueWithUnit("_m", valueAt(p, 2)));
    case ProblemCode::ConvexHullPlanned:
        return tr("The boundary has dents of up to %1; its convex hull is planned, which adds %2 m² to the %3 m² read.")
            .arg(tr("%1 m").arg(locale.toString(valueAt(p, 1), 'f', 2)), locale.toString(valueAt(p, 0), 'f', 1),
                 locale.toString(valueAt(p, 2), 'f', 1));
    case ProblemCode::DentTooDeep: {
        QLocale plain = locale;
        plain.setNumberOptions(QLocale::OmitGroupSeparator);
        return tr("The field is not convex: at corner %1 (x %2 m, y %3 m) the boundary dents %4 inside its convex hull, "
                  "more than the %5 the hull may span. The boundary is kept as it is and planned on convex cells.")
            .arg(vertex(p.index), plain.toString(valueAt(p, 2), 'f', 2), plain.toString(valueAt(p, 3), 'f', 2),
                 tr("%1 m").arg(locale.toString(valueAt(p, 0), 'f', 2)), valueWithUnit("_m", valueAt(p, 1)));
    }
    case ProblemCode::TurnNeedsWiderSpacing:
        return tr("The %1 needs a pass spacing of at least %2; it is %3.")
            .arg(turnLabel(p.detail), valueWithUnit("_m", valueAt(p, 1)), valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::TurnNeedsNarrowerSpacing:
        return tr("The %1 works only with a pass spacing of at most %2; it is %3.")
            .arg(turnLabel(p.detail), valueWithUnit("_m", valueAt(p, 1)), valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::TurnKinematicLengthTooLong:
        return tr("At a headland angle of %1 the %2 works only with a kinematic length of at most %3; it is %4.")
            .arg(valueWithUnit("_deg", valueAt(p, 2)), turnLabel(p.detail), valueWithUnit("_m", valueAt(p, 1)),
                 valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::TurnRadiusBelowKinematicLength:
        return tr("The %1 needs a turning radius of at least the kinematic length, %2; the radius is %3.")
            .arg(turnLabel(p.detail), valueWithUnit("_m", valueAt(p, 1)), valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::TurnWrongFamily:
        return tr("The %1 is not built by the %2 turn builder.").arg(turnLabel(p.detail), QString::fromStdString(p.subject));
    case ProblemCode::AngleOutOfRange:
        if (valueAt(p, 2) != 0.0)
            return tr("The %1 is %2; its size must be more than 0° and at most %3.")
                .arg(what, valueWithUnit("_deg", valueAt(p, 0)), valueWithUnit("_deg", valueAt(p, 1)));
        return tr("The %1 is %2; its size must be more than 0° and less than %3.")
            .arg(what, valueWithUnit("_deg", valueAt(p, 0)), valueWithUnit("_deg", valueAt(p, 1)));
    case ProblemCode::PlanHeadlandTooWide:
        if (p.values.size() > kLeastHeadlandValue)
            return tr("A %1 of %2 leaves nothing of the field to work with passes; the least headland that fits is %3.")
                .arg(what, valueWithUnit("_m", valueAt(p, 0)), valueWithUnit("_m", valueAt(p, kLeastHeadlandValue)));
        return tr("A %1 of %2 leaves nothing of the field to work with passes.")
            .arg(what, valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::PlanTurnDoesNotFit:
        if (p.values.size() > kLeastHeadlandValue)
            return tr("No turn fits in the %1 headland at the end of pass %2 (tried: %3); the least headland that fits "
                      "is %4.")
                .arg(valueWithUnit("_m", valueAt(p, 0)))
                .arg(p.index + 1)
                .arg(detail, valueWithUnit("_m", valueAt(p, kLeastHeadlandValue)));
        return tr("No turn fits in the %1 headland at the end of pass %2 (tried: %3); make the headland wider.")
            .arg(valueWithUnit("_m", valueAt(p, 0)))
            .arg(p.index + 1)
            .arg(detail);
    case ProblemCode::PlanRestrictedTurnReplaced:
    {
        const std::string restricted = p.detail.substr(0, p.detail.find(','));
        const std::string used = p.detail.find(',') == std::string::npos ? std::string() : p.detail.substr(p.detail.find(',') + 1);
        if (p.index < 0)
            return tr("The chosen turn (%1) cannot be driven at some pass ends (it does not fit or the passes are too far "
                      "apart for it); %2 is used there.").arg(turnLabel(restricted), turnLabel(used));
        return tr("The chosen turn (%1) cannot be driven inside the field at a corner of loop %2; %3 is used there.")
            .arg(turnLabel(restricted)).arg(p.index + 1).arg(turnLabel(used));
    }
    case ProblemCode::PlanTransitionLeavesField:
        return tr("The machine cannot move between two parts of the plan without leaving the field "
                  "(its turning radius is too large for the room there); try another start node, direction or headland.");
    case ProblemCode::PlanConnectorUsed:
        return tr("At some pass ends no turn of the papers fits the %1 headland; the passes are joined by a "
                  "plain move there. A wider headland (or “auto”) gives proper turns.")
            .arg(valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::PlanCornerDoesNotFit:
        return tr("Loop %1 turns by %2 at one corner, too sharp for a turning radius of %3: no turn stays inside the field there.")
            .arg(p.index + 1)
            .arg(valueWithUnit("_deg", valueAt(p, 0)), valueWithUnit("_m", valueAt(p, 1)));
    case ProblemCode::PlanInternalError:
        if (p.values.empty())
            return tr("Internal planner error (%1); please report it with this field.").arg(detail);
        return tr("Internal planner error (%1, by %2); please report it with this field.")
            .arg(detail, valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::PlanNoAutoHeadland:
        return tr("No headland up to %1 fits every turn of this plan; choose the turns or the headland by hand.")
            .arg(valueWithUnit("_m", valueAt(p, 0)));
    case ProblemCode::PlanMachineLeavesField: {
        const QString part = p.detail == "implement" ? tr("the implement") : tr("the tractor");
        const QString where = p.index >= 0 ? tr("in turn %1").arg(p.index + 1) : tr("on the path");
        // What stops it (the margin, if any), then the remedy: the planner's least width
        // where the user fixed one, else the general advice.
        const QString reason = valueAt(p, 3) > 0.0
            ? tr("With a hard boundary and a margin of %1, no manoeuvre keeps %2 inside: it would come %3 too "
                 "close to the boundary %4 at (%5, %6).")
                  .arg(valueWithUnit("_m", valueAt(p, 3)), part, valueWithUnit("_m", valueAt(p, 0)), where,
                       valueWithUnit("_m", valueAt(p, 1)), valueWithUnit("_m", valueAt(p, 2)))
            : tr("With a hard boundary, no manoeuvre keeps %1 inside: it would get %2 past the boundary %3 at "
                 "(%4, %5).")
                  .arg(part, valueWithUnit("_m", valueAt(p, 0)), where, valueWithUnit("_m", valueAt(p, 1)),
                       valueWithUnit("_m", valueAt(p, 2)));
        if (p.values.size() > kLeastWidthInsideValue) {
            const QString least = valueWithUnit("_m", valueAt(p, kLeastWidthInsideValue));
            return p.subject == "band_width_m"
                ? tr("%1 The least band that keeps the machine inside is %2.").arg(reason, least)
                : tr("%1 The least headland that keeps the machine inside is %2.").arg(reason, least);
        }
        return tr("%1 Widen the headland or the band, or make the boundary soft.").arg(reason);
    }
    case ProblemCode::ObstacleTooFewVertices:
        return tr("Obstacle %1 needs at least 3 different corners; it has %n.", nullptr, int(valueAt(p, 0)))
            .arg(vertex(p.index));
    case ProblemCode::ObstacleCoordinateNotFinite:
        return tr("Corner %1 of obstacle %2 has a coordinate that is not a number.")
            .arg(vertex(p.otherIndex), vertex(p.index));
    case ProblemCode::ObstacleRepeatedVertex:
        return tr("Corner %1 of obstacle %2 is the same point as the corner before it; remove one of them.")
            .arg(vertex(p.otherIndex), vertex(p.index));
    case ProblemCode::ObstacleSelfIntersection:
        return tr("Obstacle %1 crosses itself: the edge from its corner %2 meets the edge from its corner %3.")
            .arg(vertex(p.index), vertex(p.otherIndex), vertex(int(valueAt(p, 0))));
    case ProblemCode::ObstacleZeroArea:
        return tr("Obstacle %1 has no area (%2 m²): its corners lie on one line or too close together.")
            .arg(vertex(p.index), locale.toString(valueAt(p, 0), 'g', 3));
    case ProblemCode::ObstacleOutsideField:
        if (p.otherIndex >= 0)
            return tr("Corner %1 of obstacle %2 is not inside the field; an obstacle must lie inside the boundary "
                      "without touching it.").arg(vertex(p.otherIndex), vertex(p.index));
        return tr("Obstacle %1 crosses or touches the field boundary; an obstacle must lie inside the boundary "
                  "without touching it (an obstacle at the edge is a dent in the boundary).").arg(vertex(p.index));
    case ProblemCode::ObstaclesOverlap:
        if (valueAt(p, 1) > 0.0)
            return tr("Obstacles %1 and %2 are %3 apart, closer than their safety margins together (%4): "
                      "the machine cannot pass between them. Join them into one obstacle or narrow the margins.")
                .arg(vertex(p.index), vertex(p.otherIndex), valueWithUnit("_m", valueAt(p, 0)),
                     valueWithUnit("_m", valueAt(p, 1)));
        return tr("Obstacles %1 and %2 overlap or touch; join them into one obstacle.")
            .arg(vertex(p.index), vertex(p.otherIndex));
    case ProblemCode::ObstacleMarginOutOfRange:
        if (!std::isfinite(valueAt(p, 0)))
            return tr("The safety margin of obstacle %1 is not a number.").arg(vertex(p.index));
        if (valueAt(p, 0) < 0.0)
            return tr("The safety margin of obstacle %1 cannot be negative; it is %2.")
                .arg(vertex(p.index), valueWithUnit("_m", valueAt(p, 0)));
        return tr("The safety margin of obstacle %1 is %2, more than the largest sensible margin, %3.")
            .arg(vertex(p.index), valueWithUnit("_m", valueAt(p, 0)), valueWithUnit("_m", valueAt(p, 1)));
    case ProblemCode::TooManyObstacles:
        return tr("The field has %1 obstacles, more than the %2 a field can hold.")
            .arg(locale.toString(valueAt(p, 0), 'f', 0), locale.toString(valueAt(p, 1), 'f', 0));
    case ProblemCode::PlanObstaclesNotPlanned:
        return tr("The field has %n obstacles, and Furrow cannot plan around obstacles yet: the field is not "
                  "planned rather than planned through them.", nullptr, int(valueAt(p, 0)));
    case ProblemCode::PlanCellNotPlanned:
        return tr("Cell %1 of the field (%2 m²) is too small or too narrow for any plan of this machine; it is "
                  "left unworked.")
            .arg(locale.toString(p.index + 1), locale.toString(valueAt(p, 0), 'f', 0));
    }
    return tr("Unknown problem.");
}

QString ProblemText::location(const Problem &p)
{
    QString where = QString::fromStdString(p.file);
    if (p.line > 0) {
        where += QLatin1Char(':') + QString::number(p.line);
        if (p.column > 0)
            where += QLatin1Char(':') + QString::number(p.column);
    }
    if (!p.jsonPath.empty()) {
        const QString path = QString::fromStdString(p.jsonPath);
        where = where.isEmpty() ? path : tr("%1 at %2").arg(where, path);
    }
    return where;
}

QString ProblemText::line(const Problem &p)
{
    const QString severity = p.isError() ? tr("error") : tr("warning");
    const QString where = location(p);
    if (where.isEmpty())
        return tr("%1: %2").arg(severity, message(p));
    return tr("%1: %2: %3").arg(where, severity, message(p));
}

} // namespace furrow
