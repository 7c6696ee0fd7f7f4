// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view_transform.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

double clampScale(double scale)
{
    if (!std::isfinite(scale))
        return 1.0;
    return std::clamp(scale, ViewTransform::kMinimumScale, ViewTransform::kMaximumScale);
}

} // namespace

ViewTransform::ViewTransform(double scale, QPointF origin) : scale_(clampScale(scale)), origin_(origin) {}

ViewTransform ViewTransform::fitting(const QRectF &world, const QRectF &viewport)
{
    const double width = std::max(viewport.width(), 1.0);
    const double height = std::max(viewport.height(), 1.0);
    double scale = 1.0;
    if (world.width() > 0.0 && world.height() > 0.0)
        scale = std::min(width / world.width(), height / world.height());
    else if (world.width() > 0.0)
        scale = width / world.width();
    else if (world.height() > 0.0)
        scale = height / world.height();
    scale = clampScale(scale);
    const QPointF centre = world.center();
    const QPointF screenCentre = viewport.center();
    return ViewTransform(scale, {screenCentre.x() - scale * centre.x(), screenCentre.y() + scale * centre.y()});
}

QPointF ViewTransform::toScreen(QPointF metres) const
{
    return {origin_.x() + scale_ * metres.x(), origin_.y() - scale_ * metres.y()};
}

QPointF ViewTransform::toWorld(QPointF pixels) const
{
    return {(pixels.x() - origin_.x()) / scale_, (origin_.y() - pixels.y()) / scale_};
}

QRectF ViewTransform::toScreen(const QRectF &metres) const
{
    return QRectF(toScreen(metres.topLeft()), toScreen(metres.bottomRight())).normalized();
}

QRectF ViewTransform::toWorld(const QRectF &pixels) const
{
    return QRectF(toWorld(pixels.topLeft()), toWorld(pixels.bottomRight())).normalized();
}

QTransform ViewTransform::toQTransform() const
{
    return QTransform(scale_, 0.0, 0.0, -scale_, origin_.x(), origin_.y());
}

ViewTransform ViewTransform::zoomedAt(QPointF pixel, double factor) const
{
    const QPointF anchor = toWorld(pixel);
    const double scale = clampScale(scale_ * factor);
    return ViewTransform(scale, {pixel.x() - scale * anchor.x(), pixel.y() + scale * anchor.y()});
}

ViewTransform ViewTransform::panned(QPointF pixels) const
{
    return ViewTransform(scale_, origin_ + pixels);
}

} // namespace furrow
