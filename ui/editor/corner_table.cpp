// SPDX-License-Identifier: GPL-3.0-or-later
#include "editor/corner_table.h"

#include "editor/corner_table_model.h"
#include "io/reading.h"
#include "widgets/field_editing.h"
#include "widgets/field_painter.h"
#include "widgets/project_document.h"

#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSignalBlocker>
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
#include <cmath>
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

constexpr int kMarginDecimals = 2;   // [cm]
constexpr double kMarginStep = 0.5;  // [m] per arrow key

} // namespace

CornerTable::CornerTable(ProjectDocument *document, QWidget *parent)
    : QWidget(parent), document_(document), model_(new CornerTableModel(document, this)),
      view_(new QTableView(this)), addButton_(new QPushButton(tr("Add corner"), this)),
      removeButton_(new QPushButton(tr("Remove corner"), this)), reasonLabel_(new QLabel(this)),
      ringLabel_(new QLabel(tr("Corners &of:"), this)), ringBox_(new QComboBox(this)), obstacleBox_(new QWidget(this)),
      marginLabel_(new QLabel(tr("Safety &margin:"), obstacleBox_)), marginBox_(new QDoubleSpinBox(obstacleBox_)),
      nameLabel_(new QLabel(tr("&Name:"), obstacleBox_)), nameEdit_(new QLineEdit(obstacleBox_)),
      addObstacleButton_(new QPushButton(tr("Add obstacle"), this)),
      deleteObstacleButton_(new QPushButton(tr("Delete obstacle"), obstacleBox_))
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

    // Which ring the table shows, and for an obstacle its margin and name.
    ringBox_->setObjectName(QStringLiteral("ringSelector"));
    ringLabel_->setObjectName(QStringLiteral("ringSelectorLabel"));
    ringLabel_->setBuddy(ringBox_);
    ringBox_->setAccessibleName(QString(ringLabel_->text()).remove(QLatin1Char('&')));
    ringBox_->setToolTip(tr("The boundary's corners or an obstacle's"));
    marginBox_->setObjectName(QStringLiteral("obstacleMarginBox"));
    marginBox_->setRange(0.0, kMaximumObstacleMargin);
    marginBox_->setDecimals(kMarginDecimals);
    marginBox_->setSingleStep(kMarginStep);
    marginBox_->setSuffix(tr(" m"));
    marginBox_->setToolTip(tr("How far the machine keeps from the obstacle"));
    marginLabel_->setBuddy(marginBox_);
    marginBox_->setAccessibleName(QString(marginLabel_->text()).remove(QLatin1Char('&')));
    nameEdit_->setObjectName(QStringLiteral("obstacleNameEdit"));
    nameEdit_->setPlaceholderText(tr("pond, pylon, tree…"));
    nameLabel_->setBuddy(nameEdit_);
    nameEdit_->setAccessibleName(QString(nameLabel_->text()).remove(QLatin1Char('&')));
    addObstacleButton_->setObjectName(QStringLiteral("addObstacleButton"));
    addObstacleButton_->setAccessibleName(addObstacleButton_->text());
    addObstacleButton_->setToolTip(tr("Add a square obstacle in the middle of the field; type its corners or drag "
                                      "them in obstacle mode"));
    deleteObstacleButton_->setObjectName(QStringLiteral("deleteObstacleButton"));
    deleteObstacleButton_->setAccessibleName(deleteObstacleButton_->text());
    deleteObstacleButton_->setToolTip(tr("Delete the obstacle shown"));

    auto *ringRow = new QHBoxLayout;
    ringRow->addWidget(ringLabel_);
    ringRow->addWidget(ringBox_, 1);
    ringRow->addWidget(addObstacleButton_);
    auto *obstacleForm = new QFormLayout(obstacleBox_);
    obstacleForm->setContentsMargins(0, 0, 0, 0);
    obstacleForm->addRow(marginLabel_, marginBox_);
    obstacleForm->addRow(nameLabel_, nameEdit_);
    obstacleForm->addRow(deleteObstacleButton_);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(addButton_);
    buttons->addWidget(removeButton_);
    buttons->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(ringRow);
    layout->addWidget(obstacleBox_);
    layout->addWidget(view_, 1);
    layout->addLayout(buttons);
    layout->addWidget(reasonLabel_);
    setTabOrder(ringBox_, addObstacleButton_);
    setTabOrder(addObstacleButton_, marginBox_);
    setTabOrder(marginBox_, nameEdit_);
    setTabOrder(nameEdit_, deleteObstacleButton_);
    setTabOrder(deleteObstacleButton_, view_);
    setTabOrder(view_, addButton_);
    setTabOrder(addButton_, removeButton_);

    connect(ringBox_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (updatingRings_)
            return;
        // Entry 0 is the boundary, entry k + 1 obstacle k.
        setCurrentRing(index - 1);
        emitCurrent(currentCorner());
    });
    connect(model_, &CornerTableModel::ringChanged, this, [this] { updateRings(); });
    connect(marginBox_, &QDoubleSpinBox::valueChanged, this, [this](double metres) {
        if (updatingRings_ || currentRing() < 0)
            return;
        ObstacleEdits::setMargin(*document_, currentRing(), metres, ObstacleEdits::marginMergeKey(currentRing()));
    });
    // Typing into the margin or the name is one step, ended when the box is left.
    connect(marginBox_, &QDoubleSpinBox::editingFinished, document_, &ProjectDocument::endEditSession);
    connect(nameEdit_, &QLineEdit::textEdited, this, [this](const QString &name) {
        if (currentRing() >= 0)
            ObstacleEdits::setName(*document_, currentRing(), name, ObstacleEdits::nameMergeKey(currentRing()));
    });
    connect(nameEdit_, &QLineEdit::editingFinished, document_, &ProjectDocument::endEditSession);
    connect(addObstacleButton_, &QPushButton::clicked, this, &CornerTable::addObstacle);
    connect(deleteObstacleButton_, &QPushButton::clicked, this, &CornerTable::deleteObstacle);
    connect(document_, &ProjectDocument::fieldChanged, this, &CornerTable::updateRings);

    connect(addButton_, &QPushButton::clicked, this, &CornerTable::addCorner);
    connect(removeButton_, &QPushButton::clicked, this, &CornerTable::removeSelectedCorners);
    connect(model_, &CornerTableModel::editRefused, this, &CornerTable::showReason);
    // Any change of the field ends an old refusal; the field's own problem stays said.
    connect(document_, &ProjectDocument::fieldChanged, this, [this] { showReason(QString()); });
    connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                updateButtons();
                if (!settingCurrent_)
                    emitCurrent(current.isValid() ? current.row() : -1);
            });
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &CornerTable::updateButtons);
    // Rows are numbered anew when corners come or go: stay on the same row number.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { rowBeforeReset_ = currentCorner(); });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        setCurrentRow(std::min(rowBeforeReset_, model_->rowCount() - 1));
        updateButtons();
    });
    showReason(QString());
    updateRings();
    updateButtons();
}

int CornerTable::currentRing() const { return model_->ring(); }

void CornerTable::emitCurrent(int row)
{
    if (currentRing() == CornerTableModel::kBoundaryRing)
        emit currentCornerChanged(row);
    else
        emit currentObstacleCornerChanged(currentRing(), row);
}

void CornerTable::updateRings()
{
    const Field &field = document_->field();
    updatingRings_ = true;
    QStringList entries {tr("Boundary")};
    for (std::size_t k = 0; k < field.obstacles.size(); ++k)
        entries << ObstacleEdits::displayName(field, int(k));
    QStringList shown;
    for (int i = 0; i < ringBox_->count(); ++i)
        shown << ringBox_->itemText(i);
    if (shown != entries) {
        ringBox_->clear();
        ringBox_->addItems(entries);
    }
    ringBox_->setCurrentIndex(currentRing() + 1);
    const int ring = currentRing();
    obstacleBox_->setVisible(ring >= 0);
    if (ring >= 0) {
        const Obstacle &obstacle = field.obstacles[std::size_t(ring)];
        if (marginBox_->value() != obstacle.margin && std::isfinite(obstacle.margin))
            marginBox_->setValue(obstacle.margin);
        // Not while it is typed into (the cursor would jump): its own edit is already there.
        const QString name = QString::fromStdString(obstacle.name);
        if (nameEdit_->text().trimmed() != name)
            nameEdit_->setText(name);
    }
    updatingRings_ = false;
}

void CornerTable::setCurrentRing(int obstacle)
{
    model_->setRing(obstacle);
    updateRings();
}

void CornerTable::setCurrentObstacleCorner(int obstacle, int corner)
{
    if (obstacle < 0 || std::size_t(obstacle) >= document_->field().obstacles.size())
        return;
    if (obstacle != currentRing())
        setCurrentRing(obstacle);
    setCurrentRow(corner);
}

void CornerTable::addObstacle()
{
    const int obstacle = ObstacleEdits::addSquareObstacle(*document_);
    setCurrentObstacleCorner(obstacle, 0);
    emitCurrent(0);
}

void CornerTable::deleteObstacle()
{
    if (currentRing() < 0)
        return;
    ObstacleEdits::removeObstacle(*document_, currentRing());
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
    // An obstacle keeps three corners; Delete obstacle removes it whole.
    const int least = currentRing() == CornerTableModel::kBoundaryRing ? 0 : ObstacleEdits::kMinimumCorners;
    removeButton_->setEnabled(model_->rowCount() > least);
}

void CornerTable::setCurrentCorner(int index)
{
    if (currentRing() != CornerTableModel::kBoundaryRing) {
        if (index < 0)
            return; // the view's boundary selection went; the obstacle shown stays
        setCurrentRing(CornerTableModel::kBoundaryRing);
    }
    setCurrentRow(index);
}

void CornerTable::setCurrentRow(int row)
{
    if (row == currentCorner())
        return;
    settingCurrent_ = true;
    if (row >= 0 && row < model_->rowCount()) {
        const int column = std::max(view_->currentIndex().column(), 0);
        view_->setCurrentIndex(model_->index(row, column));
    } else {
        view_->setCurrentIndex(QModelIndex());
    }
    settingCurrent_ = false;
}

void CornerTable::addCorner()
{
    const std::vector<Vec2> &corners = model_->corners();
    const int count = int(corners.size());
    const int after = currentCorner() >= 0 ? currentCorner() : count - 1;
    Vec2 at(0.0, 0.0);
    if (count >= 2)
        at = (corners[std::size_t(after)] + corners[std::size_t((after + 1) % count)]) / 2.0;
    else if (count == 1)
        at = corners.front() + Vec2(kNewCornerOffset, 0.0);
    if (currentRing() == CornerTableModel::kBoundaryRing) {
        CornerEdits::insertCorner(*document_, after + 1, at);
        setCurrentCorner(after + 1);
    } else {
        ObstacleEdits::insertCorner(*document_, currentRing(), after + 1, at);
        setCurrentObstacleCorner(currentRing(), after + 1);
    }
    emitCurrent(after + 1);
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
    if (currentRing() == CornerTableModel::kBoundaryRing) {
        CornerEdits::removeCorners(*document_, QList<int>(rows.begin(), rows.end()));
    } else if (!ObstacleEdits::removeCorners(*document_, currentRing(), QList<int>(rows.begin(), rows.end()))) {
        showReason(tr("An obstacle keeps at least three corners; Delete obstacle removes the whole obstacle."));
    }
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
    std::vector<Vec2> corners = model_->corners();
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
    const QString undoText = tr("Paste %n corner(s)", nullptr, int(pasted.size()));
    if (currentRing() == CornerTableModel::kBoundaryRing)
        CornerEdits::replaceCorners(*document_, std::move(corners), undoText);
    else
        ObstacleEdits::replaceCorners(*document_, currentRing(), std::move(corners), undoText);
    setCurrentRow(int(from));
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
