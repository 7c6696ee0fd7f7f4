// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointF>
#include <QRectF>
#include <QTransform>

namespace furrow {

/// How the field's local plane (metres, y up) lies on a widget (pixels, y down).
///
/// One scale for both axes, so the field is always drawn to scale: screen = origin +
/// scale * (x, -y). The field view, the path view and exported pictures share it.
class ViewTransform {
public:
    /// Zoom limits. [px/m] 1e-4 shows a country; 1e3 shows a millimetre per pixel.
    static constexpr double kMinimumScale = 1e-4;
    static constexpr double kMaximumScale = 1e3;

    ViewTransform() = default;
    ViewTransform(double scale, QPointF origin);

    /// The transform that shows `world` (metres) as large as fits in `viewport` (pixels),
    /// centred. An empty or degenerate `world` is centred at the scale that fits its
    /// larger side, or at 1 px/m when it is a single point.
    static ViewTransform fitting(const QRectF &world, const QRectF &viewport);

    double scale() const { return scale_; } // [px/m]
    QPointF origin() const { return origin_; } // [px] where the local (0, 0) lies

    QPointF toScreen(QPointF metres) const;
    QPointF toWorld(QPointF pixels) const;
    QRectF toScreen(const QRectF &metres) const;
    QRectF toWorld(const QRectF &pixels) const;
    QTransform toQTransform() const;

    /// The scale multiplied by `factor` (clamped to the limits), keeping the world point
    /// under `pixel` where it is.
    ViewTransform zoomedAt(QPointF pixel, double factor) const;
    /// Shifted on screen by `pixels`.
    ViewTransform panned(QPointF pixels) const;

private:
    double scale_ {1.0};
    QPointF origin_;
};

} // namespace furrow
