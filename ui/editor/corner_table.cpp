// SPDX-License-Identifier: GPL-3.0-or-later
#include "editor/corner_table.h"

#include "editor/corner_table_model.h"
#include "io/reading.h"
#include "widgets/field_editing.h"
#include "widgets/field_painter.h"
#include "widgets/project_document.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>

namespace furrow {

namespace {

// One pasted line's cells. Spreadsheets copy with tabs; CSV-like text uses ';' or ','; a
// comma that is the locale's decimal mark leaves spaces as the separator ("1,5 2,5").
QStringList splitCells(const QString &line)
{
    QStringList cells;
    if (line.contains(QLatin1Char('\t')))
        cells = line.split(QLatin1Char('\t'));
    else if (line.contains(QLatin1Char(';')))
        cells = line.split(QLatin1Char(';'));
    else if (line.count(QLatin1Char(',')) == 1)
        cells = line.split(QLatin1Char(','));
    else
        cells = line.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    for (QString &cell : cells) {
        cell = cell.trimmed();
        // Spreadsheets may quote numbers: "12.5".
        if (cell.size() >= 2 && cell.startsWith(QLatin1Char('"')) && cell.endsWith(QLatin1Char('"')))
            cell = cell.mid(1, cell.size() - 2).trimmed();
    }
    // A row copied with an empty column after it.
    while (!cells.isEmpty() && cells.back().isEmpty())
        cells.removeLast();
    return cells;
}

} // namespace

CornerTable::CornerTable(ProjectDocument *document, QWidget *parent)
    : QWidget(parent), document_(document), model_(new CornerTableModel(document, this)),
      view_(new QTableView(this)), addButton_(new QPushButton(tr("Add corner"), this)),
      removeButton_(new QPushButton(tr("Remove corner"), this)), reasonLabel_(new QLabel(this))
{
    setObjectName(QStringLiteral("cornerTable"));
    view_->setObjectName(QStringLiteral("cornerTableView"));
    view_->setModel(model_);
    // The dock's title names the table; there is no label of its own.
    view_->setAccessibleName(tr("Corners"));
    view_->setToolTip(tr("Type coordinates in metres. Ctrl+V pastes x/y columns from a spreadsheet over the "
                         "corners from the current row on; Delete removes the selected corners."));
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    view_->installEventFilter(this);

    addButton_->setObjectName(QStringLiteral("addCornerButton"));
    addButton_->setAccessibleName(addButton_->text());
    addButton_->setToolTip(tr("Add a corner after the current one, halfway to the next"));
    removeButton_->setObjectName(QStringLiteral("removeCornerButton"));
    removeButton_->setAccessibleName(removeButton_->text());
    removeButton_->setToolTip(tr("Remove the selected corners"));

    reasonLabel_->setObjectName(QStringLiteral("cornerTableReason"));
    reasonLabel_->setWordWrap(true);
    reasonLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPalette palette = reasonLabel_->palette();
    palette.setColor(QPalette::WindowText, FieldStyle().invalid);
    reasonLabel_->setPalette(palette);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(addButton_);
    buttons->addWidget(removeButton_);
    buttons->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(view_, 1);
    layout->addLayout(buttons);
    layout->addWidget(reasonLabel_);
    setTabOrder(view_, addButton_);
    setTabOrder(addButton_, removeButton_);

    connect(addButton_, &QPushButton::clicked, this, &CornerTable::addCorner);
    connect(removeButton_, &QPushButton::clicked, this, &CornerTable::removeSelectedCorners);
    connect(model_, &CornerTableModel::editRefused, this, &CornerTable::showReason);
    // Any change of the field ends an old refusal; the field's own problem stays said.
    connect(document_, &ProjectDocument::fieldChanged, this, [this] { showReason(QString()); });
    connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                updateButtons();
                if (!settingCurrent_)
                    emit currentCornerChanged(current.isValid() ? current.row() : -1);
            });
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &CornerTable::updateButtons);
    // Rows are numbered anew when corners come or go: stay on the same row number.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { rowBeforeReset_ = currentCorner(); });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        setCurrentCorner(std::min(rowBeforeReset_, model_->rowCount() - 1));
        updateButtons();
    });
    showReason(QString());
    updateButtons();
}

int CornerTable::currentCorner() const
{
    const QModelIndex current = view_->currentIndex();
    return current.isValid() ? current.row() : -1;
}

QString CornerTable::reason() const { return reasonLabel_->text(); }

void CornerTable::showReason(const QString &refusal)
{
    refusal_ = refusal;
    const QString text = refusal_.isEmpty() ? FieldPainter::problemText(
                                                  document_->field().boundary.empty() ? Problems()
                                                                                      : validate(document_->field()))
                                            : refusal_;
    reasonLabel_->setText(text);
    reasonLabel_->setVisible(!text.isEmpty());
}

void CornerTable::updateButtons()
{
    removeButton_->setEnabled(model_->rowCount() > 0);
}

void CornerTable::setCurrentCorner(int index)
{
    if (index == currentCorner())
        return;
    settingCurrent_ = true;
    if (index >= 0 && index < model_->rowCount()) {
        const int column = std::max(view_->currentIndex().column(), 0);
        view_->setCurrentIndex(model_->index(index, column));
    } else {
        view_->setCurrentIndex(QModelIndex());
    }
    settingCurrent_ = false;
}

void CornerTable::addCorner()
{
    const std::vector<Vec2> &corners = document_->field().boundary;
    const int count = int(corners.size());
    const int after = currentCorner() >= 0 ? currentCorner() : count - 1;
    Vec2 at(0.0, 0.0);
    if (count >= 2)
        at = (corners[std::size_t(after)] + corners[std::size_t((after + 1) % count)]) / 2.0;
    else if (count == 1)
        at = corners.front() + Vec2(kNewCornerOffset, 0.0);
    CornerEdits::insertCorner(*document_, after + 1, at);
    setCurrentCorner(after + 1);
    emit currentCornerChanged(after + 1);
}

void CornerTable::removeSelectedCorners()
{
    QSet<int> rows;
    for (const QModelIndex &index : view_->selectionModel()->selectedIndexes())
        rows.insert(index.row());
    if (rows.isEmpty() && currentCorner() >= 0)
        rows.insert(currentCorner());
    if (rows.isEmpty())
        return;
    CornerEdits::removeCorners(*document_, QList<int>(rows.begin(), rows.end()));
}

std::vector<Vec2> CornerTable::parseCorners(const QString &text, QString *error)
{
    std::vector<Vec2> corners;
    const QStringList lines = text.split(QRegularExpression(QStringLiteral("\r\n|\r|\n")));
    bool first = true;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QString line = lines[i].trimmed();
        if (line.isEmpty())
            continue;
        const QStringList cells = splitCells(line);
        std::optional<double> x, y;
        if (cells.size() == 2) {
            x = CornerTableModel::parseCoordinate(cells[0]);
            y = CornerTableModel::parseCoordinate(cells[1]);
        }
        const bool header = first
            && std::none_of(cells.begin(), cells.end(),
                            [](const QString &cell) { return CornerTableModel::parseCoordinate(cell).has_value(); });
        first = false;
        if (x && y) {
            corners.emplace_back(*x, *y);
            continue;
        }
        if (header) // "x [m]	y [m]", "East;North"
            continue;
        if (error)
            *error = tr("Line %1 is not a pair of numbers x and y: “%2”. Nothing was pasted.").arg(i + 1).arg(line);
        return {};
    }
    if (corners.size() > kMaximumFieldVertices) {
        if (error)
            *error = tr("%1 corners are more than the %2 a field can have. Nothing was pasted.")
                         .arg(QLocale().toString(qulonglong(corners.size())),
                              QLocale().toString(qulonglong(kMaximumFieldVertices)));
        return {};
    }
    if (corners.empty() && error)
        *error = tr("The clipboard holds no x and y columns to paste.");
    return corners;
}

bool CornerTable::paste(const QString &text)
{
    QString error;
    const std::vector<Vec2> pasted = parseCorners(text, &error);
    if (pasted.empty()) {
        showReason(error);
        return false;
    }
    std::vector<Vec2> corners = document_->field().boundary;
    const std::size_t from = currentCorner() >= 0 ? std::size_t(currentCorner()) : corners.size();
    for (std::size_t k = 0; k < pasted.size(); ++k) {
        if (from + k < corners.size())
            corners[from + k] = pasted[k];
        else
            corners.push_back(pasted[k]);
    }
    if (corners.size() > kMaximumFieldVertices) {
        showReason(tr("%1 corners are more than the %2 a field can have. Nothing was pasted.")
                       .arg(QLocale().toString(qulonglong(corners.size())),
                            QLocale().toString(qulonglong(kMaximumFieldVertices))));
        return false;
    }
    CornerEdits::replaceCorners(*document_, std::move(corners),
                                tr("Paste %n corner(s)", nullptr, int(pasted.size())));
    setCurrentCorner(int(from));
    view_->selectionModel()->select(QItemSelection(model_->index(int(from), 0),
                                                   model_->index(int(from + pasted.size()) - 1,
                                                                 CornerTableModel::ColumnCount - 1)),
                                    QItemSelectionModel::ClearAndSelect);
    return true;
}

void CornerTable::pasteFromClipboard() { paste(QGuiApplication::clipboard()->text()); }

bool CornerTable::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == view_ && (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride)) {
        const auto *key = static_cast<QKeyEvent *>(event);
        const bool pasting = key->matches(QKeySequence::Paste);
        const bool removing = key->key() == Qt::Key_Delete && key->modifiers() == Qt::NoModifier;
        if (pasting || removing) {
            // Taken here before a window's shortcut for the same keys can take it.
            event->accept();
            if (event->type() == QEvent::KeyPress) {
                if (pasting)
                    pasteFromClipboard();
                else
                    removeSelectedCorners();
            }
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace furrow
