// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/implement_track.h"
#include "planning/plan.h"
#include "stats/timeline.h"
#include "widgets/field_painter.h"
#include "widgets/view_transform.h"

#include <QColor>
#include <QCoreApplication>
#include <QList>
#include <QMetaType>
#include <QPainterPath>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QPainter;

namespace furrow {

/// What of a plan the path view marks: nothing, one turn or one pass (indices into
/// Plan::turns and Plan::passes).
struct PlanHighlight {
    enum class Kind { None, Turn, Pass };
    Kind kind {Kind::None};
    int index {-1};

    static PlanHighlight turn(int index) { return {Kind::Turn, index}; }
    static PlanHighlight pass(int index) { return {Kind::Pass, index}; }
    bool operator==(const PlanHighlight &) const = default;
};

/// What the path's overlay drew, in pixels: for tests and for hit-testing.
struct PathPicture {
    QList<int> passNumbers;        ///< the 1-based numbers drawn, in the order of the passes
    QList<QRectF> passNumberBoxes; ///< the box of each
    int passNumbersHidden {0};     ///< numbers left out where they would cover another one
    QList<int> arrowPasses;        ///< the passes (0-based) given a driving-direction arrow
    QList<QPolygonF> arrows;       ///< each arrowhead; its first point is the tip
    QList<int> highlightedPieces;  ///< indices into Plan::pieces drawn highlighted
    QRectF highlightBounds;        ///< null when nothing is highlighted
    bool machineDrawn {false};     ///< the tractor and the implement at the playback time
    QPolygonF tractor;
    QPolygonF implement;
    QPointF machineAt;             ///< the tractor's reference point
    /// A plan on convex cells (Plan::cells), when the cells are shown; all empty otherwise.
    QList<QPolygonF> cellOutlines; ///< each cell's outline on screen, in the order of Plan::cells
    QList<int> badgeCells;         ///< the cells (into Plan::cells) given a badge, in that order
    QStringList badgeTexts;        ///< each badge's text: the 1-based driving order, "—" if not planned
    QList<QRectF> badgeBoxes;      ///< the box of each badge
    QList<int> unplannedCells;     ///< the cells tinted as not planned
    QList<int> transitArrowPieces; ///< the transit pieces (into Plan::pieces) given an arrow
    QList<QPolygonF> transitArrows; ///< each arrowhead; its first point is the tip
};

/// The path view's marks on top of the plan's path: pass numbers, driving-direction
/// arrows, the highlighted turn or pass, and the tractor with its implement at a moment of
/// the plan's timeline (core's Timeline, the same booking as the statistics). It also
/// tells what lies under a point of the path and what the tractor does at a time.
class PathOverlay {
    Q_DECLARE_TR_FUNCTIONS(PathOverlay)

public:
    static constexpr double kHighlightWidth = 9.0; // [px]
    static constexpr double kArrowSize = 10.0;     // [px] arrowhead length at most
    static constexpr double kSmallestArrow = 4.0;  // [px] arrows any smaller are left out
    static constexpr double kImplementDepth = 1.2; // [m] drawn depth of the implement's footprint

    /// A plan (or null); the highlight is cleared, playback is kept within the new plan.
    void setPlan(std::shared_ptr<const Plan> plan);
    const Plan *plan() const { return plan_.get(); }
    const Timeline &timeline() const { return timeline_; }

    void setPassNumbersVisible(bool visible) { passNumbers_ = visible; }
    bool passNumbersVisible() const { return passNumbers_; }
    void setDirectionArrowsVisible(bool visible) { arrows_ = visible; }
    bool directionArrowsVisible() const { return arrows_; }
    /// Whether a plan on convex cells (Plan::cells) shows them: each cell's outline, its
    /// place in the driving order in a badge (a cell not planned tinted, "—"), and an arrow
    /// on every transit between cells showing which way it is driven. On by default; a plan
    /// without cells draws nothing more.
    void setCellsVisible(bool visible) { cells_ = visible; }
    bool cellsVisible() const { return cells_; }
    /// False when the index is not in the plan (the highlight is then cleared).
    bool setHighlight(PlanHighlight highlight);
    PlanHighlight highlight() const { return highlight_; }
    /// The moment of the timeline to show the machine at; none hides it. [s]
    void setPlaybackTime(std::optional<double> seconds) { playbackTime_ = seconds; }
    std::optional<double> playbackTime() const { return playbackTime_; }

    PathPicture paint(QPainter &painter, const FieldStyle &style, bool outOfDate, const ViewTransform &view,
                      const QRectF &viewport) const;

    /// The drawable piece nearest to a point within `tolerance`, or -1. [m]
    int pieceAt(const Vec2 &metres, double tolerance) const;
    /// The pass (into Plan::passes) a working piece drives, or -1 (loops, turns, transits).
    int passOfPiece(int piece) const;
    /// The indices into Plan::pieces that a highlight covers.
    std::vector<int> piecesOf(PlanHighlight highlight) const;
    /// What a piece is, for the tooltip: its kind, its turn's type and why it was chosen,
    /// lengths and times.
    QString toolTip(int piece) const;
    /// The cell (into Plan::cells) under a point, or -1 (also for a plan without cells). [m]
    int cellAt(const Vec2 &metres) const;
    /// What a cell is, for the tooltip: its place in the driving order with its passes and
    /// turns, or that it is not planned and why (core's warning, as ProblemText words it).
    QString cellToolTip(int cell) const;
    /// The tooltip at a point: the piece's within `tolerance` (toolTip(pieceAt())), else that
    /// of the cell under it when the cells are shown; empty over nothing. [m]
    QString toolTipAt(const Vec2 &metres, double tolerance) const;
    /// Where a cell's badge goes: the centroid of its polygon, inside it as the cells are
    /// convex (the mean of its corners for a degenerate one). [m]
    static Vec2 cellAnchor(const PlanCell &cell);
    /// The cells' outline and badge colour, distinct from the boundary's and the path's.
    static QColor cellColour();

    /// What the tractor does at a time: "Working pass 3", "Turn 2: Ω turn …, reversing".
    QString activityText(double seconds) const;

    /// The tractor (tractorLength × tractorWidth) and the implement's footprint (its working
    /// width, kImplementDepth deep) at a pose, in metres, placed as core's envelope places
    /// them (stats/envelope.h): a mounted implement at the reference point, a trailed one
    /// where its middle runs on its own track, `implementCentre` with `implementHeading`.
    struct MachineOutline {
        std::vector<Vec2> tractor;
        std::vector<Vec2> implement;
    };
    static MachineOutline machineOutline(const Machine &machine, const Timeline::Pose &pose);
    static MachineOutline machineOutline(const Machine &machine, const Timeline::Pose &pose,
                                         const Vec2 &implementCentre, double implementHeading);
    /// Where the implement's middle is, and its heading, at a pose of the timeline: on the
    /// trailed implement's track (core's implementTrack), interpolated between its samples;
    /// for a mounted one the pose itself. [m], [rad]
    std::pair<Vec2, double> implementAt(const Timeline::Pose &pose) const;

private:
    std::shared_ptr<const Plan> plan_;
    Timeline timeline_;
    std::vector<int> passOfPiece_;
    std::vector<ImplementPose> implementTrack_; ///< a trailed plan's implement, else empty
    std::vector<double> pieceStart_;            // [m] arc length at each piece's start
    bool passNumbers_ {false};
    bool arrows_ {false};
    bool cells_ {true};
    PlanHighlight highlight_;
    std::vector<int> highlightPieces_;
    QPainterPath highlightPath_; // [m]
    std::optional<double> playbackTime_;
};

} // namespace furrow

Q_DECLARE_METATYPE(furrow::PlanHighlight)
