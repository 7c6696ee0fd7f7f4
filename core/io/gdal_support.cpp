// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/gdal_support.h"

#include <cpl_error.h>

#include <mutex>

namespace furrow::gdal {

void ensureRegistered()
{
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

ErrorCapture::ErrorCapture()
{
    CPLPushErrorHandlerEx(&ErrorCapture::handler, this);
}

ErrorCapture::~ErrorCapture()
{
    CPLPopErrorHandler();
}

void ErrorCapture::handler(CPLErr level, CPLErrorNum, const char *message)
{
    if (level < CE_Warning || message == nullptr)
        return; // debug output
    auto *self = static_cast<ErrorCapture *>(CPLGetErrorHandlerUserData());
    if (self != nullptr && (level >= CE_Failure || self->m_lastError.empty()))
        self->m_lastError = message;
}

std::string ErrorCapture::lastErrorOr(const std::string &fallback) const
{
    return m_lastError.empty() ? fallback : m_lastError;
}

OGRSpatialReference wgs84LongitudeLatitude()
{
    OGRSpatialReference reference;
    reference.SetWellKnownGeogCS("WGS84");
    reference.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return reference;
}

} // namespace furrow::gdal
