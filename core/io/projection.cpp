// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/projection.h"

#include "io/json.h"

#include <proj.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace furrow {

namespace {

constexpr const char *kWgs84 = "EPSG:4326";
constexpr double kMaximumLongitude = 180.0; // [deg]
constexpr double kMaximumLatitude = 90.0;   // [deg]

struct ContextDeleter {
    void operator()(PJ_CONTEXT *context) const { proj_context_destroy(context); }
};
struct TransformationDeleter {
    void operator()(PJ *transformation) const { proj_destroy(transformation); }
};
using Transformation = std::unique_ptr<PJ, TransformationDeleter>;

// One PROJ context for one call: contexts must not be shared between threads, and PROJ's
// messages are collected here instead of going to stderr.
class Session {
public:
    Session() : context_(proj_context_create())
    {
        if (!context_)
            return;
        proj_log_func(context_.get(), &messages_, &Session::collect);
        proj_log_level(context_.get(), PJ_LOG_ERROR);
        proj_context_set_enable_network(context_.get(), 0); // Furrow never downloads grids
    }

    PJ_CONTEXT *context() const { return context_.get(); }

    // WGS 84 longitude/latitude (in that order, degrees) to the plane `definition`.
    Transformation transformation(const std::string &definition)
    {
        if (!context_)
            return nullptr;
        Transformation raw(proj_create_crs_to_crs(context(), kWgs84, definition.c_str(), nullptr));
        if (!raw)
            return nullptr;
        // EPSG:4326 is latitude first; Furrow, like GeoJSON, puts longitude first.
        return Transformation(proj_normalize_for_visualization(context(), raw.get()));
    }

    std::string reason() const
    {
        if (!messages_.empty())
            return messages_;
        if (!context_)
            return "PROJ could not start";
        const int error = proj_context_errno(context());
        const char *text = error ? proj_context_errno_string(context(), error) : nullptr;
        return text ? text : "unknown PROJ error";
    }

private:
    static void collect(void *data, int, const char *message)
    {
        auto *messages = static_cast<std::string *>(data);
        if (!messages->empty())
            *messages += "; ";
        *messages += message ? message : "";
    }

    std::unique_ptr<PJ_CONTEXT, ContextDeleter> context_;
    std::string messages_;
};

Problem projectionFailed(std::string reason)
{
    Problem p {ProblemCode::ProjectionFailed};
    p.detail = std::move(reason);
    return p;
}

bool onEarth(double longitude, double latitude)
{
    return std::isfinite(longitude) && std::isfinite(latitude) && std::abs(longitude) <= kMaximumLongitude
        && std::abs(latitude) <= kMaximumLatitude;
}

Problem outOfRange(double longitude, double latitude, int index)
{
    Problem p {ProblemCode::GeoJsonCoordinateOutOfRange};
    p.index = index;
    p.values = {longitude, latitude};
    return p;
}

// Wraps a longitude difference into [-180, 180), so fields across the antimeridian stay whole.
double wrapLongitude(double degrees) { return degrees - 360.0 * std::floor((degrees + 180.0) / 360.0); }

// Runs every point through `transformation` in `direction`; the problems when one fails.
Problems transform(Session &session, PJ *transformation, PJ_DIRECTION direction, const std::vector<Vec2> &in,
                   std::vector<Vec2> &out)
{
    out.clear();
    out.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        proj_errno_reset(transformation);
        const PJ_COORD result = proj_trans(transformation, direction, proj_coord(in[i].x(), in[i].y(), 0.0, 0.0));
        if (proj_errno(transformation) != 0 || !std::isfinite(result.xy.x) || !std::isfinite(result.xy.y)) {
            Problem p = projectionFailed(session.reason());
            p.index = int(i);
            return {p};
        }
        out.emplace_back(result.xy.x, result.xy.y);
    }
    return {};
}

// Every point off the Earth's longitude/latitude ranges, by its index.
Problems offEarth(const std::vector<Vec2> &longitudeLatitude)
{
    Problems problems;
    for (std::size_t i = 0; i < longitudeLatitude.size(); ++i) {
        const Vec2 &p = longitudeLatitude[i];
        if (!onEarth(p.x(), p.y()))
            problems.push_back(outOfRange(p.x(), p.y(), int(i)));
    }
    return problems;
}

// The points through a local plane (a PROJ definition): PJ_FWD from longitude/latitude onto
// it, PJ_INV back.
Loaded<std::vector<Vec2>> throughPlane(const std::vector<Vec2> &points, const std::string &definition,
                                       PJ_DIRECTION direction)
{
    Loaded<std::vector<Vec2>> result;
    Session session;
    const Transformation transformation = session.transformation(definition);
    if (!transformation) {
        result.problems.push_back(projectionFailed(session.reason()));
        return result;
    }
    std::vector<Vec2> out;
    result.problems = transform(session, transformation.get(), direction, points, out);
    if (result.problems.empty())
        result.value = std::move(out);
    return result;
}

} // namespace

std::string localPlaneDefinition(double originLongitude, double originLatitude)
{
    return "+proj=tmerc +lat_0=" + json::formatNumber(originLatitude) + " +lon_0=" + json::formatNumber(originLongitude)
         + " +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs +type=crs";
}

Loaded<Projected> projectToLocal(const std::vector<Vec2> &longitudeLatitude)
{
    Loaded<Projected> result;
    result.problems = offEarth(longitudeLatitude);
    if (!result.problems.empty())
        return result;

    // Centre of the bounding box, longitudes taken relative to the first point.
    double west = 0.0, east = 0.0, south = 0.0, north = 0.0;
    if (!longitudeLatitude.empty()) {
        const double first = longitudeLatitude.front().x();
        west = east = first;
        south = north = longitudeLatitude.front().y();
        for (const Vec2 &p : longitudeLatitude) {
            const double longitude = first + wrapLongitude(p.x() - first);
            west = std::min(west, longitude);
            east = std::max(east, longitude);
            south = std::min(south, p.y());
            north = std::max(north, p.y());
        }
    }
    GeoReference reference;
    reference.originLongitude = wrapLongitude(0.5 * (west + east));
    reference.originLatitude = 0.5 * (south + north);
    reference.projection = localPlaneDefinition(reference.originLongitude, reference.originLatitude);

    Loaded<std::vector<Vec2>> points = throughPlane(longitudeLatitude, reference.projection, PJ_FWD);
    result.problems = std::move(points.problems);
    if (points.value)
        result.value = Projected {std::move(*points.value), reference};
    return result;
}

namespace {

// The reference's plane; files from before the projection was kept name only the origin.
std::string planeDefinition(const GeoReference &reference)
{
    return reference.projection.empty() ? localPlaneDefinition(reference.originLongitude, reference.originLatitude)
                                        : reference.projection;
}

} // namespace

Loaded<std::vector<Vec2>> projectToPlane(const std::vector<Vec2> &longitudeLatitude, const GeoReference &reference)
{
    Loaded<std::vector<Vec2>> result;
    result.problems = offEarth(longitudeLatitude);
    if (!result.problems.empty())
        return result;
    return throughPlane(longitudeLatitude, planeDefinition(reference), PJ_FWD);
}

Loaded<std::vector<Vec2>> projectToWgs84(const std::vector<Vec2> &local, const GeoReference &reference)
{
    return throughPlane(local, planeDefinition(reference), PJ_INV);
}

Problems checkGeoReference(const GeoReference &reference)
{
    if (!onEarth(reference.originLongitude, reference.originLatitude))
        return {outOfRange(reference.originLongitude, reference.originLatitude, -1)};
    const Loaded<std::vector<Vec2>> back = projectToWgs84({Vec2(0.0, 0.0)}, reference);
    return back.problems;
}

Expected<GeoReference, Problems> geoReferenceAt(const Vec2 &longitudeLatitude)
{
    GeoReference reference {longitudeLatitude.x(), longitudeLatitude.y(),
                            localPlaneDefinition(longitudeLatitude.x(), longitudeLatitude.y())};
    if (Problems problems = checkGeoReference(reference); !problems.empty())
        return problems;
    return reference;
}

} // namespace furrow
