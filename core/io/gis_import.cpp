// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/gis_import.h"

#include "io/file_access.h"
#include "io/gdal_support.h"
#include "io/projection.h"
#include "io/reading.h"
#include "util/expected.h"

#include <ogrsf_frmts.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace furrow {

namespace {

namespace bg = boost::geometry;
using BoostPoint = bg::model::d2::point_xy<double>;

// Signed area by the shoelace formula, positive counter-clockwise. [m2]
double signedArea(const std::vector<Vec2> &ring)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i)
        twice += cross(ring[i], ring[(i + 1) % ring.size()]);
    return 0.5 * twice;
}

double distanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

// The problems of a boundary as validate() finds them, with their corners counted in the
// boundary as read (`original` maps each corner to it).
Problems validated(const std::vector<Vec2> &ring, const std::vector<int> &original)
{
    Field field;
    field.boundary = ring;
    Problems problems = validate(field);
    for (Problem &p : problems) {
        if (p.index >= 0 && std::size_t(p.index) < original.size())
            p.index = original[std::size_t(p.index)];
        if (p.otherIndex >= 0 && std::size_t(p.otherIndex) < original.size())
            p.otherIndex = original[std::size_t(p.otherIndex)];
    }
    return problems;
}

// Rotates `ring` so that it starts at its corner nearest `first`.
void startNearest(std::vector<Vec2> &ring, std::vector<int> &original, const Vec2 &first)
{
    if (ring.empty())
        return;
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < ring.size(); ++i)
        if ((ring[i] - first).squaredNorm() < (ring[nearest] - first).squaredNorm())
            nearest = i;
    std::rotate(ring.begin(), ring.begin() + std::ptrdiff_t(nearest), ring.end());
    std::rotate(original.begin(), original.begin() + std::ptrdiff_t(nearest), original.end());
}

} // namespace

Loaded<CleanedBoundary> cleanRecordedBoundary(const std::vector<Vec2> &ring, const BoundaryCleanup &cleanup)
{
    Loaded<CleanedBoundary> result;
    CleanedBoundary cleaned;
    cleaned.originalCorners = ring.size();
    cleaned.originalArea = std::abs(signedArea(ring));
    if (ring.size() < 3) {
        Field field;
        field.boundary = ring;
        result.problems = validate(field);
        return result;
    }

    // Douglas–Peucker over the closed ring; it keeps a subsequence of the corners, so each
    // kept corner is found again in the ring as read.
    std::vector<Vec2> simplified;
    std::vector<int> original;
    if (cleanup.simplifyTolerance > 0.0) {
        bg::model::linestring<BoostPoint> line;
        line.reserve(ring.size() + 1);
        for (const Vec2 &p : ring)
            line.emplace_back(p.x(), p.y());
        line.emplace_back(ring.front().x(), ring.front().y());
        bg::model::linestring<BoostPoint> kept;
        bg::simplify(line, kept, cleanup.simplifyTolerance);
        std::size_t next = 0;
        for (std::size_t k = 0; k + 1 < kept.size(); ++k) { // the last repeats the first
            while (next < ring.size() && (ring[next].x() != kept[k].x() || ring[next].y() != kept[k].y()))
                ++next;
            if (next == ring.size())
                break;
            simplified.push_back(ring[next]);
            original.push_back(int(next));
            ++next;
        }
    } else {
        simplified = ring;
        for (std::size_t i = 0; i < ring.size(); ++i)
            original.push_back(int(i));
    }
    cleaned.simplifiedCorners = simplified.size();
    if (simplified.size() < ring.size()) {
        Problem p {ProblemCode::BoundarySimplified, Severity::Warning};
        p.values = {double(ring.size()), double(simplified.size()), cleanup.simplifyTolerance};
        result.problems.push_back(std::move(p));
    }

    // A boundary that crosses itself (or that simplifying made cross itself) has no hull
    // that means anything; its dents are what validate() would call not convex.
    Problems invalid = validated(simplified, original);
    std::erase_if(invalid, [](const Problem &p) { return p.code == ProblemCode::FieldNotConvex; });
    if (hasErrors(invalid)) {
        result.problems.insert(result.problems.end(), invalid.begin(), invalid.end());
        return result;
    }

    bg::model::multi_point<BoostPoint> cloud;
    for (const Vec2 &p : simplified)
        cloud.emplace_back(p.x(), p.y());
    bg::model::ring<BoostPoint> hull;
    bg::convex_hull(cloud, hull);
    // The hull's corners are corners of the ring, in the ring's cyclic order: taking them in
    // the ring's order keeps the user's orientation.
    std::map<std::pair<double, double>, std::size_t> position;
    for (std::size_t i = 0; i < simplified.size(); ++i)
        position.emplace(std::make_pair(simplified[i].x(), simplified[i].y()), i);
    std::vector<std::size_t> onHull;
    for (const BoostPoint &p : hull)
        if (const auto found = position.find({p.x(), p.y()}); found != position.end())
            onHull.push_back(found->second);
    std::sort(onHull.begin(), onHull.end());
    onHull.erase(std::unique(onHull.begin(), onHull.end()), onHull.end());

    // Each run of corners between two hull corners is a dent under the hull edge that
    // spans it; its depth is the farthest corner's distance from that edge.
    for (std::size_t h = 0; h < onHull.size(); ++h) {
        const std::size_t from = onHull[h];
        const std::size_t to = onHull[(h + 1) % onHull.size()];
        const Vec2 &a = simplified[from];
        const Vec2 &b = simplified[to];
        for (std::size_t i = (from + 1) % simplified.size(); i != to; i = (i + 1) % simplified.size()) {
            const double depth = distanceToSegment(simplified[i], a, b);
            if (depth > cleaned.deepestDent) {
                cleaned.deepestDent = depth;
                cleaned.deepestDentCorner = original[i];
                cleaned.deepestDentPlace = simplified[i];
            }
        }
    }

    // A dent deeper than the tolerance is the field's shape, not the recording's noise: the
    // boundary is kept as it is and planned on convex cells (issue 11), and the warning says
    // where the hull was not taken.
    const bool keepDents = cleaned.deepestDent > cleanup.convexTolerance;
    if (keepDents) {
        Problem p {ProblemCode::DentTooDeep, Severity::Warning};
        p.index = cleaned.deepestDentCorner;
        p.values = {cleaned.deepestDent, cleanup.convexTolerance, cleaned.deepestDentPlace.x(),
                    cleaned.deepestDentPlace.y()};
        result.problems.push_back(std::move(p));
    }

    std::vector<Vec2> planned = simplified;
    std::vector<int> plannedOriginal = original;
    if (!keepDents && onHull.size() < simplified.size() && onHull.size() >= 3) {
        planned.clear();
        plannedOriginal.clear();
        for (const std::size_t i : onHull) {
            planned.push_back(simplified[i]);
            plannedOriginal.push_back(original[i]);
        }
        cleaned.addedArea = std::abs(signedArea(planned)) - std::abs(signedArea(simplified));
    }
    startNearest(planned, plannedOriginal, ring.front());
    if (cleaned.hullPlanned()) {
        Problem p {ProblemCode::ConvexHullPlanned, Severity::Warning};
        p.values = {cleaned.addedArea, cleaned.deepestDent, cleaned.originalArea};
        p.index = cleaned.deepestDentCorner;
        result.problems.push_back(std::move(p));
    }
    const Problems final = validated(planned, plannedOriginal);
    result.problems.insert(result.problems.end(), final.begin(), final.end());
    if (hasErrors(result.problems))
        return result;
    cleaned.boundary = std::move(planned);
    result.value = std::move(cleaned);
    return result;
}

std::size_t GisContents::polygonCount() const
{
    std::size_t count = 0;
    for (const GisLayer &layer : layers)
        count += layer.polygons.size();
    return count;
}

bool isGisExtension(const std::string &extension)
{
    return extension == ".shp" || extension == ".gpkg" || extension == ".kml" || extension == ".gml";
}

namespace {

// The polygons of a geometry, curves made linear; empty when it holds none.
std::vector<const OGRPolygon *> polygonsOf(const OGRGeometry *geometry, std::unique_ptr<OGRGeometry> &linear)
{
    std::vector<const OGRPolygon *> polygons;
    if (geometry == nullptr)
        return polygons;
    if (geometry->hasCurveGeometry()) {
        linear.reset(geometry->getLinearGeometry());
        geometry = linear.get();
        if (geometry == nullptr)
            return polygons;
    }
    const OGRwkbGeometryType type = wkbFlatten(geometry->getGeometryType());
    if (type == wkbPolygon) {
        polygons.push_back(geometry->toPolygon());
    } else if (OGR_GT_IsSubClassOf(type, wkbGeometryCollection)) {
        // A KML MultiGeometry may hold a label point beside its polygon: only polygons count.
        for (const OGRGeometry *part : *geometry->toGeometryCollection())
            if (part != nullptr && wkbFlatten(part->getGeometryType()) == wkbPolygon)
                polygons.push_back(part->toPolygon());
    }
    return polygons;
}

std::vector<Vec2> ringPoints(const OGRLinearRing *ring)
{
    std::vector<Vec2> points;
    if (ring == nullptr)
        return points;
    points.reserve(std::size_t(ring->getNumPoints()));
    for (int i = 0; i < ring->getNumPoints(); ++i)
        points.emplace_back(ring->getX(i), ring->getY(i));
    // Furrow's boundaries are implicitly closed.
    if (points.size() >= 2 && points.back() == points.front())
        points.pop_back();
    return points;
}

std::string featureName(OGRFeature &feature)
{
    const int field = feature.GetFieldIndex("name"); // case-insensitive: Name, NAME
    if (field < 0 || !feature.IsFieldSetAndNotNull(field))
        return {};
    return feature.GetFieldAsString(field);
}

// What a file is read with: its dataset, and the messages GDAL gives while reading it.
struct OpenedFile {
    gdal::DatasetPtr dataset;
    std::optional<Problem> problem;
};

// Why a file cannot be opened before GDAL gets to it, if it cannot. GDAL's virtual file
// systems (/vsimem/, /vsizip/, ...) are not on the disk: GDAL alone knows whether such a
// file is there.
std::optional<Problem> unopenable(const std::string &path)
{
    Problem unreadable {ProblemCode::FileUnreadable};
    unreadable.file = path;
    if (path.starts_with("/vsi")) {
        VSIStatBufL status;
        if (VSIStatExL(path.c_str(), &status, VSI_STAT_EXISTS_FLAG | VSI_STAT_NATURE_FLAG) != 0) {
            unreadable.detail = std::make_error_code(std::errc::no_such_file_or_directory).message();
            return unreadable;
        }
        if (VSI_ISDIR(status.st_mode)) {
            unreadable.detail = std::make_error_code(std::errc::is_a_directory).message();
            return unreadable;
        }
        return std::nullopt;
    }
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        unreadable.detail = std::make_error_code(std::errc::no_such_file_or_directory).message();
        return unreadable;
    }
    // GDAL would read a folder as a set of Shapefiles; Furrow opens files.
    if (std::filesystem::is_directory(status)) {
        unreadable.detail = std::make_error_code(std::errc::is_a_directory).message();
        return unreadable;
    }
    if (std::FILE *file = std::fopen(path.c_str(), "rb")) {
        std::fclose(file);
        return std::nullopt;
    }
    unreadable.detail = std::strerror(errno);
    return unreadable;
}

OpenedFile openVectorFile(const std::string &path)
{
    OpenedFile opened;
    gdal::ensureRegistered();
    opened.problem = unopenable(path);
    if (opened.problem)
        return opened;
    // Only the drivers of the formats Furrow reads: GDAL picks a driver by the content, and
    // one of its ~80 others could take the file (a GML holding <JCSDataFile went to the
    // OpenJUMP driver, which leaks its XML parser: found by fuzz_gis_import).
    static const char *const kAllowedDrivers[] = {"ESRI Shapefile", "GPKG", "KML", "LIBKML", "GML", "GeoJSON",
                                                  nullptr};
    gdal::ErrorCapture capture;
    opened.dataset.reset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, kAllowedDrivers));
    if (!opened.dataset) {
        Problem p {ProblemCode::GisUnreadable};
        p.file = path;
        p.detail = capture.lastErrorOr("no GDAL driver recognises it as a vector file");
        opened.problem = p;
    }
    return opened;
}

// The CRSs that PROJ could not take to WGS 84, with its reason. PROJ may take most of a
// second to give up (a datum that carries WGS 84's EPSG code over another ellipsoid or prime
// meridian recurses to its depth limit; found by fuzz_gis_import): such a CRS is tried once
// per process, not at every listing and import of its file.
class UntransformableCrss {
public:
    std::optional<std::string> failure(const std::string &wkt)
    {
        const std::lock_guard lock(mutex_);
        const auto found = failures_.find(wkt);
        return found != failures_.end() ? std::optional(found->second) : std::nullopt;
    }
    void remember(const std::string &wkt, const std::string &failure)
    {
        const std::lock_guard lock(mutex_);
        if (failures_.size() == kMostRemembered)
            failures_.clear(); // a bound, not a policy: such files are rare
        failures_.emplace(wkt, failure);
    }

private:
    static constexpr std::size_t kMostRemembered = 64; // [CRSs]
    std::mutex mutex_;
    std::map<std::string, std::string> failures_;
};

UntransformableCrss &untransformableCrss()
{
    static UntransformableCrss crss;
    return crss;
}

// Takes a layer's coordinates to WGS 84 longitude/latitude.
class ToWgs84 {
public:
    explicit ToWgs84(OGRLayer &layer)
    {
        const OGRSpatialReference *source = layer.GetSpatialRef();
        if (source == nullptr)
            return;
        source_.reset(source->Clone());
        source_->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        const char *name = source_->GetName();
        crsName_ = name != nullptr ? name : "";
        target_ = gdal::wgs84LongitudeLatitude();
        gdal::ErrorCapture capture;
        std::string wkt; // empty when it cannot be written: then it is not remembered
        char *text = nullptr;
        if (source_->exportToWkt(&text) == OGRERR_NONE && text != nullptr)
            wkt = text;
        CPLFree(text);
        if (std::optional<std::string> known = wkt.empty() ? std::nullopt : untransformableCrss().failure(wkt)) {
            failure_ = *known;
            return;
        }
        transformation_.reset(OGRCreateCoordinateTransformation(source_.get(), &target_));
        if (!transformation_) {
            failure_ = capture.lastErrorOr("no transformation to WGS 84");
            if (!wkt.empty())
                untransformableCrss().remember(wkt, failure_);
        }
    }

    bool hasReference() const { return source_ != nullptr; }
    const std::string &crsName() const { return crsName_; }

    /// The points in longitude/latitude, or the reason they could not be transformed.
    Expected<std::vector<Vec2>, std::string> operator()(const std::vector<Vec2> &points) const
    {
        if (!transformation_)
            return failure_;
        std::vector<double> x, y;
        x.reserve(points.size());
        y.reserve(points.size());
        for (const Vec2 &p : points) {
            x.push_back(p.x());
            y.push_back(p.y());
        }
        std::vector<int> success(points.size(), 0);
        gdal::ErrorCapture capture;
        const bool done = points.empty()
                       || transformation_->Transform(points.size(), x.data(), y.data(), nullptr, success.data());
        if (!done || std::find(success.begin(), success.end(), 0) != success.end())
            return capture.lastErrorOr("a point could not be transformed to WGS 84");
        std::vector<Vec2> result;
        result.reserve(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            result.emplace_back(x[i], y[i]);
        return result;
    }

private:
    struct ReferenceDeleter {
        void operator()(OGRSpatialReference *reference) const { reference->Release(); }
    };
    std::unique_ptr<OGRSpatialReference, ReferenceDeleter> source_;
    OGRSpatialReference target_;
    gdal::TransformationPtr transformation_;
    std::string crsName_;
    std::string failure_;
};

// The areas of a layer's polygons on the Earth, through one Lambert azimuthal equal-area
// projection centred on the layer: a listing of thousands of parcels costs one
// transformation, not one PROJ set-up per parcel (projectToLocal's 7 ms). Equal-area, so
// the areas agree with those of the imported fields on their local planes (conformal,
// scale 1 at the field) within 0.01 % for fields up to tens of kilometres across.
class EqualArea {
public:
    EqualArea(OGRLayer &layer, const ToWgs84 &toWgs84)
    {
        const OGRSpatialReference *source = layer.GetSpatialRef();
        OGREnvelope extent;
        if (source == nullptr || layer.GetExtent(&extent, TRUE) != OGRERR_NONE)
            return;
        const auto centre = toWgs84({Vec2(0.5 * (extent.MinX + extent.MaxX), 0.5 * (extent.MinY + extent.MaxY))});
        if (!centre)
            return;
        const Vec2 &c = centre.value().front();
        std::unique_ptr<OGRSpatialReference, ReferenceDeleter> from(source->Clone());
        from->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        target_.SetProjCS("Lambert azimuthal equal-area on the layer");
        target_.SetWellKnownGeogCS("WGS84");
        target_.SetLAEA(c.y(), c.x(), 0.0, 0.0);
        target_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        transformation_.reset(OGRCreateCoordinateTransformation(from.get(), &target_));
    }

    /// Parts less holes [m2]; none when a point cannot be transformed.
    std::optional<double> operator()(const std::vector<const OGRPolygon *> &polygons) const
    {
        if (!transformation_)
            return std::nullopt;
        double area = 0.0;
        for (const OGRPolygon *polygon : polygons) {
            std::unique_ptr<OGRPolygon> copy(polygon->clone());
            if (copy->transform(transformation_.get()) != OGRERR_NONE)
                return std::nullopt;
            area += copy->get_Area();
        }
        return area;
    }

private:
    struct ReferenceDeleter {
        void operator()(OGRSpatialReference *reference) const { reference->Release(); }
    };
    OGRSpatialReference target_;
    gdal::TransformationPtr transformation_;
};

GisFeature describe(OGRLayer &layer, OGRFeature &feature, int index, const std::vector<const OGRPolygon *> &polygons)
{
    GisFeature described;
    described.layer = layer.GetName();
    described.featureIndex = index;
    described.fid = feature.GetFID() == OGRNullFID ? -1 : std::int64_t(feature.GetFID());
    described.name = featureName(feature);
    if (const OGRGeometry *geometry = feature.GetGeometryRef())
        described.geometryType = OGRGeometryTypeToName(geometry->getGeometryType());
    described.parts = int(polygons.size());
    for (const OGRPolygon *polygon : polygons) {
        described.holes += polygon->getNumInteriorRings();
        described.corners += ringPoints(polygon->getExteriorRing()).size();
    }
    return described;
}

Problem inFile(ProblemCode code, const std::string &path)
{
    Problem p {code};
    p.file = path;
    return p;
}

std::string layerNames(GDALDataset &dataset)
{
    std::string names;
    for (OGRLayer *layer : dataset.GetLayers()) {
        if (!names.empty())
            names += ", ";
        names += layer->GetName();
    }
    return names;
}

// The feature chosen, read into a field.
void importFeature(const std::string &path, OGRLayer &layer, OGRFeature &feature, int index,
                   const GisChoice &choice, GisImport &result)
{
    std::unique_ptr<OGRGeometry> linear;
    std::vector<const OGRPolygon *> polygons = polygonsOf(feature.GetGeometryRef(), linear);
    result.feature = describe(layer, feature, index, polygons);
    const GisFeature &described = *result.feature;
    auto refuse = [&](Problem p) {
        p.file = path;
        result.problems.push_back(std::move(p));
    };
    if (polygons.empty()) {
        Problem p {ProblemCode::GisFeatureNotPolygon};
        p.subject = described.layer;
        p.index = index;
        p.detail = described.geometryType.empty() ? std::string("none") : described.geometryType;
        return refuse(p);
    }
    if (choice.part) {
        // Parts apart are fields apart: the chosen one is the field, the others are not read.
        if (*choice.part < 0 || std::size_t(*choice.part) >= polygons.size()) {
            Problem p {ProblemCode::MultiPolygonPartNotFound};
            p.index = *choice.part;
            p.values = {double(polygons.size())};
            return refuse(p);
        }
        result.part = *choice.part;
        polygons = {polygons[std::size_t(*choice.part)]};
    } else if (polygons.size() > 1) {
        Problem p {ProblemCode::GisMultiPolygon};
        p.values = {double(polygons.size())};
        return refuse(p);
    }
    const int holes = polygons.front()->getNumInteriorRings(); // of the part read
    if (holes > 0 && !choice.holesAsObstacles) {
        Problem p {ProblemCode::GisPolygonHoles};
        p.values = {double(holes)};
        return refuse(p);
    }
    if (std::size_t(holes) > kMaximumObstacles) {
        Problem p {ProblemCode::TooManyObstacles};
        p.subject = "obstacles";
        p.values = {double(holes), double(kMaximumObstacles)};
        return refuse(p);
    }
    const ToWgs84 toWgs84(layer);
    if (!toWgs84.hasReference()) {
        Problem p {ProblemCode::GisNoReference};
        p.subject = described.layer;
        return refuse(p);
    }
    const std::vector<Vec2> ring = ringPoints(polygons.front()->getExteriorRing());
    if (ring.size() > kMaximumFieldVertices) {
        Problem p {ProblemCode::TooManyVertices};
        p.values = {double(ring.size()), double(kMaximumFieldVertices)};
        return refuse(p);
    }
    // The holes go through the same projection as the boundary, after its corners, so that
    // the local plane is the boundary's (centred on its box, which holds the holes).
    std::vector<Vec2> rings = ring;
    std::vector<std::size_t> holeEnds;
    for (int h = 0; h < polygons.front()->getNumInteriorRings(); ++h) {
        const std::vector<Vec2> hole = ringPoints(polygons.front()->getInteriorRing(h));
        if (rings.size() + hole.size() > kMaximumFieldVertices) { // boundary and holes together
            Problem p {ProblemCode::TooManyVertices};
            p.values = {double(rings.size() + hole.size()), double(kMaximumFieldVertices)};
            return refuse(p);
        }
        rings.insert(rings.end(), hole.begin(), hole.end());
        holeEnds.push_back(rings.size());
    }
    const auto lonLat = toWgs84(rings);
    if (!lonLat) {
        Problem p {ProblemCode::ProjectionFailed};
        p.detail = lonLat.error();
        return refuse(p);
    }
    Loaded<Projected> local = projectToLocal(std::vector<Vec2>(lonLat.value().begin(), lonLat.value().begin() + std::ptrdiff_t(ring.size())));
    for (Problem p : local.problems)
        refuse(std::move(p));
    if (!local.ok())
        return;
    std::vector<Obstacle> obstacles;
    if (!holeEnds.empty()) {
        const std::vector<Vec2> holesLonLat(lonLat.value().begin() + std::ptrdiff_t(ring.size()), lonLat.value().end());
        Loaded<std::vector<Vec2>> holes = projectToPlane(holesLonLat, local.value->reference);
        for (Problem p : holes.problems)
            refuse(std::move(p));
        if (!holes.ok())
            return;
        std::size_t from = 0;
        for (const std::size_t end : holeEnds) {
            obstacles.push_back(Obstacle {"", std::vector<Vec2>(holes.value->begin() + std::ptrdiff_t(from),
                                                                holes.value->begin() + std::ptrdiff_t(end - ring.size())),
                                          0.0});
            from = end - ring.size();
        }
    }
    Loaded<CleanedBoundary> cleaned = cleanRecordedBoundary(local.value->points, choice.cleanup);
    for (Problem p : cleaned.problems)
        refuse(std::move(p));
    result.cleaned = cleaned.value;
    if (!cleaned.ok())
        return;
    Field field;
    field.name = described.name.empty() ? fileStem(path) : described.name;
    field.boundary = cleaned.value->boundary;
    field.geo = local.value->reference;
    field.obstacles = std::move(obstacles);
    // The boundary was checked as it was cleaned; the obstacles are checked against it here.
    bool obstaclesOk = true;
    for (Problem p : validate(field)) {
        if (p.subject != "obstacles")
            continue;
        obstaclesOk = obstaclesOk && !p.isError();
        refuse(std::move(p));
    }
    if (obstaclesOk)
        result.field = std::move(field);
}

} // namespace

Loaded<GisContents> listGisFile(const std::string &path)
{
    Loaded<GisContents> result;
    OpenedFile opened = openVectorFile(path);
    if (opened.problem) {
        result.problems.push_back(*opened.problem);
        return result;
    }
    gdal::ErrorCapture capture;
    GisContents contents;
    std::size_t listed = 0;
    for (OGRLayer *layer : opened.dataset->GetLayers()) {
        GisLayer described;
        described.name = layer->GetName();
        const ToWgs84 toWgs84(*layer);
        described.crs = toWgs84.crsName();
        const EqualArea areaOf(*layer, toWgs84);
        layer->ResetReading();
        int index = 0;
        for (const auto &feature : *layer) {
            ++described.featureCount;
            std::unique_ptr<OGRGeometry> linear;
            const std::vector<const OGRPolygon *> polygons = polygonsOf(feature->GetGeometryRef(), linear);
            if (!polygons.empty()) {
                if (listed == kMaximumListedPolygons) {
                    contents.truncated = true;
                } else {
                    GisFeature polygon = describe(*layer, *feature, index, polygons);
                    if (toWgs84.hasReference())
                        polygon.area = areaOf(polygons);
                    // Each part of a multipolygon is a field to choose, with its own size.
                    for (std::size_t k = 0; polygons.size() > 1 && k < polygons.size(); ++k) {
                        GisPart part;
                        part.partIndex = int(k);
                        part.holes = polygons[k]->getNumInteriorRings();
                        part.corners = ringPoints(polygons[k]->getExteriorRing()).size();
                        if (toWgs84.hasReference())
                            part.area = areaOf({polygons[k]});
                        polygon.partList.push_back(std::move(part));
                    }
                    described.polygons.push_back(std::move(polygon));
                    ++listed;
                }
            }
            ++index;
        }
        contents.layers.push_back(std::move(described));
    }
    result.value = std::move(contents);
    return result;
}

GisImport importGisField(const std::string &path, const GisChoice &choice)
{
    GisImport result;
    OpenedFile opened = openVectorFile(path);
    if (opened.problem) {
        result.problems.push_back(*opened.problem);
        return result;
    }
    gdal::ErrorCapture capture;
    GDALDataset &dataset = *opened.dataset;
    OGRLayer *chosenLayer = nullptr;
    if (!choice.layer.empty()) {
        chosenLayer = dataset.GetLayerByName(choice.layer.c_str());
        if (chosenLayer == nullptr) {
            Problem p = inFile(ProblemCode::GisLayerNotFound, path);
            p.subject = choice.layer;
            p.detail = layerNames(dataset);
            result.problems.push_back(std::move(p));
            return result;
        }
    }

    if (choice.featureIndex) {
        if (chosenLayer == nullptr) {
            if (dataset.GetLayerCount() != 1) {
                Problem p = inFile(ProblemCode::GisLayerNeeded, path);
                p.values = {double(dataset.GetLayerCount())};
                p.detail = layerNames(dataset);
                result.problems.push_back(std::move(p));
                return result;
            }
            chosenLayer = dataset.GetLayer(0);
        }
        chosenLayer->ResetReading();
        int index = 0;
        for (const auto &feature : *chosenLayer) {
            if (index == *choice.featureIndex) {
                importFeature(path, *chosenLayer, *feature, index, choice, result);
                return result;
            }
            ++index;
        }
        Problem p = inFile(ProblemCode::GisFeatureNotFound, path);
        p.subject = chosenLayer->GetName();
        p.index = *choice.featureIndex;
        p.values = {double(index)};
        result.problems.push_back(std::move(p));
        return result;
    }

    // No feature chosen: the only polygon of the layer (or of the file) is the field.
    std::size_t polygons = 0;
    OGRLayer *foundLayer = nullptr;
    int foundIndex = -1;
    for (OGRLayer *layer : dataset.GetLayers()) {
        if (chosenLayer != nullptr && layer != chosenLayer)
            continue;
        layer->ResetReading();
        int index = 0;
        for (const auto &feature : *layer) {
            std::unique_ptr<OGRGeometry> linear;
            if (!polygonsOf(feature->GetGeometryRef(), linear).empty()) {
                if (polygons++ == 0) {
                    foundLayer = layer;
                    foundIndex = index;
                }
            }
            ++index;
        }
    }
    if (polygons == 0) {
        Problem p = inFile(ProblemCode::GisNoPolygon, path);
        p.subject = chosenLayer != nullptr ? chosenLayer->GetName() : "";
        result.problems.push_back(std::move(p));
        return result;
    }
    if (polygons > 1) {
        Problem p = inFile(ProblemCode::GisSeveralPolygons, path);
        p.subject = chosenLayer != nullptr ? chosenLayer->GetName() : "";
        p.values = {double(polygons)};
        result.problems.push_back(std::move(p));
        return result;
    }
    foundLayer->ResetReading();
    int index = 0;
    for (const auto &candidate : *foundLayer) {
        if (index++ == foundIndex) {
            importFeature(path, *foundLayer, *candidate, foundIndex, choice, result);
            break;
        }
    }
    return result;
}

} // namespace furrow
