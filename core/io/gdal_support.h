// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every use of GDAL/OGR in Furrow shares: the drivers registered once, GDAL's own
// messages caught (never printed) so they can go into a Problem, and owning handles.

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <memory>
#include <string>

namespace furrow::gdal {

/// Registers GDAL's drivers, once, safely from any thread.
void ensureRegistered();

/// While it lives, GDAL's errors and warnings on this thread are collected instead of being
/// written to stderr. The last error is what files' problems quote as their detail.
class ErrorCapture {
public:
    ErrorCapture();
    ~ErrorCapture();
    ErrorCapture(const ErrorCapture &) = delete;
    ErrorCapture &operator=(const ErrorCapture &) = delete;

    /// GDAL's last error message on this thread since the capture began, or empty.
    const std::string &lastError() const { return m_lastError; }
    /// `fallback` when GDAL said nothing.
    std::string lastErrorOr(const std::string &fallback) const;

private:
    static void handler(CPLErr level, CPLErrorNum number, const char *message);
    std::string m_lastError;
};

struct DatasetCloser {
    void operator()(GDALDataset *dataset) const { GDALClose(GDALDataset::ToHandle(dataset)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

struct TransformationDeleter {
    void operator()(OGRCoordinateTransformation *t) const { OGRCoordinateTransformation::DestroyCT(t); }
};
using TransformationPtr = std::unique_ptr<OGRCoordinateTransformation, TransformationDeleter>;

/// WGS 84 with longitude first (the axis order of GeoJSON, KML and Furrow's GeoReference).
OGRSpatialReference wgs84LongitudeLatitude();

} // namespace furrow::gdal
