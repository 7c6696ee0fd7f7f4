// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/gis_import.h"
#include "io/isoxml.h"
#include "model/field.h"

#include <QDialog>
#include <QString>

#include <optional>
#include <string>

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QTableView;

namespace furrow {

class GisFeatureModel;
class IsoxmlPartfieldModel;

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
/// An ISOXML TASKDATA.XML (a .xml file, as loadField reads it) is listed by partfield
/// instead (IsoxmlPartfieldModel: designator, id, stated area, boundary, holes, obstacles),
/// the chosen one imported by fieldFromIsoxml (partfieldChoice()); a partfield without a
/// boundary is listed but cannot be imported, the result saying why. The tolerances do not
/// apply to it and are hidden; "Read holes and obstacles" reads the boundary's holes and the
/// PLNs of type 6 (IsoxmlChoice::obstacles).
///
///     FieldImportDialog dialog(path, this);
///     if (dialog.exec() == QDialog::Accepted) use(*dialog.field());
class FieldImportDialog : public QDialog {
    Q_OBJECT

public:
    explicit FieldImportDialog(const QString &path, QWidget *parent = nullptr);
    ~FieldImportDialog() override;

    /// The field the current choice imports, ready to plan; none while it is refused.
    const std::optional<Field> &field() const { return field_; }
    /// The problems of that import: warnings (simplified, hull planned) or the refusal.
    const Problems &problems() const { return problems_; }
    /// The feature, tolerances and layer chosen now (a GIS file).
    GisChoice choice() const;
    /// Whether the dialog lists an ISOXML file's partfields rather than GIS features.
    bool listsPartfields() const { return partfieldModel_ != nullptr; }
    /// The partfield chosen now (an ISOXML file): its row as IsoxmlChoice::index, and
    /// whether holes and obstacles are read.
    IsoxmlChoice partfieldChoice() const;

signals:
    /// The import was done again (another feature or tolerance).
    void importChanged();

private:
    void listFeatures();
    void listPartfields();
    void reimport();
    void showResult();

    QString path_;
    std::optional<Field> field_;
    Problems problems_;
    GisFeatureModel *model_ {nullptr};                ///< a GIS file's features
    IsoxmlPartfieldModel *partfieldModel_ {nullptr};  ///< or an ISOXML file's partfields
    std::string taskData_;                            ///< the ISOXML file's text, read once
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
