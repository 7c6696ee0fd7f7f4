// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/gis_import.h"
#include "model/field.h"

#include <QDialog>
#include <QString>

#include <optional>

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QTableView;

namespace furrow {

class GisFeatureModel;

/// Imports a field from a GIS vector file (Shapefile, GeoPackage, KML, GML, GeoJSON): lists
/// the file's polygon features when it holds more than one (each part of a multipolygon a
/// row of its own, imported alone: GisChoice::part), takes the simplify and convex
/// tolerances, and shows what the import of the chosen feature gives (its warnings, or why
/// it is refused) before the user accepts. The reading is core's (io/gis_import.h).
///
/// "Read holes as obstacles" (objectName "holesAsObstaclesBox", GisChoice::holesAsObstacles)
/// is checked when the file holds a polygon with holes; unchecked, such a polygon is
/// refused (GisPolygonHoles).
///
///     FieldImportDialog dialog(path, this);
///     if (dialog.exec() == QDialog::Accepted) use(*dialog.field());
class FieldImportDialog : public QDialog {
    Q_OBJECT

public:
    explicit FieldImportDialog(const QString &path, QWidget *parent = nullptr);
    ~FieldImportDialog() override;

    /// The field the current choice imports, ready to plan; none while it is refused.
    const std::optional<Field> &field() const { return import_.field; }
    /// The problems of that import: warnings (simplified, hull planned) or the refusal.
    const Problems &problems() const { return import_.problems; }
    /// The feature, tolerances and layer chosen now.
    GisChoice choice() const;

signals:
    /// The import was done again (another feature or tolerance).
    void importChanged();

private:
    void reimport();
    void showResult();

    QString path_;
    GisImport import_;
    GisFeatureModel *model_;
    QLabel *fileLabel_;
    QLabel *featuresLabel_;
    QTableView *table_;
    QDoubleSpinBox *simplify_;
    QDoubleSpinBox *convexTolerance_;
    QCheckBox *holesAsObstacles_;
    QLabel *result_;
    QDialogButtonBox *buttons_;
    std::optional<Problem> listingProblem_; ///< the file could not be listed
};

} // namespace furrow
