// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/implement_track.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// A trailed unit is sampled at least this many times per kinematic length: the doc's
// "steps <= 0.1 l_a" (../shared/docs/trailed-kinematics.md), where the implement's heading
// still swings after a change of curvature...
constexpr double kStepsPerKinematicLength = 10.0;
// ...but never finer than this: the hitch angle is integrated exactly, so the step only sets
// where the implement is drawn, and a unit whose implement runs within a few centimetres of
// the hitch (l_a = 1 mm is valid) follows the tractor's yaw within l_a / R. Sampled at l_a / 10,
// its track had ten thousand samples a metre and one fuzzed plan took two minutes. [m]
constexpr double kLeastTrailedStep = 0.1;
// Arcs are sampled so that the chord of the working width's outer edge stays this close to
// the arc (coverage flattens the footprint with the same error). [m]
constexpr double kChordError = 0.01;
// Without a step limit of the caller's, a straight is sampled finely only while the
// implement's centre is more than this off the tractor's line. [m]
constexpr double kAlignedOffset = 1e-4;

// The exact hitch angle after h metres forward on an arc of curvature kappa, from phi.
// dphi/ds = kappa - sin(phi) / l_a becomes, in t = tan(phi / 2), the Riccati equation
// dt/ds = a t^2 - t / l_a + a with a = kappa / 2, which has closed forms:
// - |kappa| l_a < 1: the implement settles where t is the stable root r = kappa / (1/l_a + sqrt(D)),
//   D = 1/l_a^2 - kappa^2, and d = t - r decays as d E / (1 - a d (1 - E) / sqrt(D)),
//   E = e^(-sqrt(D) h);
// - |kappa| l_a = 1: the double root r = sign(kappa), d h-> d / (1 - a d h);
// - |kappa| l_a > 1: no rest short of the drawbar's stop; t = m + (w / a) tan(theta0 + w h)
//   with m = 1 / (kappa l_a), w = sqrt(kappa^2 - 1/l_a^2) / 2, until t passes the stop.
// Exact for any h, so a coarse step never makes it unstable as Runge-Kutta was past h ~ 2.8 l_a.
double arcStep(double phi, double kappa, double la, double h)
{
    const double limit = std::tan(0.5 * kMaximumHitchAngle);
    const double t0 = std::tan(0.5 * std::clamp(phi, -kMaximumHitchAngle, kMaximumHitchAngle));
    const double a = 0.5 * kappa;
    const double inverse = 1.0 / la;
    const double D = inverse * inverse - kappa * kappa;
    double t = t0;
    if (std::abs(kappa) * la < 1.0 - 1e-9) {
        const double root = std::sqrt(D);
        const double rest = kappa / (inverse + root);
        const double d = t0 - rest;
        const double E = std::exp(-root * h);
        t = rest + d * E / (1.0 - a * d * (1.0 - E) / root);
    } else if (std::abs(kappa) * la <= 1.0 + 1e-9) {
        const double rest = kappa > 0.0 ? 1.0 : -1.0;
        const double d = t0 - rest;
        const double denominator = 1.0 - a * d * h;
        t = denominator > 0.0 ? rest + d / denominator : rest;
    } else {
        const double m = inverse / kappa;
        const double w = 0.5 * std::sqrt(-D);
        // t grows (kappa > 0) or falls (kappa < 0) monotonically towards the stop.
        const double theta = std::atan((t0 - m) * a / w) + w * h;
        t = theta >= 0.5 * kPi ? (kappa > 0.0 ? limit : -limit) : m + w / a * std::tan(theta);
    }
    if (!std::isfinite(t))
        t = kappa > 0.0 ? limit : -limit;
    // At the stop exactly, so that the caller sees it held.
    if (t >= limit)
        return kMaximumHitchAngle;
    if (t <= -limit)
        return -kMaximumHitchAngle;
    return 2.0 * std::atan(t);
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
        step = std::min(step, std::max(kLeastTrailedStep, machine.kinematicLength / kStepsPerKinematicLength));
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
                    phi = arcStep(phi, piece.curvature, la, h);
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
