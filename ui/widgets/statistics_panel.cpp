// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/statistics_panel.h"

#include "io/cell_table.h"
#include "text/problem_text.h"
#include "widgets/display_units.h"
#include "widgets/field_painter.h"
#include "widgets/project_document.h"

#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>

namespace furrow {

namespace {

constexpr double kMetresPerKilometre = 1000.0;
constexpr int kSecondsPerMinute = 60;
constexpr int kSecondsPerHour = 3600;
// Unworked areas below this are rounding, not gaps worth a line. [m2]
constexpr double kSmallestAreaShown = 0.01;

constexpr int kKeyRole = Qt::UserRole;
constexpr int kItemRole = Qt::UserRole + 1;

// Wraps the first column's text at its width. QTreeView asks its delegate for a row's size
// without the column's width, so the default delegate never wraps and elides instead.
class WrappingDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        // Only the stretched first column wraps: the others are sized to their contents,
        // which must not depend on their width.
        const auto *view = qobject_cast<const QTreeView *>(option.widget);
        if (!view || index.column() != 0)
            return QStyledItemDelegate::sizeHint(option, index);
        int depth = view->rootIsDecorated() ? 1 : 0;
        for (QModelIndex parent = index.parent(); parent.isValid(); parent = parent.parent())
            ++depth;
        const bool spanned = view->isFirstColumnSpanned(index.row(), index.parent());
        const int width = (spanned ? view->viewport()->width() : view->header()->sectionSize(0))
            - depth * view->indentation();
        QStyleOptionViewItem wrapped(option);
        // The style wraps only within a valid rectangle; the height is what it measures.
        wrapped.rect = QRect(0, 0, std::max(width, 1), QWIDGETSIZE_MAX);
        wrapped.features |= QStyleOptionViewItem::WrapText;
        return QStyledItemDelegate::sizeHint(wrapped, index);
    }
};

// The figures take this share of the panel's height, the list of passes and turns the rest.
constexpr int kFiguresStretch = 3;
constexpr int kItemsStretch = 2;
constexpr int kItemsMeasured = 64;

} // namespace

StatisticsPanel::StatisticsPanel(ProjectDocument *document, QWidget *parent)
    : QWidget(parent), document_(document), status_(new QLabel(this)), tree_(new QTreeWidget(this)),
      items_(new QTreeWidget(this))
{
    status_->setObjectName(QStringLiteral("planStatus"));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::PlainText);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    status_->setMargin(4);
    status_->setFrameShape(QFrame::StyledPanel);
    tree_->setObjectName(QStringLiteral("statisticsTree"));
    tree_->setColumnCount(2);
    tree_->setHeaderLabels({tr("Figure"), tr("Value")});
    tree_->setRootIsDecorated(false);
    tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    // The figures always show whole, and so do the labels: in a narrow dock (or a longer
    // language) they wrap onto more lines rather than being cut.
    tree_->setUniformRowHeights(false);
    tree_->setWordWrap(true);
    tree_->setTextElideMode(Qt::ElideNone);
    tree_->header()->setStretchLastSection(false);
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    tree_->setAccessibleName(tr("Plan figures"));

    items_->setObjectName(QStringLiteral("planItems"));
    items_->setColumnCount(3);
    items_->setHeaderLabels({tr("Pass or turn"), tr("Length"), tr("Time")});
    items_->setRootIsDecorated(false);
    // Hundreds of rows, refilled at every re-plan of a drag: one line each (uniform rows
    // are laid out without asking every row), the whole title and reason in its tooltip.
    items_->setUniformRowHeights(true);
    items_->setTextElideMode(Qt::ElideRight);
    items_->setSelectionMode(QAbstractItemView::SingleSelection);
    items_->header()->setStretchLastSection(false);
    items_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    items_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    items_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    // Sized to the rows in view and this many more, not to every one of hundreds.
    items_->header()->setResizeContentsPrecision(kItemsMeasured);
    items_->setAccessibleName(tr("Passes and turns"));
    connect(items_, &QTreeWidget::itemSelectionChanged, this, &StatisticsPanel::onItemSelectionChanged);
    // A wrapped row's height depends on its column's width: lay the rows out again when the
    // dock (and so the stretched column) is resized.
    tree_->setItemDelegate(new WrappingDelegate(tree_));
    connect(tree_->header(), &QHeaderView::sectionResized, tree_, [this] { tree_->doItemsLayout(); });

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(status_);
    layout->addWidget(tree_, kFiguresStretch);
    layout->addWidget(items_, kItemsStretch);

    connect(document_, &ProjectDocument::planStarted, this, &StatisticsPanel::refresh);
    connect(document_, &ProjectDocument::planReady, this, &StatisticsPanel::refresh);
    connect(document_, &ProjectDocument::planFailed, this, &StatisticsPanel::refresh);
    // The areas are worded in the unit of the preferences: a new unit rewords them.
    connect(DisplayUnits::instance(), &DisplayUnits::areaUnitChanged, this, [this] {
        shown_.reset();
        refresh();
    });
    refresh();
}

QString StatisticsPanel::lengthText(double metres, const QLocale &locale)
{
    if (std::abs(metres) >= kMetresPerKilometre)
        return tr("%1 m (%2 km)")
            .arg(locale.toString(metres, 'f', 1), locale.toString(metres / kMetresPerKilometre, 'f', 2));
    return tr("%1 m").arg(locale.toString(metres, 'f', 1));
}

QString StatisticsPanel::durationText(double seconds, const QLocale &locale)
{
    if (!std::isfinite(seconds))
        return locale.toString(seconds);
    if (std::abs(seconds) < kSecondsPerMinute)
        return tr("%1 s").arg(locale.toString(seconds, 'f', 1));
    // Shieh (1993) gives times in seconds; people read hours and minutes: both.
    const qint64 whole = qint64(std::llround(std::abs(seconds)));
    const qint64 hours = whole / kSecondsPerHour;
    const qint64 minutes = whole % kSecondsPerHour / kSecondsPerMinute;
    const qint64 rest = whole % kSecondsPerMinute;
    const QString clock = QStringLiteral("%1%2:%3:%4")
                              .arg(seconds < 0 ? QStringLiteral("-") : QString())
                              .arg(hours)
                              .arg(minutes, 2, 10, QLatin1Char('0'))
                              .arg(rest, 2, 10, QLatin1Char('0'));
    return tr("%1 (%2 s)").arg(clock, locale.toString(seconds, 'f', 0));
}

QString StatisticsPanel::percentText(double ratio, const QLocale &locale)
{
    return tr("%1 %").arg(locale.toString(ratio * 100.0, 'f', 1));
}

QString StatisticsPanel::unworkedReasonText(UnworkedArea::Reason reason)
{
    switch (reason) {
    case UnworkedArea::Reason::LTurnCorner:
        return tr("Corners cut by L turns");
    case UnworkedArea::Reason::CornerTip:
        return tr("Corner tips");
    case UnworkedArea::Reason::CornerSliver:
        return tr("Corner slivers");
    case UnworkedArea::Reason::SequencingRemainder:
        return tr("Strip past the last pass");
    case UnworkedArea::Reason::TooTightForLoops:
        return tr("Centre too tight for loops");
    case UnworkedArea::Reason::Unexplained:
        return tr("Unexplained gaps");
    case UnworkedArea::Reason::ImplementOffTrack:
        return tr("Beside a trailed implement off the tractor's line");
    case UnworkedArea::Reason::ObstacleMargin:
        return tr("Within obstacles' safety margins");
    case UnworkedArea::Reason::CellNotPlanned:
        return tr("Cells not planned");
    }
    return tr("Other gaps");
}

QString StatisticsPanel::unworkedReasonExplanation(UnworkedArea::Reason reason)
{
    switch (reason) {
    case UnworkedArea::Reason::LTurnCorner:
        return tr("An L turn cuts the corner of the field (Shieh 1993 uses it only when asked for).");
    case UnworkedArea::Reason::CornerTip:
        return tr("The tip of a field corner that the outermost loop's corner turns do not reach.");
    case UnworkedArea::Reason::CornerSliver:
        return tr("The outer corner of a swath that the overshoot of an α or Δ turn does not reach.");
    case UnworkedArea::Reason::SequencingRemainder:
        return tr("Rule 7 ends the passes up to one spacing short of the farthest corner; the strip beyond "
                  "the last pass is left (see “Work the last strip with an overlapping pass” in the setup).");
    case UnworkedArea::Reason::TooTightForLoops:
        return tr("Inside the innermost loop the machine can turn in.");
    case UnworkedArea::Reason::Unexplained:
        return tr("A gap the planner did not mean to leave; please report it with this field.");
    case UnworkedArea::Reason::ImplementOffTrack:
        return tr("A trailed implement follows its hitch: after a turn it swings in behind the tractor for a "
                  "few kinematic lengths, and on a curve it cuts inside, so it misses land beside its pass.");
    case UnworkedArea::Reason::ObstacleMargin:
        return tr("Land within an obstacle's safety margin, which the whole machine keeps clear of.");
    case UnworkedArea::Reason::CellNotPlanned:
        return tr("A part (cell) of the field too small or too narrow for any plan of this machine.");
    }
    return QString();
}

QString StatisticsPanel::unworkedReasonKey(UnworkedArea::Reason reason)
{
    switch (reason) {
    case UnworkedArea::Reason::LTurnCorner:
        return QStringLiteral("l_turn_corner");
    case UnworkedArea::Reason::CornerTip:
        return QStringLiteral("corner_tip");
    case UnworkedArea::Reason::CornerSliver:
        return QStringLiteral("corner_sliver");
    case UnworkedArea::Reason::SequencingRemainder:
        return QStringLiteral("sequencing_remainder");
    case UnworkedArea::Reason::TooTightForLoops:
        return QStringLiteral("too_tight_for_loops");
    case UnworkedArea::Reason::Unexplained:
        return QStringLiteral("unexplained");
    case UnworkedArea::Reason::ImplementOffTrack:
        return QStringLiteral("implement_off_track");
    case UnworkedArea::Reason::ObstacleMargin:
        return QStringLiteral("obstacle_margin");
    case UnworkedArea::Reason::CellNotPlanned:
        return QStringLiteral("cell_not_planned");
    }
    return QStringLiteral("other");
}

QString StatisticsPanel::turnReasonText(TurnReason reason)
{
    switch (reason) {
    case TurnReason::Restricted:
        return tr("The plan settings restrict the turns to this one.");
    case TurnReason::RuleU:
        return tr("Shieh's rule 4: the turning radius is at most half the pass spacing, so a U turn.");
    case TurnReason::RuleOmega:
        return tr("Shieh's rule 4: no U turn fits between the passes and the headland is wide enough for an Ω "
                  "turn.");
    case TurnReason::RuleReverse:
        return tr("Shieh's rule 4: no U turn fits between the passes and the headland is too narrow for an Ω "
                  "turn, so a reverse turn.");
    case TurnReason::RoomForAlpha:
        return tr("Shieh's rule 3: there is room for the α turn's loop on both sides of the corner.");
    case TurnReason::NoRoomDelta:
        return tr("Shieh's rule 3: no room for the α turn's loop, so a Δ turn.");
    case TurnReason::OutermostLoop:
        return tr("Shieh's rule 3: the corners of the outermost loop use the sequence of Fig. 1.");
    case TurnReason::Fastest:
        return tr("The fastest of the turns that fit (turn policy “fastest”).");
    case TurnReason::FallbackFits:
        return tr("The rule's turn leaves the field here; this is the quickest turn that stays inside.");
    case TurnReason::ShallowCorner:
        return tr("A corner under 3°: a plain curve; the sliver it leaves is reported as unworked.");
    case TurnReason::ImplementReach:
        return tr("A trailed implement runs its kinematic length behind the tractor: the turn drives on past "
                  "the corner and back onto the next edge before it, far enough for the implement to work the "
                  "corner, as far as the field allows.");
    }
    return QString();
}

QString StatisticsPanel::turnTitle(const Plan &plan, int turn)
{
    if (turn < 0 || std::size_t(turn) >= plan.turns.size())
        return QString();
    const PlanTurn &t = plan.turns[std::size_t(turn)];
    const QString name = ProblemText::turnName(furrow::name(t.type));
    const QLocale locale;
    if (t.pass >= 0)
        return tr("Turn %1: %2 at the end of pass %3")
            .arg(locale.toString(turn + 1), name, locale.toString(t.pass + 1));
    if (t.loop >= 0)
        return tr("Turn %1: %2 on loop %3").arg(locale.toString(turn + 1), name, locale.toString(t.loop + 1));
    return tr("Turn %1: %2").arg(locale.toString(turn + 1), name);
}

QString StatisticsPanel::passTitle(const Plan &plan, int pass)
{
    const QLocale locale;
    return tr("Pass %1 of %2").arg(locale.toString(pass + 1), locale.toString(qsizetype(plan.passes.size())));
}

void StatisticsPanel::fillItems(const Plan &plan)
{
    const QLocale locale;
    const QSignalBlocker blocker(items_);
    items_->clear();
    const auto add = [this](const QString &title, const QString &length, const QString &time, PlanHighlight item,
                            const QString &toolTip) {
        auto *row = new QTreeWidgetItem(items_, {title, length, time});
        row->setData(0, kItemRole, QVariant::fromValue(item));
        row->setToolTip(0, toolTip.isEmpty() ? title : toolTip);
        row->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        row->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    };
    // In driving order: every pass before the turn at its end.
    std::size_t nextPass = 0;
    const auto addPassesUpTo = [&](std::size_t last) {
        for (; nextPass <= last && nextPass < plan.passes.size(); ++nextPass) {
            const PlanPass &pass = plan.passes[nextPass];
            add(passTitle(plan, int(nextPass)), lengthText((pass.end - pass.start).norm(), locale), QString(),
                PlanHighlight::pass(int(nextPass)), QString());
        }
    };
    for (std::size_t t = 0; t < plan.turns.size(); ++t) {
        const PlanTurn &turn = plan.turns[t];
        if (turn.pass >= 0)
            addPassesUpTo(std::size_t(turn.pass));
        add(turnTitle(plan, int(t)), lengthText(turn.length, locale), durationText(turn.time, locale),
            PlanHighlight::turn(int(t)), turnTitle(plan, int(t)) + QLatin1Char('\n') + turnReasonText(turn.reason));
    }
    addPassesUpTo(plan.passes.size());
}

QList<PlanHighlight> StatisticsPanel::listedItems() const
{
    QList<PlanHighlight> result;
    for (int i = 0; i < items_->topLevelItemCount(); ++i)
        result << items_->topLevelItem(i)->data(0, kItemRole).value<PlanHighlight>();
    return result;
}

void StatisticsPanel::onItemSelectionChanged()
{
    const QList<QTreeWidgetItem *> selected = items_->selectedItems();
    emit highlightRequested(selected.isEmpty() ? PlanHighlight {}
                                               : selected.front()->data(0, kItemRole).value<PlanHighlight>());
}

void StatisticsPanel::selectItem(PlanHighlight item)
{
    // Selected from outside (the view): no request back.
    const QSignalBlocker blocker(items_);
    for (int i = 0; i < items_->topLevelItemCount(); ++i) {
        QTreeWidgetItem *row = items_->topLevelItem(i);
        if (row->data(0, kItemRole).value<PlanHighlight>() == item) {
            items_->setCurrentItem(row);
            items_->scrollToItem(row);
            return;
        }
    }
    items_->clearSelection();
}

QTreeWidgetItem *StatisticsPanel::addSection(const QString &title)
{
    auto *item = new QTreeWidgetItem(tree_, {title});
    QFont font = item->font(0);
    font.setBold(true);
    item->setFont(0, font);
    item->setFirstColumnSpanned(true);
    item->setFlags(Qt::ItemIsEnabled);
    item->setExpanded(true);
    return item;
}

QTreeWidgetItem *StatisticsPanel::addRow(QTreeWidgetItem *parent, const QString &key, const QString &label,
                                         const QString &value)
{
    auto *item = new QTreeWidgetItem(parent, {label, value});
    item->setData(0, kKeyRole, key);
    item->setToolTip(0, label); // whole, when a narrow dock elides it
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QTreeWidgetItem *StatisticsPanel::find(const QString &key) const
{
    for (QTreeWidgetItemIterator it(tree_); *it; ++it)
        if ((*it)->data(0, kKeyRole).toString() == key)
            return *it;
    return nullptr;
}

QString StatisticsPanel::valueText(const QString &key) const
{
    const QTreeWidgetItem *item = find(key);
    return item ? item->text(1) : QString();
}

QString StatisticsPanel::labelText(const QString &key) const
{
    const QTreeWidgetItem *item = find(key);
    return item ? item->text(0) : QString();
}

QStringList StatisticsPanel::keys() const
{
    QStringList result;
    for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
        const QString key = (*it)->data(0, kKeyRole).toString();
        if (!key.isEmpty())
            result << key;
    }
    return result;
}

QString StatisticsPanel::statusText() const { return status_->isHidden() ? QString() : status_->text(); }

void StatisticsPanel::fill(const Plan &plan)
{
    const QLocale locale;
    const PlanStatistics &stats = plan.statistics;
    tree_->clear();

    QTreeWidgetItem *figures = addSection(tr("Path and time (Shieh 1993)"));
    addRow(figures, QStringLiteral("netLength"), tr("Net working path"), lengthText(stats.netLength, locale));
    addRow(figures, QStringLiteral("netTime"), tr("Net working time"), durationText(stats.netTime, locale));
    addRow(figures, QStringLiteral("turningLength"), tr("Turning path"), lengthText(stats.turningLength, locale));
    addRow(figures, QStringLiteral("turningTime"), tr("Turning time (with gear shifts)"),
           durationText(stats.turningTime, locale));
    addRow(figures, QStringLiteral("totalTime"), tr("Total time"), durationText(stats.totalTime, locale));
    addRow(figures, QStringLiteral("efficiency"), tr("Field efficiency (net / total time)"),
           percentText(stats.efficiency, locale));
    // What the automatic choices minimise (core's stats/objective.h).
    QTreeWidgetItem *cleanup = addRow(figures, QStringLiteral("cleanupTime"), tr("Working the unworked land afterwards"),
                                      durationText(stats.cleanupTime, locale));
    cleanup->setToolTip(0, tr("The unworked area at the implement's width and the working speed, and %1 to come back "
                              "and set up at each of the %n unworked place(s)",
                              nullptr, stats.unworkedPlaces)
                               .arg(durationText(plan.machine.unworkedSetUpTime, locale)));
    QTreeWidgetItem *objective = addRow(figures, QStringLiteral("objective"), tr("Total time with the unworked land"),
                                        durationText(stats.objective, locale));
    objective->setToolTip(0, tr("What the automatic direction and headland minimise: the total time and the time to "
                                "work the unworked land afterwards"));

    QTreeWidgetItem *driving = addSection(tr("Driving"));
    addRow(driving, QStringLiteral("passes"), tr("Passes"), locale.toString(stats.passes));
    addRow(driving, QStringLiteral("loops"), tr("Headland loops"), locale.toString(stats.loops));
    if (plan.headlandWidth > 0.0) {
        const QString label = plan.settings.method == Method::Return ? tr("Headland width") : tr("Band of loops");
        addRow(driving, QStringLiteral("headlandWidth"), label, lengthText(plan.headlandWidth, locale));
    }
    addRow(driving, QStringLiteral("reverseLength"), tr("Reversing"), lengthText(stats.reverseLength, locale));
    addRow(driving, QStringLiteral("gearShifts"), tr("Gear shifts"), locale.toString(stats.gearShifts));
    int turnCount = 0;
    for (const auto &[type, count] : stats.turns)
        turnCount += count;
    QTreeWidgetItem *turns = addRow(driving, QStringLiteral("turns"), tr("Turns"), locale.toString(turnCount));
    for (const auto &[type, count] : stats.turns)
        addRow(turns, QStringLiteral("turns/%1").arg(QString::fromStdString(type)), ProblemText::turnName(type),
               locale.toString(count));
    turns->setExpanded(true);
    // The whole machine against the boundary (core's envelope): how far it gets past, or
    // how close it stays, and where.
    const bool hard = plan.settings.boundary == BoundaryKind::Hard;
    QTreeWidgetItem *excursion = addRow(
        driving, QStringLiteral("boundaryExcursion"),
        hard ? tr("Machine past the boundary (hard)") : tr("Machine past the boundary (soft)"),
        lengthText(stats.boundaryExcursion, locale));
    if (stats.excursionPiece >= 0) {
        const QString part = stats.excursionByImplement ? tr("the implement") : tr("the tractor");
        const QString where = stats.excursionTurn >= 0 ? turnTitle(plan, stats.excursionTurn) : tr("the path");
        excursion->setToolTip(0, stats.boundaryExcursion > 0.0
                                     ? tr("Farthest out: %1 in %2, at (%3 m, %4 m)")
                                           .arg(part, where, locale.toString(stats.excursionAt.x(), 'f', 1),
                                                locale.toString(stats.excursionAt.y(), 'f', 1))
                                     : tr("Nearest to the boundary: %1 in %2, %3 inside")
                                           .arg(part, where, lengthText(stats.boundaryClearance, locale)));
    }

    // A field planned on convex cells (issue 11): how many of them are planned, and the moves
    // between them (also in the turning path and time above, as core books them).
    if (!plan.cells.empty()) {
        const int planned = int(std::count_if(plan.cells.begin(), plan.cells.end(),
                                              [](const PlanCell &cell) { return cell.order >= 0; }));
        QTreeWidgetItem *cells = addSection(tr("Cells"));
        QTreeWidgetItem *count = addRow(cells, QStringLiteral("cells"), tr("Cells planned"),
                                        tr("%1 of %2").arg(locale.toString(planned), locale.toString(int(plan.cells.size()))));
        count->setToolTip(0, tr("The field is not convex or holds obstacles: it is cut into convex cells along the "
                                "driving direction, each planned on its own and joined to the next by a transit"));
        addRow(cells, QStringLiteral("cellTransitLength"), tr("Transits between cells"),
               lengthText(stats.cellTransitLength, locale));
        addRow(cells, QStringLiteral("cellTransitTime"), tr("Transit time (with gear shifts)"),
               durationText(stats.cellTransitTime, locale));
        // Each cell in driving order, then those not planned (core's cellTable, as the report
        // and the cells CSV list them): its own driving time, the rest in its tooltip.
        for (const CellRow &row : cellTable(plan)) {
            const bool isPlanned = row.order >= 0;
            QTreeWidgetItem *item =
                addRow(count, QStringLiteral("cells/%1").arg(row.cell + 1), tr("Cell %1").arg(locale.toString(row.cell + 1)),
                       isPlanned ? durationText(row.time, locale) : tr("not planned"));
            const QString area = FieldPainter::areaText(row.area, locale);
            item->setToolTip(0, isPlanned ? tr("Driven %1 of %2: %n pass(es) at %3°, %4, reached by a transit of %5",
                                               nullptr, row.passes)
                                                .arg(locale.toString(row.order + 1), locale.toString(int(plan.cells.size())),
                                                     locale.toString(degrees(row.direction), 'f', 1), area,
                                                     lengthText(row.transitLength, locale))
                                          : tr("Not planned (%1): too small or too narrow for any plan of this machine")
                                                .arg(area));
        }
        count->setExpanded(true);
    }

    QTreeWidgetItem *area = addSection(tr("Area"));
    // With obstacles the field's net area (core's Field::netArea) and how many there are.
    QTreeWidgetItem *fieldArea = addRow(area, QStringLiteral("fieldArea"), tr("Field area"),
                                        plan.field.obstacles.empty() ? FieldPainter::areaText(stats.fieldArea, locale)
                                                                     : FieldPainter::areaSummary(plan.field, locale));
    if (!plan.field.obstacles.empty())
        fieldArea->setToolTip(1, tr("Inside the boundary %1, less the obstacles")
                                     .arg(FieldPainter::areaText(plan.field.area(), locale)));
    addRow(area, QStringLiteral("workedArea"), tr("Worked area"), FieldPainter::areaText(stats.workedArea, locale));
    addRow(area, QStringLiteral("coverage"), tr("Coverage"), percentText(stats.coverageRatio, locale));
    addRow(area, QStringLiteral("doubleWorkedArea"), tr("Worked twice or more"),
           FieldPainter::areaText(stats.doubleWorkedArea, locale));
    QTreeWidgetItem *unworked = addRow(area, QStringLiteral("unworkedArea"), tr("Unworked area"),
                                       FieldPainter::areaText(stats.unworkedArea, locale));
    // The unworked parts by why they are left, in the order of the reasons.
    struct Tally { int count {0}; double area {0.0}; };
    std::map<UnworkedArea::Reason, Tally> byReason;
    for (const UnworkedArea &gap : plan.unworked) {
        Tally &tally = byReason[gap.reason];
        ++tally.count;
        tally.area += gap.area;
    }
    for (const auto &[reason, tally] : byReason) {
        if (tally.area < kSmallestAreaShown)
            continue;
        QTreeWidgetItem *row = addRow(unworked, QStringLiteral("unworked/%1").arg(unworkedReasonKey(reason)),
                                      tr("%1 (%n place(s))", nullptr, tally.count).arg(unworkedReasonText(reason)),
                                      FieldPainter::areaText(tally.area, locale));
        row->setToolTip(0, unworkedReasonExplanation(reason));
    }
    unworked->setExpanded(true);

    if (!plan.warnings.empty()) {
        QTreeWidgetItem *warnings = addSection(tr("Warnings"));
        int index = 0;
        for (const Problem &warning : plan.warnings) {
            QTreeWidgetItem *row = addRow(warnings, QStringLiteral("warnings/%1").arg(index++),
                                          ProblemText::message(warning), QString());
            row->setFirstColumnSpanned(true);
            row->setToolTip(0, ProblemText::message(warning));
            row->setTextAlignment(0, Qt::AlignLeft | Qt::AlignVCenter);
        }
    }
}

void StatisticsPanel::refresh()
{
    const std::shared_ptr<const Plan> plan = document_->plan();
    if (plan != shown_) {
        shown_ = plan;
        if (plan) {
            fill(*plan);
            fillItems(*plan);
        } else {
            tree_->clear();
            items_->clear();
        }
    }
    current_ = plan && document_->isPlanCurrent();

    QString status;
    if (document_->isPlanning()) {
        status = plan ? tr("Planning… The figures below are of the previous plan.") : tr("Planning…");
    } else if (!document_->planProblems().empty()) {
        QStringList reasons;
        for (const Problem &problem : document_->planProblems())
            if (problem.isError())
                reasons << ProblemText::message(problem);
        if (reasons.isEmpty())
            for (const Problem &problem : document_->planProblems())
                reasons << ProblemText::message(problem);
        status = tr("This project cannot be planned: %1").arg(reasons.join(QLatin1Char('\n')));
        if (plan)
            status += QLatin1String("\n\n") + tr("The figures below are of the last plan that could be made.");
    } else if (!plan) {
        status = tr("No plan yet.");
    }
    status_->setText(status);
    status_->setHidden(status.isEmpty());

    // Greyed while out of date; the disabled text colour keeps the figures readable.
    const QBrush text = palette().brush(current_ ? QPalette::Active : QPalette::Disabled, QPalette::Text);
    for (QTreeWidget *tree : {tree_, items_})
        for (QTreeWidgetItemIterator it(tree); *it; ++it)
            for (int column = 0; column < tree->columnCount(); ++column)
                (*it)->setForeground(column, text);
}

} // namespace furrow
