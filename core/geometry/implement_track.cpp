// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/implement_track.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// A trailed unit is sampled at least this many times per kinematic length: the doc's
// "steps <= 0.1 l_a" (../shared/docs/trailed-kinematics.md).
constexpr double kStepsPerKinematicLength = 10.0;
// Arcs are sampled so that the chord of the working width's outer edge stays this close to
// the arc (coverage flattens the footprint with the same error). [m]
constexpr double kChordError = 0.01;
// Without a step limit of the caller's, a straight is sampled finely only while the
// implement's centre is more than this off the tractor's line. [m]
constexpr double kAlignedOffset = 1e-4;
// Runge-Kutta substeps per sample on an arc: the ODE's scale is l_a, a sample is <= l_a / 10.
constexpr int kSubsteps = 2;

// dphi/ds on a forward arc of curvature kappa (no side slip at the implement's wheels).
double hitchRate(double phi, double kappa, double la) { return kappa - std::sin(phi) / la; }

// One RK4 step of length h on a forward arc.
double arcStep(double phi, double kappa, double la, double h)
{
    const double k1 = hitchRate(phi, kappa, la);
    const double k2 = hitchRate(phi + 0.5 * h * k1, kappa, la);
    const double k3 = hitchRate(phi + 0.5 * h * k2, kappa, la);
    const double k4 = hitchRate(phi + h * k3, kappa, la);
    return phi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// The exact decay on a straight: tan(phi/2) shrinks by e^(-h/l_a).
double straightStep(double phi, double la, double h)
{
    return 2.0 * std::atan(std::tan(0.5 * phi) * std::exp(-h / la));
}

int stepsFor(const PathPiece &piece, const Machine &machine, bool trailed, double maxStep)
{
    double step = std::isfinite(maxStep) && maxStep > 0.0 ? maxStep : piece.length;
    if (trailed)
        step = std::min(step, machine.kinematicLength / kStepsPerKinematicLength);
    if (piece.isArc()) {
        const double radius = 1.0 / std::abs(piece.curvature);
        const double outer = radius + 0.5 * machine.implementWidth;
        const double angle = 2.0 * std::acos(std::max(0.0, 1.0 - kChordError / outer));
        step = std::min(step, radius * std::max(angle, 1e-3));
    }
    if (!(step > 0.0))
        return 1;
    return std::max(1, int(std::ceil(piece.length / step - 1e-9)));
}

} // namespace

WidthSegment widthSegment(const ImplementPose &pose, double halfWidth)
{
    const Vec2 across = halfWidth * leftNormal(unitVector(pose.heading));
    return {pose.centre + across, pose.centre - across};
}

std::vector<ImplementPose> implementTrack(const std::vector<PathPiece> &pieces, const Machine &machine,
                                          double maxStep)
{
    const bool trailed = machine.hitch == Hitch::Trailed && machine.kinematicLength > 0.0;
    const double la = trailed ? machine.kinematicLength : 0.0;
    std::vector<ImplementPose> track;
    track.reserve(2 * pieces.size());
    // The implement's heading is the state (it does not jump where the path's yaw would);
    // within a piece the hitch angle phi = yaw - heading is integrated.
    double implementHeading = pieces.empty() ? 0.0 : pieces.front().heading; // [rad] starts aligned
    double phi = 0.0;       // [rad]
    bool held = false;      // phi is at the drawbar's stop
    double travelled = 0.0; // [m]
    auto sample = [&](const PathPiece &piece, int index, double along) {
        ImplementPose pose;
        pose.hitch = piece.pointAt(along);
        pose.tractorHeading = piece.headingAt(along);
        pose.s = travelled + along;
        pose.piece = index;
        pose.working = piece.speed == SpeedClass::Working;
        pose.jackKnifed = held;
        const Vec2 yaw = unitVector(pose.tractorHeading);
        if (trailed) {
            pose.heading = pose.tractorHeading - phi;
            pose.centre = pose.hitch - la * unitVector(pose.heading);
            pose.tractorRear = pose.hitch;
        } else {
            pose.heading = pose.tractorHeading;
            pose.centre = pose.hitch;
            pose.tractorRear = pose.hitch + machine.implementOffset * yaw;
        }
        track.push_back(pose);
    };
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PathPiece &piece = pieces[i];
        const int index = int(i);
        const bool forward = piece.gear == Gear::Forward;
        if (trailed && !forward) {
            // Pushed back, the implement is held straight (the doc's "keep phi = 0").
            phi = 0.0;
            held = false;
        } else {
            phi = wrapAngle(piece.heading - implementHeading);
            held = std::abs(phi) >= kMaximumHitchAngle;
            phi = std::clamp(phi, -kMaximumHitchAngle, kMaximumHitchAngle);
        }
        sample(piece, index, 0.0);
        const int steps = piece.length > 0.0 ? stepsFor(piece, machine, trailed, maxStep) : 0;
        const bool uniform = std::isfinite(maxStep) && maxStep > 0.0;
        for (int k = 1; k <= steps; ++k) {
            const double h = piece.length / steps;
            if (trailed && forward && !piece.isArc() && !uniform && la * std::abs(std::sin(phi)) <= kAlignedOffset) {
                // Aligned on a straight: the rest of it is the tractor's line (the decay is
                // exact over any length), so its end is the only sample needed.
                phi = straightStep(phi, la, piece.length * (steps - k + 1) / steps);
                sample(piece, index, piece.length);
                break;
            }
            if (trailed && forward) {
                if (!piece.isArc()) {
                    phi = straightStep(phi, la, h);
                } else {
                    for (int j = 0; j < kSubsteps; ++j)
                        phi = arcStep(phi, piece.curvature, la, h / kSubsteps);
                }
                held = std::abs(phi) >= kMaximumHitchAngle;
                phi = std::clamp(phi, -kMaximumHitchAngle, kMaximumHitchAngle);
            }
            sample(piece, index, piece.length * k / steps);
        }
        implementHeading = piece.endHeading() - phi;
        travelled += std::max(0.0, piece.length);
    }
    return track;
}

} // namespace furrow
