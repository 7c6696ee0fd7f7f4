// SPDX-License-Identifier: GPL-3.0-or-later
#include "exchange/field_import_dialog.h"

#include "exchange/gis_feature_model.h"
#include "exchange/isoxml_partfield_model.h"
#include "io/file_access.h"
#include "text/problem_text.h"
#include "widgets/field_painter.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace furrow {

namespace {

constexpr double kLargestSimplifyTolerance = 10.0; // [m] more would change the field's shape
constexpr double kLargestConvexTolerance = 50.0;   // [m]
constexpr int kToleranceDecimals = 2;              // [cm]
constexpr double kToleranceStep = 0.05;            // [m]
constexpr int kWidestTable = 900; // [px] the table's first width at most
// The extension loadField (io/field_import.h) reads as an ISOXML TASKDATA.XML.
constexpr const char *kTaskDataExtension = ".xml";

QDoubleSpinBox *toleranceBox(double value, double maximum, const char *objectName, QWidget *parent)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(QLatin1String(objectName));
    box->setRange(0.0, maximum);
    box->setDecimals(kToleranceDecimals);
    box->setSingleStep(kToleranceStep);
    box->setSuffix(FieldImportDialog::tr(" m"));
    box->setValue(value);
    // The import runs when the value is typed in full, not at every key.
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

FieldImportDialog::FieldImportDialog(const QString &path, QWidget *parent)
    : QDialog(parent),
      path_(path),
      fileLabel_(new QLabel(this)),
      featuresLabel_(new QLabel(this)),
      table_(new QTableView(this)),
      simplify_(toleranceBox(kDefaultSimplifyTolerance, kLargestSimplifyTolerance, "simplifyBox", this)),
      convexTolerance_(toleranceBox(kDefaultConvexTolerance, kLargestConvexTolerance, "convexToleranceBox", this)),
      holesAsObstacles_(new QCheckBox(tr("Read &holes as obstacles"), this)),
      result_(new QLabel(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setObjectName(QStringLiteral("fieldImportDialog"));
    setWindowTitle(tr("Import Field"));

    fileLabel_->setObjectName(QStringLiteral("fileLabel"));
    fileLabel_->setText(tr("File: %1").arg(QDir::toNativeSeparators(QFileInfo(path).fileName())));
    fileLabel_->setToolTip(QDir::toNativeSeparators(path));

    // An ISOXML file is listed by partfield, anything else by GIS feature.
    const bool taskData = fileExtension(QFile::encodeName(path).toStdString()) == kTaskDataExtension;
    table_->setObjectName(QStringLiteral("featureTable"));
    if (taskData) {
        partfieldModel_ = new IsoxmlPartfieldModel(this);
        table_->setModel(partfieldModel_);
    } else {
        model_ = new GisFeatureModel(this);
        table_->setModel(model_);
    }
    featuresLabel_->setText(taskData ? tr("&Partfields in the file:") : tr("&Polygons in the file:"));
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setTabKeyNavigation(false); // Tab leaves the table for the tolerances
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    featuresLabel_->setObjectName(QStringLiteral("featuresLabel"));
    featuresLabel_->setBuddy(table_);
    table_->setAccessibleName(QString(featuresLabel_->text()).remove(QLatin1Char('&')));

    result_->setObjectName(QStringLiteral("resultLabel"));
    result_->setWordWrap(true);
    result_->setTextFormat(Qt::PlainText);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    result_->setAccessibleName(tr("Import result"));

    buttons_->setObjectName(QStringLiteral("buttons"));
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("&Import"));

    auto *form = new QFormLayout;
    const auto addRow = [this, form](const QString &text, QWidget *control) {
        auto *label = new QLabel(text, this);
        label->setBuddy(control); // Alt+letter
        control->setAccessibleName(QString(text).remove(QLatin1Char('&')));
        form->addRow(label, control);
    };
    addRow(tr("&Simplify the boundary within:"), simplify_);
    addRow(tr("Plan the convex hull over dents &up to:"), convexTolerance_);
    simplify_->setToolTip(tr("GPS records thousands of corners; corners closer than this to the line through "
                             "their neighbours are dropped. 0 keeps every corner."));
    convexTolerance_->setToolTip(tr("A boundary whose dents are no deeper than this is planned as its convex hull; "
                                    "a deeper dent is refused."));

    holesAsObstacles_->setObjectName(QStringLiteral("holesAsObstaclesBox"));
    if (taskData) {
        holesAsObstacles_->setText(tr("Read &holes and obstacles"));
        holesAsObstacles_->setToolTip(tr("The boundary's holes (ponds, buildings) and the partfield's obstacles "
                                         "become the field's obstacles, which the machine keeps out of; unchecked, a "
                                         "boundary with holes is not imported and obstacles are not read."));
    } else {
        holesAsObstacles_->setToolTip(tr("A polygon's holes (ponds, buildings) become the field's obstacles, which "
                                         "the machine keeps out of; unchecked, a polygon with holes is not imported."));
    }
    holesAsObstacles_->setAccessibleName(QString(holesAsObstacles_->text()).remove(QLatin1Char('&')));
    form->addRow(holesAsObstacles_);
    // ISOXML boundaries are imported as the file states them: no cleaning to choose.
    form->setRowVisible(simplify_, !taskData);
    form->setRowVisible(convexTolerance_, !taskData);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(fileLabel_);
    layout->addWidget(featuresLabel_);
    layout->addWidget(table_, 1);
    layout->addLayout(form);
    layout->addWidget(result_);
    layout->addWidget(buttons_);

    setTabOrder(table_, simplify_);
    setTabOrder(simplify_, convexTolerance_);
    setTabOrder(convexTolerance_, holesAsObstacles_);
    setTabOrder(holesAsObstacles_, buttons_);

    if (taskData)
        listPartfields();
    else
        listFeatures();
    // One polygon needs no choosing: the table shows only when there is a choice.
    const bool choosing = table_->model()->rowCount() > 1;
    featuresLabel_->setVisible(choosing);
    table_->setVisible(choosing);
    if (table_->model()->rowCount() > 0)
        table_->selectRow(0);
    table_->resizeColumnsToContents();
    // Wide enough to show every column at first, within reason for a long name.
    // The stretched last section keeps at least the header's default size.
    const int lastColumn = table_->model()->columnCount() - 1;
    int columnsWidth = 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width()
                     + std::max(table_->columnWidth(lastColumn), table_->horizontalHeader()->defaultSectionSize());
    for (int column = 0; column < lastColumn; ++column)
        columnsWidth += table_->columnWidth(column);
    table_->setMinimumWidth(std::min(columnsWidth, kWidestTable));

    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &FieldImportDialog::reimport);
    connect(table_, &QTableView::activated, this, [this] {
        if (field())
            accept();
    });
    connect(simplify_, &QDoubleSpinBox::valueChanged, this, &FieldImportDialog::reimport);
    connect(convexTolerance_, &QDoubleSpinBox::valueChanged, this, &FieldImportDialog::reimport);
    connect(holesAsObstacles_, &QCheckBox::toggled, this, &FieldImportDialog::reimport);
    connect(buttons_, &QDialogButtonBox::accepted, this, [this] {
        if (field())
            accept();
    });
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    if (choosing)
        table_->setFocus();
    else if (taskData)
        holesAsObstacles_->setFocus();
    else
        simplify_->setFocus();
    reimport();
}

FieldImportDialog::~FieldImportDialog() = default;

void FieldImportDialog::listFeatures()
{
    const Loaded<GisContents> contents = listGisFile(path_.toStdString());
    if (contents.ok())
        model_->setContents(*contents.value);
    else if (!contents.problems.empty())
        listingProblem_ = contents.problems.front();
    // Holes are read as obstacles when the file has any: what it says is kept.
    bool holes = false;
    if (contents.ok())
        for (const GisLayer &layer : contents.value->layers)
            for (const GisFeature &feature : layer.polygons)
                holes = holes || feature.holes > 0;
    holesAsObstacles_->setChecked(holes);
}

void FieldImportDialog::listPartfields()
{
    const std::string fileName = QFile::encodeName(path_).toStdString();
    Expected<std::string, Problem> text = readFileContents(fileName);
    if (!text) {
        listingProblem_ = text.error();
        return;
    }
    taskData_ = std::move(text.value());
    Loaded<std::vector<IsoxmlPartfield>> partfields = isoxmlPartfields(taskData_, fileName);
    if (!partfields.ok()) {
        if (!partfields.problems.empty())
            listingProblem_ = partfields.problems.front();
        return;
    }
    // Holes and obstacles are read when the file has any: what it says is kept.
    bool obstacles = false;
    for (const IsoxmlPartfield &partfield : *partfields.value)
        obstacles = obstacles || partfield.holes > 0 || partfield.obstacles > 0;
    holesAsObstacles_->setChecked(obstacles);
    partfieldModel_->setPartfields(std::move(*partfields.value));
}

GisChoice FieldImportDialog::choice() const
{
    GisChoice chosen;
    const int row = table_->currentIndex().row();
    if (const GisFeature *feature = model_ != nullptr ? model_->feature(row) : nullptr) {
        chosen.layer = feature->layer;
        chosen.featureIndex = feature->featureIndex;
        chosen.part = model_->part(row);
    }
    chosen.cleanup.simplifyTolerance = simplify_->value();
    chosen.cleanup.convexTolerance = convexTolerance_->value();
    chosen.holesAsObstacles = holesAsObstacles_->isChecked();
    return chosen;
}

IsoxmlChoice FieldImportDialog::partfieldChoice() const
{
    IsoxmlChoice chosen;
    if (const int row = table_->currentIndex().row(); row >= 0)
        chosen.index = std::size_t(row);
    chosen.obstacles = holesAsObstacles_->isChecked();
    return chosen;
}

void FieldImportDialog::reimport()
{
    if (listingProblem_) {
        field_.reset();
        problems_ = {*listingProblem_};
    } else if (listsPartfields()) {
        Loaded<Field> loaded = fieldFromIsoxml(taskData_, QFile::encodeName(path_).toStdString(), partfieldChoice());
        field_ = std::move(loaded.value);
        problems_ = std::move(loaded.problems);
    } else {
        GisImport imported = importGisField(path_.toStdString(), choice());
        field_ = std::move(imported.field);
        problems_ = std::move(imported.problems);
    }
    showResult();
    emit importChanged();
}

void FieldImportDialog::showResult()
{
    QStringList lines;
    if (field_) {
        const Field &field = *field_;
        const QString name = field.name.empty() ? tr("The field") : tr("“%1”").arg(QString::fromStdString(field.name));
        lines << tr("%1: %n corners, %2.", nullptr, int(field.boundary.size()))
                     .arg(name, FieldPainter::areaSummary(field, QLocale()));
    } else if (listingProblem_) {
        lines << tr("Nothing can be imported from this file:");
    } else if (listsPartfields()) {
        lines << tr("This partfield cannot be imported:");
    } else {
        lines << tr("This feature cannot be imported:");
    }
    for (const Problem &problem : problems_)
        lines << (problem.isError() ? tr("Error: %1") : tr("Warning: %1")).arg(ProblemText::message(problem));
    result_->setText(lines.join(QLatin1Char('\n')));
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(field_.has_value());
}

} // namespace furrow
