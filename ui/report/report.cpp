// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report.h"

#include "charts/charts_panel.h"
#include "io/cell_table.h"
#include "io/file_access.h"
#include "io/pass_table.h"
#include "model/names.h"
#include "scenarios/scenario_text.h"
#include "text/problem_text.h"
#include "widgets/field_painter.h"
#include "widgets/path_overlay.h"
#include "widgets/plan_drawing.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"
#include "widgets/view_transform.h"

#include <QAbstractItemModel>
#include <QBuffer>
#include <QChart>
#include <QEventLoop>
#include <QFile>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QPageLayout>
#include <QPagedPaintDevice>
#include <QPainter>
#include <QPdfWriter>
#include <QPrinter>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

namespace furrow {

namespace {

// Sizes in the report's pixels (ReportPainter::kResolution per inch).
constexpr double kBaseFontPoints = 9.0;
constexpr double kTableFontPoints = 8.0;
constexpr double kHeadingFontPoints = 13.0;
constexpr double kTitleFontPoints = 20.0;
constexpr double kHeaderFontPoints = 7.5;
constexpr double kHeaderGap = 10.0;    // [px] between the page's header (or footer) and the body
constexpr double kCellPadding = 3.0;   // [px] inside a table cell
constexpr double kSectionGap = 14.0;   // [px] above a heading
constexpr double kChartGap = 12.0;     // [px] between two charts
constexpr int kChartsPerPage = 2;
constexpr double kNorthArrowLength = 34.0; // [px]
constexpr double kMapFrameWidth = 0.8;     // [px]
// A heading is kept with this many lines of what follows it.
constexpr int kLinesAfterHeading = 4;

const QColor kRuleColour {0x8a, 0x8a, 0x8a};
const QColor kHeaderFill {0xe8, 0xea, 0xe0};
const QColor kStripeFill {0xf5, 0xf5, 0xf0};
const QColor kTextColour {0x22, 0x22, 0x22};
const QColor kMutedColour {0x5c, 0x5c, 0x5c};

// Latin and Cyrillic from DejaVu, Chinese from Noto CJK (Debian: fonts-noto-cjk); Qt falls
// back along the list for a glyph the first lacks.
QFont reportFont(double points, bool bold = false)
{
    QFont font;
    font.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("Noto Sans CJK TC"),
                      QStringLiteral("Noto Sans CJK SC"), QStringLiteral("Noto Sans")});
    font.setPointSizeF(points);
    font.setBold(bold);
    return font;
}

QString capitalised(QString text)
{
    if (!text.isEmpty())
        text[0] = text[0].toUpper();
    return text;
}

QString metresText(double metres, const QLocale &locale)
{
    return ReportPainter::tr("%1 m").arg(locale.toString(metres, 'g', 6));
}

QString speedText(double metresPerSecond, const QLocale &locale)
{
    return ReportPainter::tr("%1 km/h").arg(locale.toString(toKmh(metresPerSecond), 'g', 4));
}

QString degreesText(double degreesValue, const QLocale &locale)
{
    return ReportPainter::tr("%1°").arg(locale.toString(degreesValue, 'f', 1));
}

struct Cell {
    QString text;
    int span {1};
};

struct Table {
    std::vector<double> weights;             ///< relative widths of the columns
    std::vector<Qt::Alignment> alignments;   ///< of each column's cells
    std::vector<std::vector<Cell>> header;   ///< rows repeated on every page of the table
    std::vector<QStringList> rows;
    std::vector<bool> emphasised;            ///< rows drawn bold (section rows); may be short
};

} // namespace

/// Where the next block goes; with no painter it only measures (to count the pages).
struct ReportPainter::Layout {
    QPainter *painter {nullptr};
    QPagedPaintDevice *device {nullptr};
    QRectF page;  ///< the printable area [px]
    QRectF body;  ///< between the header and the footer
    double y {0.0};
    int pageNumber {1};
    int pages {0}; ///< known when painting
    QString headerLeft;
    QString headerRight;

    double textHeight(const QFont &font, double width, const QString &text) const
    {
        const QFontMetricsF metrics(font, device);
        return metrics.boundingRect(QRectF(0.0, 0.0, std::max(width, 1.0), 1e6), Qt::TextWordWrap, text).height();
    }
    double lineHeight(const QFont &font) const { return QFontMetricsF(font, device).height(); }

    void startPage()
    {
        y = body.top();
        if (!painter)
            return;
        const QFont font = reportFont(kHeaderFontPoints);
        const double h = lineHeight(font);
        painter->save();
        painter->setFont(font);
        painter->setPen(kMutedColour);
        const QRectF header(page.left(), page.top(), page.width(), h);
        // Long names are shortened, so the two halves never run into each other.
        const QFontMetricsF metrics(font, device);
        const double half = page.width() / 2.0 - kHeaderGap;
        painter->drawText(header, Qt::AlignLeft | Qt::AlignVCenter, metrics.elidedText(headerLeft, Qt::ElideRight, half));
        painter->drawText(header, Qt::AlignRight | Qt::AlignVCenter,
                          metrics.elidedText(headerRight, Qt::ElideMiddle, half));
        painter->setPen(QPen(kRuleColour, 0.5));
        painter->drawLine(QPointF(page.left(), header.bottom() + 2.0), QPointF(page.right(), header.bottom() + 2.0));
        painter->setPen(kMutedColour);
        const QRectF footer(page.left(), page.bottom() - h, page.width(), h);
        painter->drawText(footer, Qt::AlignHCenter | Qt::AlignVCenter, pageText(pageNumber, pages));
        painter->restore();
    }
    void newPage()
    {
        if (painter)
            device->newPage();
        ++pageNumber;
        startPage();
    }
    /// A new page unless `height` fits below y (or the page is still empty).
    bool ensure(double height)
    {
        if (y + height <= body.bottom() || y <= body.top())
            return false;
        newPage();
        return true;
    }

    void heading(const QString &text)
    {
        const QFont font = reportFont(kHeadingFontPoints, true);
        const double h = lineHeight(font);
        if (y > body.top())
            y += kSectionGap;
        ensure(h + kLinesAfterHeading * lineHeight(reportFont(kBaseFontPoints)));
        if (painter) {
            painter->save();
            painter->setFont(font);
            painter->setPen(kTextColour);
            painter->drawText(QRectF(body.left(), y, body.width(), h), Qt::AlignLeft | Qt::AlignVCenter, text);
            painter->restore();
        }
        y += h + kCellPadding;
    }

    void paragraph(const QString &text, const QFont &font, const QColor &colour = kTextColour)
    {
        const double h = textHeight(font, body.width(), text);
        ensure(h);
        if (painter) {
            painter->save();
            painter->setFont(font);
            painter->setPen(colour);
            painter->drawText(QRectF(body.left(), y, body.width(), h), Qt::AlignLeft | Qt::TextWordWrap, text);
            painter->restore();
        }
        y += h + kCellPadding;
    }

    /// Each column as wide as its widest cell on one line, the room left shared by the
    /// weights; when the content is wider than the page, the text (left-aligned) columns give
    /// way and wrap, so numbers with their units never break (Chinese units are wide).
    std::vector<double> columnWidths(const Table &table, const QFont &font, const QFont &bold) const
    {
        const std::size_t count = table.weights.size();
        std::vector<double> needed(count, 0.0);
        const QFontMetricsF metrics(font, device);
        const QFontMetricsF boldMetrics(bold, device);
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            // An emphasised row (a total) is drawn bold: measured so, it does not wrap.
            const bool strong = r < table.emphasised.size() && table.emphasised[r];
            const QStringList &row = table.rows[r];
            for (std::size_t c = 0; c < count && c < std::size_t(row.size()); ++c)
                needed[c] = std::max(needed[c], (strong ? boldMetrics : metrics).horizontalAdvance(row[int(c)])
                                                    + 2 * kCellPadding + 1.0);
        }
        for (const std::vector<Cell> &row : table.header) {
            std::size_t column = 0;
            for (const Cell &cell : row) {
                if (cell.span == 1 && column < count)
                    needed[column] = std::max(needed[column], boldMetrics.horizontalAdvance(cell.text) + 2 * kCellPadding + 1.0);
                column += std::size_t(cell.span);
            }
        }
        double weightSum = 0.0, neededSum = 0.0;
        for (std::size_t c = 0; c < count; ++c) {
            weightSum += table.weights[c];
            neededSum += needed[c];
        }
        std::vector<double> widths(count);
        if (neededSum <= body.width()) {
            for (std::size_t c = 0; c < count; ++c)
                widths[c] = needed[c] + (body.width() - neededSum) * table.weights[c] / weightSum;
            return widths;
        }
        const auto isText = [&](std::size_t c) { return c < table.alignments.size() && (table.alignments[c] & Qt::AlignLeft); };
        double fixed = 0.0, text = 0.0;
        for (std::size_t c = 0; c < count; ++c)
            (isText(c) ? text : fixed) += needed[c];
        const double room = body.width() - fixed;
        // The text columns keep at least a third of their need; else everything shrinks.
        const bool textGivesWay = text > 0.0 && room >= text / 3.0;
        for (std::size_t c = 0; c < count; ++c)
            widths[c] = textGivesWay ? (isText(c) ? needed[c] * room / text : needed[c])
                                     : needed[c] * body.width() / neededSum;
        return widths;
    }

    double rowHeight(const std::vector<Cell> &cells, const std::vector<double> &widths, const QFont &font) const
    {
        double h = lineHeight(font);
        std::size_t column = 0;
        for (const Cell &cell : cells) {
            double width = 0.0;
            for (int i = 0; i < cell.span && column < widths.size(); ++i)
                width += widths[column++];
            h = std::max(h, textHeight(font, width - 2 * kCellPadding, cell.text));
        }
        return h + 2 * kCellPadding;
    }

    void drawRow(const std::vector<Cell> &cells, const std::vector<double> &widths, const Table &table,
                 const QFont &font, double height, const QColor &fill, bool centred)
    {
        if (!painter)
            return;
        painter->save();
        painter->setFont(font);
        if (fill.isValid())
            painter->fillRect(QRectF(body.left(), y, body.width(), height), fill);
        double x = body.left();
        std::size_t column = 0;
        painter->setPen(kTextColour);
        for (const Cell &cell : cells) {
            double width = 0.0;
            const Qt::Alignment alignment = centred || column >= table.alignments.size()
                ? Qt::AlignHCenter
                : table.alignments[column];
            for (int i = 0; i < cell.span && column < widths.size(); ++i)
                width += widths[column++];
            painter->drawText(QRectF(x + kCellPadding, y + kCellPadding, width - 2 * kCellPadding,
                                     height - 2 * kCellPadding),
                              alignment | Qt::AlignTop | Qt::TextWordWrap, cell.text);
            x += width;
        }
        painter->setPen(QPen(kRuleColour, 0.4));
        painter->drawLine(QPointF(body.left(), y + height), QPointF(body.right(), y + height));
        painter->restore();
    }

    /// A table whose rows flow over pages, its header rows repeated on each.
    void table(const Table &table)
    {
        const QFont font = reportFont(kTableFontPoints);
        const QFont bold = reportFont(kTableFontPoints, true);
        const std::vector<double> widths = columnWidths(table, font, bold);
        std::vector<double> headerHeights;
        double headerHeight = 0.0;
        for (const std::vector<Cell> &row : table.header) {
            headerHeights.push_back(rowHeight(row, widths, bold));
            headerHeight += headerHeights.back();
        }
        const auto drawHeader = [&] {
            for (std::size_t i = 0; i < table.header.size(); ++i) {
                drawRow(table.header[i], widths, table, bold, headerHeights[i], kHeaderFill, true);
                y += headerHeights[i];
            }
        };
        const auto cellsOf = [](const QStringList &row) {
            std::vector<Cell> cells;
            for (const QString &text : row)
                cells.push_back({text, 1});
            return cells;
        };
        const double first = table.rows.empty() ? 0.0 : rowHeight(cellsOf(table.rows.front()), widths, font);
        ensure(headerHeight + first);
        drawHeader();
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            const std::vector<Cell> cells = cellsOf(table.rows[r]);
            const bool strong = r < table.emphasised.size() && table.emphasised[r];
            const double h = rowHeight(cells, widths, strong ? bold : font);
            if (ensure(h))
                drawHeader();
            drawRow(cells, widths, table, strong ? bold : font, h, r % 2 == 1 ? kStripeFill : QColor(), false);
            y += h;
        }
        y += kCellPadding;
    }

    /// Room of `height` below y, on a new page if need be; returns it.
    QRectF block(double height)
    {
        ensure(height);
        const QRectF box(body.left(), y, body.width(), std::min(height, body.bottom() - y));
        y += box.height();
        return box;
    }
};

namespace {

// Draws a chart at `target`'s size (laid out there, then put back), so that its fonts and
// lines keep their screen sizes instead of being scaled with the picture.
void renderChartAt(QChart *chart, const QRectF &target, const std::function<void()> &render)
{
    const QSizeF shown = chart->size();
    // Twice: a chart's note (ChartsPanel) sets its margins from the width it had, and a
    // chart never shown had none, so the first resize may come out too tall.
    for (int pass = 0; pass < 2; ++pass) {
        chart->resize(target.size());
        if (chart->layout())
            chart->layout()->activate();
    }
    render();
    for (int pass = 0; pass < 2; ++pass) {
        chart->resize(shown);
        if (chart->layout())
            chart->layout()->activate();
    }
}

QString turnRestrictionText(ContinuousTurns turns)
{
    if (turns == ContinuousTurns::Any)
        return ReportPainter::tr("any (Shieh's rules choose)");
    return ProblemText::turnName(name(turns));
}

QString turnRestrictionText(ReturnTurns turns)
{
    if (turns == ReturnTurns::Any)
        return ReportPainter::tr("any (Shieh's rules choose)");
    return ProblemText::turnName(name(turns));
}

QString yesNo(bool value) { return value ? ReportPainter::tr("yes") : ReportPainter::tr("no"); }

Table keyValueTable(const std::vector<std::pair<QString, QString>> &rows)
{
    Table table;
    table.weights = {1.2, 1.0};
    table.alignments = {Qt::AlignLeft, Qt::AlignLeft};
    for (const auto &[label, value] : rows)
        table.rows.push_back({label, value});
    return table;
}

} // namespace

ReportPainter::ReportPainter(const ReportInput &input) : input_(input)
{
    if (!input_.document)
        return;
    if (!input_.charts)
        ownCharts_ = std::make_unique<ChartsPanel>(input_.document);
    statistics_ = std::make_unique<StatisticsPanel>(input_.document);
}

ReportPainter::~ReportPainter() = default;

QString ReportPainter::passLengthText(double metres, const QLocale &locale)
{
    return tr("%1 m").arg(locale.toString(metres, 'f', 1));
}

QString ReportPainter::angleText(double radiansValue, const QLocale &locale)
{
    return degreesText(degrees(radiansValue), locale);
}

QString ReportPainter::turnTimeText(double seconds, const QLocale &locale)
{
    return StatisticsPanel::durationText(seconds, locale);
}

QString ReportPainter::pageText(int page, int pages)
{
    const QLocale locale;
    if (pages <= 0)
        return tr("Page %1").arg(locale.toString(page));
    return tr("Page %1 of %2").arg(locale.toString(page), locale.toString(pages));
}

int ReportPainter::pageCount(QPagedPaintDevice &device) { return run(nullptr, device); }

int ReportPainter::paint(QPainter &painter, QPagedPaintDevice &device)
{
    const int pages = pageCount(device);
    if (pages == 0)
        return 0;
    // Painting: the same layout again, now with the total for the footers.
    pagesKnown_ = pages;
    const int painted = run(&painter, device);
    pagesKnown_ = 0;
    return painted;
}

int ReportPainter::run(QPainter *painter, QPagedPaintDevice &device)
{
    if (!input_.document || !input_.document->plan())
        return 0;
    const ProjectDocument &document = *input_.document;
    const Plan &plan = *document.plan();
    const Field &field = document.field();
    const QLocale locale;
    const QDateTime date = input_.date.isValid() ? input_.date : QDateTime::currentDateTime();
    const QString projectName = document.displayName();
    const QString fieldName = field.name.empty() ? tr("Unnamed field") : QString::fromStdString(field.name);

    Layout layout;
    layout.painter = painter;
    layout.device = &device;
    layout.pages = pagesKnown_;
    const double resolution = device.logicalDpiX();
    // The printable area in the painter's coordinates, in the report's pixels.
    const QRectF paintRect = device.pageLayout().paintRectPixels(int(std::lround(resolution)));
    layout.page = QRectF(0.0, 0.0, paintRect.width(), paintRect.height());
    const double headerHeight = layout.lineHeight(reportFont(kHeaderFontPoints));
    layout.body = layout.page.adjusted(0.0, headerHeight + kHeaderGap, 0.0, -(headerHeight + kHeaderGap));
    layout.headerLeft = tr("Furrow plan report · %1").arg(projectName);
    // The time as hours and minutes: Qt 6.4 prints CLDR's day period "B" of some locales'
    // time formats (zh_TW) literally.
    const QString time = locale.toString(date.time(), QStringLiteral("HH:mm"));
    layout.headerRight = tr("%1 · %2 %3").arg(fieldName, locale.toString(date.date(), QLocale::ShortFormat), time);
    if (painter) {
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setRenderHint(QPainter::TextAntialiasing, true);
    }
    layout.startPage();

    // Title block.
    const QFont base = reportFont(kBaseFontPoints);
    layout.paragraph(projectName, reportFont(kTitleFontPoints, true));
    layout.paragraph(tr("Field: %1 · Date: %2 · Furrow %3")
                         .arg(fieldName, tr("%1 %2").arg(locale.toString(date.date(), QLocale::LongFormat), time),
                              QStringLiteral(FURROW_VERSION)),
                     base, kMutedColour);
    if (!document.isPlanCurrent())
        layout.paragraph(tr("This is the last plan that could be made; the current inputs differ from it."), base,
                         QColor(0xc6, 0x28, 0x28));

    // The field map, the rest of the first page: the screen's painting, to scale.
    {
        const QRectF map = layout.block(layout.body.bottom() - layout.y);
        if (painter) {
            const PlanDrawing drawing(plan);
            const FieldPainter fieldPainter;
            painter->save();
            painter->setClipRect(map);
            painter->setFont(base);
            QRectF world = FieldPainter::bounds(field);
            if (!drawing.pathBounds().isNull())
                world = world.united(drawing.pathBounds());
            const QRectF area = fieldPainter.fieldArea(map, base, world.size());
            const ViewTransform view = ViewTransform::fitting(world, area);
            fieldPainter.paint(*painter, field, &drawing, !document.isPlanCurrent(), view, map);
            if (!plan.cells.empty()) {
                // The cells, their order and the transits' arrows, as the path view shows them.
                PathOverlay cells;
                cells.setPlan(document.plan());
                cells.paint(*painter, fieldPainter.style(), !document.isPlanCurrent(), view, map);
            }
            if (field.geo) {
                // The local plane's y axis points north (the projection is centred on the field).
                const QPointF tip(map.right() - 2 * kNorthArrowLength, map.top() + kNorthArrowLength);
                const QPointF tail = tip + QPointF(0.0, kNorthArrowLength);
                const double half = kNorthArrowLength / 4.0;
                painter->setPen(QPen(kTextColour, 1.0));
                painter->setBrush(kTextColour);
                painter->drawPolygon(QPolygonF {tip, tail + QPointF(half, 0.0), tail - QPointF(0.0, half),
                                                tail - QPointF(half, 0.0)});
                QFont bold = reportFont(kHeadingFontPoints, true);
                painter->setFont(bold);
                const double h = layout.lineHeight(bold);
                painter->drawText(QRectF(tip.x() - kNorthArrowLength, tip.y() - h - 2.0, 2 * kNorthArrowLength, h),
                                  Qt::AlignCenter, tr("N", "north"));
            }
            painter->setClipping(false);
            painter->setPen(QPen(kRuleColour, kMapFrameWidth));
            painter->setBrush(Qt::NoBrush);
            painter->drawRect(map);
            painter->restore();
        }
    }

    // Every input.
    layout.newPage();
    layout.heading(tr("Inputs"));
    {
        const Machine &m = document.machine();
        const auto label = [](const char *key) { return capitalised(ProblemText::parameterLabel(key)); };
        std::vector<std::pair<QString, QString>> rows;
        // The map's own words for the area and corners (translated, with their plural forms).
        const QString facts = QCoreApplication::translate("FieldPainter", "Area %1 · %n corner(s)", nullptr,
                                                          int(field.boundary.size()))
                                  .arg(FieldPainter::areaSummary(field, locale));
        rows.emplace_back(tr("Field"), tr("%1 · %2").arg(fieldName, facts));
        if (field.geo)
            rows.emplace_back(tr("Geographic reference"),
                              tr("origin at %1° E, %2° N (WGS 84)")
                                  .arg(locale.toString(field.geo->originLongitude, 'f', 6),
                                       locale.toString(field.geo->originLatitude, 'f', 6)));
        rows.emplace_back(tr("Machine"), m.name.empty() ? tr("(unnamed)") : QString::fromStdString(m.name));
        rows.emplace_back(tr("Hitch"), m.hitch == Hitch::Trailed ? tr("trailed") : tr("mounted"));
        rows.emplace_back(label("implement_width_m"), metresText(m.implementWidth, locale));
        rows.emplace_back(label("pass_spacing_m"), metresText(m.passSpacing, locale));
        rows.emplace_back(label("turning_radius_m"), metresText(m.turningRadius, locale));
        rows.emplace_back(label("tractor_length_m"), metresText(m.tractorLength, locale));
        rows.emplace_back(label("tractor_width_m"), metresText(m.tractorWidth, locale));
        rows.emplace_back(label("implement_offset_m"), metresText(m.implementOffset, locale));
        if (m.hitch == Hitch::Trailed)
            rows.emplace_back(label("kinematic_length_m"), metresText(m.kinematicLength, locale));
        rows.emplace_back(label("forward_speed_mps"), speedText(m.forwardSpeed, locale));
        rows.emplace_back(label("turning_speed_mps"), speedText(m.turningSpeed, locale));
        rows.emplace_back(label("reverse_speed_mps"), speedText(m.reverseSpeed, locale));
        rows.emplace_back(label("curve_speed_mps"), speedText(m.effectiveCurveSpeed(), locale));
        rows.emplace_back(label("straight_speed_mps"), speedText(m.effectiveStraightSpeed(), locale));
        rows.emplace_back(label("gear_shift_time_s"), tr("%1 s").arg(locale.toString(m.gearShiftTime, 'g', 6)));

        const PlanSettings &s = document.settings();
        rows.emplace_back(tr("Method"), ScenarioText::methodName(s.method));
        if (s.method == Method::Return) {
            QStringList zones;
            for (const ZoneMethod zone : s.zones)
                zones << ScenarioText::zoneMethodName(zone);
            rows.emplace_back(tr("Zones"), zones.join(tr(", ")));
            rows.emplace_back(tr("Pass-end turns"), turnRestrictionText(s.returnTurns));
            rows.emplace_back(label("headland_width_m"),
                              s.headlandWidth ? metresText(*s.headlandWidth, locale)
                                              : tr("auto: %1").arg(metresText(plan.headlandWidth, locale)));
        } else {
            rows.emplace_back(tr("Corner turns"), turnRestrictionText(s.continuousTurns));
            rows.emplace_back(label("band_width_m"),
                              s.bandWidth ? metresText(*s.bandWidth, locale)
                                          : tr("auto: loops all the way in (%1)").arg(metresText(plan.headlandWidth, locale)));
        }
        rows.emplace_back(label("start_node"), locale.toString(s.startNode));
        rows.emplace_back(tr("Turn policy"), ScenarioText::policyName(s.policy));
        QString direction;
        switch (s.direction.mode) {
        case DrivingDirection::Mode::GuidingEdge:
            direction = tr("along the guiding edge (corner 1 → 2)");
            break;
        case DrivingDirection::Mode::Auto:
            direction = tr("the quickest");
            break;
        case DrivingDirection::Mode::Angle:
            direction = tr("fixed");
            break;
        }
        rows.emplace_back(label("direction_deg"),
                          tr("%1: %2").arg(direction, degreesText(degrees(plan.direction), locale)));
        rows.emplace_back(tr("Work the strip left by rule 7"), yesNo(s.coverRemainder));
        // As the setup panel words them; how far the machine got past it is among the figures.
        rows.emplace_back(tr("Field boundary"), s.boundary == BoundaryKind::Hard
                                                    ? tr("hard: the whole machine stays inside")
                                                    : tr("soft: passable, turns may cross it"));
        rows.emplace_back(tr("Boundary margin"), metresText(s.boundaryMargin, locale));
        // As the setup panel words it; it matters only on a field planned on cells.
        rows.emplace_back(tr("Cell directions"), s.cellDirections == CellDirections::PerCell
                                                     ? tr("one per cell")
                                                     : tr("one for the whole field"));
        layout.table(keyValueTable(rows));
    }

    // The figures, as the statistics panel shows them.
    layout.heading(tr("Figures"));
    {
        Table table = keyValueTable({});
        for (const QString &key : statistics_->keys()) {
            const bool sub = key.contains(QLatin1Char('/'));
            const QString labelText = statistics_->labelText(key);
            table.rows.push_back({sub ? QStringLiteral("    ") + labelText : labelText, statistics_->valueText(key)});
        }
        layout.table(table);
    }

    // Each kind of turn with the reason it was chosen.
    layout.heading(tr("Turns and why they were chosen"));
    {
        std::map<std::tuple<int, int, int>, int> tally;
        for (const PlanTurn &turn : plan.turns)
            ++tally[{int(turn.type), int(turn.side), int(turn.reason)}];
        Table table;
        table.weights = {1.2, 3.0, 0.5};
        table.alignments = {Qt::AlignLeft, Qt::AlignLeft, Qt::AlignRight};
        table.header = {{{tr("Turn")}, {tr("Why")}, {tr("Count")}}};
        for (const auto &[key, count] : tally) {
            const ChartTurn turn {TurnType(std::get<0>(key)), TurnSide(std::get<1>(key))};
            table.rows.push_back({ChartsPanel::turnLabel(turn),
                                  StatisticsPanel::turnReasonText(TurnReason(std::get<2>(key))), locale.toString(count)});
        }
        if (table.rows.empty())
            layout.paragraph(tr("This plan makes no turns."), base);
        else
            layout.table(table);
    }
    if (!plan.warnings.empty()) {
        layout.heading(tr("Warnings"));
        for (const Problem &warning : plan.warnings)
            layout.paragraph(ProblemText::message(warning), base);
    }

    // A field planned on convex cells: each cell in driving order with its own figures, summed
    // from the plan's ranges (core's cellTable), and the transit that reaches it.
    if (!plan.cells.empty()) {
        layout.heading(tr("Cells in driving order"));
        Table table;
        table.weights = {0.5, 0.5, 1.4, 0.8, 0.8, 0.9, 0.6, 0.6, 1.1, 0.9, 1.1};
        table.alignments = {Qt::AlignRight, Qt::AlignRight, Qt::AlignLeft,  Qt::AlignRight,
                            Qt::AlignRight, Qt::AlignRight, Qt::AlignRight, Qt::AlignRight,
                            Qt::AlignRight, Qt::AlignRight, Qt::AlignRight};
        table.header = {{{QString(), 9}, {tr("Transit to it"), 2}},
                         {{tr("Order")}, {tr("Cell")}, {tr("Method")}, {tr("Headland")}, {tr("Direction")}, {tr("Area")},
                          {tr("Passes")}, {tr("Turns")}, {tr("Time")}, {tr("Length")}, {tr("Time")}}};
        const std::vector<CellRow> rows = cellTable(plan);
        for (const CellRow &row : rows) {
            const bool planned = row.order >= 0;
            const bool first = planned && row.order == 0;
            table.rows.push_back(
                {planned ? locale.toString(row.order + 1) : tr("–"), locale.toString(row.cell + 1),
                 planned ? ScenarioText::methodName(row.method) : tr("not planned"),
                 planned ? metresText(row.headlandWidth, locale) : QString(),
                 planned ? angleText(row.direction, locale) : QString(), FieldPainter::areaText(row.area, locale),
                 locale.toString(row.passes), locale.toString(row.turns),
                 planned ? turnTimeText(row.time, locale) : QString(),
                 planned && !first ? passLengthText(row.transitLength, locale) : tr("–"),
                 planned && !first ? turnTimeText(row.transitTime, locale) : tr("–")});
        }
        // The totals: the transits as the statistics book them (also in the turning figures).
        double area = 0.0;
        double time = 0.0;
        int passes = 0;
        int turns = 0;
        for (const CellRow &row : rows) {
            area += row.area;
            time += row.time;
            passes += row.passes;
            turns += row.turns;
        }
        table.rows.push_back({QString(), QString(), tr("All cells"), QString(), QString(),
                              FieldPainter::areaText(area, locale), locale.toString(passes), locale.toString(turns),
                              turnTimeText(time, locale), passLengthText(plan.statistics.cellTransitLength, locale),
                              turnTimeText(plan.statistics.cellTransitTime, locale)});
        table.emphasised.assign(table.rows.size(), false);
        table.emphasised.back() = true;
        layout.table(table);
    }

    // The per-pass table.
    layout.heading(tr("Passes"));
    {
        const std::vector<PassRow> rows = passTable(plan);
        if (rows.empty()) {
            layout.paragraph(tr("This plan has no passes: its loops turn at the corners."), base);
        } else {
            Table table;
            table.weights = {0.55, 0.9, 0.7, 1.9, 0.8, 0.8, 0.7, 1.9, 0.8, 0.8};
            table.alignments = {Qt::AlignRight, Qt::AlignRight, Qt::AlignRight, Qt::AlignLeft, Qt::AlignRight,
                                Qt::AlignRight, Qt::AlignRight, Qt::AlignLeft, Qt::AlignRight, Qt::AlignRight};
            table.header = {{{QString(), 2}, {tr("Start of the pass"), 4}, {tr("End of the pass"), 4}},
                            {{tr("Pass")}, {tr("Length")}, {tr("α")}, {tr("Turn")}, {tr("Length")}, {tr("Time")},
                             {tr("α")}, {tr("Turn")}, {tr("Length")}, {tr("Time")}}};
            // A plan on cells: each pass's cell beside its number (as the cells' table numbers them).
            const bool withCells = !plan.cells.empty();
            const std::vector<int> cellOf = cellOfPass(plan);
            if (withCells) {
                table.weights.insert(table.weights.begin() + 1, 0.45);
                table.alignments.insert(table.alignments.begin() + 1, Qt::AlignRight);
                table.header[0][0].span = 3;
                table.header[1].insert(table.header[1].begin() + 1, {tr("Cell")});
            }
            const auto end = [&locale](const std::optional<PassEndTurn> &turn, QStringList &cells) {
                if (!turn) {
                    cells << tr("–") << tr("none") << QString() << QString();
                    return;
                }
                cells << angleText(turn->alpha, locale) << ChartsPanel::turnLabel({turn->type, turn->side})
                      << passLengthText(turn->length, locale) << turnTimeText(turn->time, locale);
            };
            for (const PassRow &row : rows) {
                QStringList cells {locale.toString(row.number), passLengthText(row.length, locale)};
                if (withCells) {
                    const std::size_t pass = std::size_t(row.number - 1);
                    const int cell = pass < cellOf.size() ? cellOf[pass] : -1;
                    cells.insert(1, cell >= 0 ? locale.toString(cell + 1) : tr("–"));
                }
                end(row.start, cells);
                end(row.end, cells);
                table.rows.push_back(cells);
            }
            layout.table(table);
        }
    }

    // The charts dock's charts, two a page.
    {
        ChartsPanel *charts = input_.charts ? input_.charts : ownCharts_.get();
        layout.newPage();
        layout.heading(tr("Charts"));
        const double height = (layout.body.bottom() - layout.y - kChartGap * (kChartsPerPage - 1)) / kChartsPerPage;
        for (int tab = 0; tab < ChartsPanel::TabCount; ++tab) {
            if (layout.y > layout.body.top())
                layout.y += tab % kChartsPerPage == 0 ? 0.0 : kChartGap;
            const QRectF box = layout.block(height);
            QChart *chart = charts->chart(tab);
            if (painter && chart)
                renderChartAt(chart, box, [&] { charts->renderChart(tab, painter, box); });
        }
    }

    // The scenario comparison, when one is open.
    if (input_.scenarioTable && input_.scenarioTable->rowCount() > 0) {
        const QAbstractItemModel &model = *input_.scenarioTable;
        layout.newPage();
        layout.heading(tr("Scenario comparison"));
        Table table;
        std::vector<Cell> header;
        for (int c = 0; c < model.columnCount(); ++c) {
            table.weights.push_back(c == 0 ? 2.5 : 1.0);
            table.alignments.push_back(c == 0 ? Qt::AlignLeft : Qt::AlignRight);
            header.push_back({model.headerData(c, Qt::Horizontal, Qt::DisplayRole).toString()});
        }
        table.header = {header};
        for (int r = 0; r < model.rowCount(); ++r) {
            QStringList cells;
            for (int c = 0; c < model.columnCount(); ++c)
                cells << model.data(model.index(r, c), Qt::DisplayRole).toString();
            table.rows.push_back(cells);
        }
        layout.table(table);
        if (input_.scenarioChart && input_.scenarioChart->scene()) {
            QChart *chart = input_.scenarioChart;
            layout.y += kChartGap;
            const QRectF box = layout.block(std::max((layout.body.height() - kChartGap) / kChartsPerPage,
                                                     layout.body.bottom() - layout.y));
            if (painter)
                renderChartAt(chart, box, [&] {
                    chart->scene()->render(painter, box, QRectF(chart->pos(), box.size()));
                });
        }
    }
    return layout.pageNumber;
}

namespace {

void setUpPdf(QPdfWriter &writer, const ReportInput &input)
{
    writer.setResolution(ReportPainter::kResolution);
    writer.setPageLayout(QPageLayout(input.pageSize, QPageLayout::Portrait,
                                     QMarginsF(ReportPainter::kPageMarginMillimetres,
                                               ReportPainter::kPageMarginMillimetres,
                                               ReportPainter::kPageMarginMillimetres,
                                               ReportPainter::kPageMarginMillimetres),
                                     QPageLayout::Millimeter));
    writer.setCreator(QStringLiteral("Furrow %1").arg(QStringLiteral(FURROW_VERSION)));
    if (input.document)
        writer.setTitle(input.document->displayName());
}

QString noPlanText(const ReportInput &input)
{
    QStringList reasons;
    if (input.document)
        for (const Problem &problem : input.document->planProblems())
            if (problem.isError())
                reasons << ProblemText::message(problem);
    return reasons.isEmpty() ? ReportPainter::tr("There is no plan to report.")
                             : ReportPainter::tr("There is no plan to report: %1").arg(reasons.join(QLatin1Char(' ')));
}

} // namespace

QByteArray pdfReport(const ReportInput &input)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        setUpPdf(writer, input);
        ReportPainter report(input);
        QPainter painter;
        if (!painter.begin(&writer))
            return {};
        const int pages = report.paint(painter, writer);
        painter.end();
        if (pages == 0)
            return {};
    }
    return buffer.data();
}

QString writePdfReport(const QString &path, const ReportInput &input)
{
    const QByteArray pdf = pdfReport(input);
    if (pdf.isEmpty())
        return noPlanText(input);
    const Problems problems = writeFileAtomically(QFile::encodeName(path).toStdString(),
                                                  std::string_view(pdf.constData(), std::size_t(pdf.size())));
    QStringList lines;
    for (Problem problem : problems) {
        if (problem.file.empty())
            problem.file = QFile::encodeName(path).toStdString();
        lines << ProblemText::line(problem);
    }
    return lines.join(QLatin1Char('\n'));
}

bool printReport(QPrinter &printer, const ReportInput &input)
{
    // The report measures in screen pixels; a printer's output (PDF, PostScript) stays vector
    // graphics at any resolution.
    printer.setResolution(ReportPainter::kResolution);
    if (input.document)
        printer.setDocName(input.document->displayName());
    ReportPainter report(input);
    QPainter painter;
    if (!painter.begin(&printer))
        return false;
    const int pages = report.paint(painter, printer);
    painter.end();
    return pages > 0;
}

Problems planForReport(ProjectDocument &document, const Project &project, const QString &fileName)
{
    QEventLoop loop;
    Problems problems;
    const QMetaObject::Connection ready = QObject::connect(&document, &ProjectDocument::planReady, &loop, &QEventLoop::quit);
    const QMetaObject::Connection failed = QObject::connect(
        &document, &ProjectDocument::planFailed, &loop, [&loop, &problems](const Problems &why) {
            problems = why;
            loop.quit();
        });
    document.setProject(project, fileName);
    if (document.isPlanning())
        loop.exec();
    QObject::disconnect(ready);
    QObject::disconnect(failed);
    return problems;
}

} // namespace furrow
