// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"

#include <QString>
#include <QWidget>

#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;

namespace furrow {

class CornerTableModel;
class ProjectDocument;

/// The corner table for a dock beside the field view: a QTableView on CornerTableModel,
/// Add corner / Remove corner buttons, Delete removing the selected rows and Ctrl+V pasting
/// x/y columns as spreadsheets copy them. Why a typed value or a paste was refused, or why
/// the field cannot be planned, is said below the table. Every change is one undo step.
///
/// A selector ("Corners of:", objectName "ringSelector") chooses the ring shown: the
/// boundary, then each obstacle by name or "Obstacle 2"; for an obstacle its safety margin
/// ("obstacleMarginBox") and name ("obstacleNameEdit") are edited beside the table, and
/// "Add obstacle" / "Delete obstacle" add a square obstacle to type into or delete it.
class CornerTable : public QWidget {
    Q_OBJECT

public:
    /// A corner added after the last of fewer than two lies this far east of it. [m]
    static constexpr double kNewCornerOffset = 10.0;

    explicit CornerTable(ProjectDocument *document, QWidget *parent = nullptr);

    QTableView *tableView() const { return view_; }
    CornerTableModel *model() const { return model_; }
    /// The corner (0-based) of the current row, -1 if none.
    int currentCorner() const;
    /// The ring shown: CornerTableModel::kBoundaryRing (-1) or an obstacle (0-based).
    int currentRing() const;
    QComboBox *ringSelector() const { return ringBox_; }
    /// What the label below the table says (a refusal or the field's problem).
    QString reason() const;

    /// The x/y pairs in `text`, one a line, separated by a tab, semicolon, spaces or a
    /// comma; numbers in the user's locale or the C locale; a first line of words is a
    /// header. Empty, with `error` set, when a line is not a pair of numbers.
    static std::vector<Vec2> parseCorners(const QString &text, QString *error);

public slots:
    /// A corner after the current one, halfway along the edge to the next (the shape stays).
    void addCorner();
    /// The selected rows' corners, else the current one, in one step.
    void removeSelectedCorners();
    /// Pastes `text` (parseCorners()) over the corners from the current row on, appending
    /// what goes beyond; at the end when there is no current row. False when refused.
    bool paste(const QString &text);
    void pasteFromClipboard();
    /// Makes boundary corner `index` (0-based) the current row (the view's selection follows
    /// here); shows the boundary for a corner, and ignores -1 while an obstacle is shown.
    void setCurrentCorner(int index);
    /// Shows obstacle `obstacle`'s ring with corner `corner` current (-1: none); ignored for
    /// obstacle -1 (the field view's selection follows here).
    void setCurrentObstacleCorner(int obstacle, int corner);
    /// Shows ring `obstacle` (-1: the boundary).
    void setCurrentRing(int obstacle);
    /// A square obstacle added (ObstacleEdits::addSquareObstacle) and shown.
    void addObstacle();
    /// The obstacle shown deleted; the boundary is shown again.
    void deleteObstacle();

signals:
    /// The current row of the boundary changed (-1: none): the field view can select the corner.
    void currentCornerChanged(int index);
    /// The current row of an obstacle's ring changed (corner -1: none, the obstacle itself).
    void currentObstacleCornerChanged(int obstacle, int corner);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void showReason(const QString &refusal);
    void updateButtons();
    /// The selector's entries and the margin and name shown, from the document.
    void updateRings();
    void emitCurrent(int row);
    /// Makes `row` of the ring shown current, without saying so.
    void setCurrentRow(int row);

    ProjectDocument *document_;
    CornerTableModel *model_;
    QTableView *view_;
    QPushButton *addButton_;
    QPushButton *removeButton_;
    QLabel *reasonLabel_;
    QLabel *ringLabel_;
    QComboBox *ringBox_;
    QWidget *obstacleBox_;        ///< margin, name and Delete obstacle: shown for an obstacle
    QLabel *marginLabel_;
    QDoubleSpinBox *marginBox_;
    QLabel *nameLabel_;
    QLineEdit *nameEdit_;
    QPushButton *addObstacleButton_;
    QPushButton *deleteObstacleButton_;
    bool updatingRings_ {false};  ///< guards the selector and editors against echoing back
    QString refusal_;
    bool settingCurrent_ {false}; ///< guards the selection against echoing back
    int rowBeforeReset_ {-1};
};

} // namespace furrow
