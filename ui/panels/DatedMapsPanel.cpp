#include "panels/DatedMapsPanel.h"

#include <QComboBox>
#include <QDate>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ProjectModel.h"
#include "commands/GrowthCommands.h"
#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/growth.h"
#include "cropcloud/register.h"
#include "jobs/MapAlignment.h"

namespace cc::ui {
namespace {
// "0.21 m 0.41°": how far the alignment moves the first map's centre, and its rotation; "" when not aligned.
QString alignmentText(const Project& p, size_t k, const Map* shown) {
  if (k >= p.mapTransforms.size() || p.mapTransforms[k] == Eigen::Matrix4d::Identity()) return {};
  const Eigen::Matrix4d& t = p.mapTransforms[k];
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  if (shown) {
    const Bounds b = originalBounds(*shown);
    pivot = 0.5 * (b.min + b.max);
  }
  const Eigen::Vector3d shift = t.topLeftCorner<3, 3>() * pivot + t.topRightCorner<3, 1>() - pivot;
  return QObject::tr("%1 m %2°").arg(shift.norm(), 0, 'f', 2).arg(rotationAngleDeg(t), 0, 'f', 2);
}
}  // namespace

DatedMapsPanel::DatedMapsPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent)
    : QWidget(parent), model_(model), aligner_(new MapAligner(model, jobs, this)) {
  table_ = new QTableWidget(0, 4, this);
  table_->setHorizontalHeaderLabels({tr("Map"), tr("Date"), tr("Hand (m)"), tr("Aligned")});
  table_->horizontalHeaderItem(kAlignColumn)
      ->setToolTip(tr("The map's alignment onto the first map (shift at the first map's centre, rotation)"));
  table_->horizontalHeaderItem(kHandColumn)
      ->setToolTip(tr("Mean sward height measured by hand on the map's date (seed 000); empty = not measured"));
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(kDateColumn, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kHandColumn, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kAlignColumn, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  auto* add = new QPushButton(tr("Add dated map..."), this);
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setToolTip(tr("Remove the selected map from the series (the shown map stays)"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(remove_);
  align_ = new QPushButton(tr("Align to first map..."), this);
  align_->setToolTip(tr("Register the selected map onto the first by point-to-plane ICP; growth then measures it "
                        "where it aligns"));
  clearAlign_ = new QPushButton(tr("Clear alignment"), this);
  auto* alignRow = new QHBoxLayout;
  alignRow->addWidget(align_);
  alignRow->addWidget(clearAlign_);
  alignment_ = new QLabel(this);
  alignment_->setWordWrap(true);
  alignment_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  alignment_->hide();

  region_ = new QLabel(this);
  region_->setWordWrap(true);
  auto* fromFile = new QPushButton(tr("From GeoJSON..."), this);
  selections_ = new QComboBox(this);
  fromSelection_ = new QPushButton(tr("Use"), this);
  auto* regionRow = new QHBoxLayout;
  regionRow->addWidget(fromFile);
  regionRow->addWidget(selections_, 1);
  regionRow->addWidget(fromSelection_);
  width_ = new QDoubleSpinBox(this);
  width_->setRange(0.05, 50);
  width_->setDecimals(2);
  width_->setSingleStep(0.25);
  width_->setSuffix(" m");
  width_->setKeyboardTracking(false);
  width_->setToolTip(tr("Width of the mowed band outside the region whose least-squares plane is each date's ground "
                        "(seed 000)"));
  auto* form = new QFormLayout;
  form->addRow(tr("Region:"), region_);
  form->addRow(regionRow);
  form->addRow(tr("Perimeter band:"), width_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addLayout(alignRow);
  layout->addWidget(alignment_);
  layout->addLayout(form);

  connect(add, &QPushButton::clicked, this, &DatedMapsPanel::requestAddDatedMap);
  connect(remove_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    if (row >= 1) model_->undoStack()->push(new RemoveDatedMapCommand(model_, row));
  });
  connect(fromFile, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Growth region"), {}, tr("GeoJSON (*.geojson *.json)"));
    if (!p.isEmpty()) setRegionFromGeoJson(p);
  });
  connect(fromSelection_, &QPushButton::clicked, this, &DatedMapsPanel::regionFromSelection);
  connect(width_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    if (!refreshing_) model_->undoStack()->push(new SetPerimeterWidthCommand(model_, v));
  });
  connect(table_, &QTableWidget::itemChanged, this, &DatedMapsPanel::cellEdited);
  connect(table_, &QTableWidget::currentCellChanged, this, &DatedMapsPanel::updateButtons);
  connect(align_, &QPushButton::clicked, this, [this] { aligner_->requestAlign(table_->currentRow()); });
  connect(clearAlign_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    model_->undoStack()->push(new SetMapTransformCommand(model_, row, Eigen::Matrix4d::Identity(),
                                                         tr("Clear alignment of %1").arg(table_->item(row, 0)->text())));
  });
  connect(aligner_, &MapAligner::failed, this, &DatedMapsPanel::failed);
  connect(aligner_, &MapAligner::aligned, this, [this](int row, const QString& summary) {
    const Project& p = model_->project();
    alignment_->setText(
        tr("%1 aligned. %2").arg(QFileInfo(QString::fromStdString(p.mapPaths[size_t(row)])).fileName(), summary));
    alignment_->setToolTip(MapAligner::matrixText(p.mapTransforms[size_t(row)]));
    alignment_->show();
  });
  connect(model_, &ProjectModel::mapsChanged, this, &DatedMapsPanel::refresh);
  // The last alignment's report holds until the maps change (an undo, another map); aligned shows it after its push.
  for (auto signal : {&ProjectModel::mapsChanged, &ProjectModel::projectReset})
    connect(model_, signal, alignment_, &QLabel::hide);
  connect(model_, &ProjectModel::growthRegionChanged, this, &DatedMapsPanel::refresh);
  connect(model_, &ProjectModel::parametersChanged, this, &DatedMapsPanel::refresh);
  connect(model_, &ProjectModel::handHeightsChanged, this, &DatedMapsPanel::refresh);
  connect(model_, &ProjectModel::projectReset, this, &DatedMapsPanel::refresh);
  refresh();
}

void DatedMapsPanel::refresh() {
  refreshing_ = true;
  const Project& p = model_->project();
  {
    const QSignalBlocker block(table_);
    table_->setRowCount(int(p.mapPaths.size()));
    // Items are updated in place: a refresh can run inside the itemChanged signal of the very cell edited.
    auto cell = [this](int row, int col) {
      QTableWidgetItem* item = table_->item(row, col);
      if (!item) {
        item = new QTableWidgetItem;
        if (col == 0) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        else if (col == kDateColumn) item->setToolTip(tr("ISO date YYYY-MM-DD; double-click to edit"));
        else if (col == kHandColumn) item->setToolTip(tr("Hand-measured mean height, metres; empty = not measured"));
        if (col == kAlignColumn) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        if (col == kHandColumn) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, col, item);
      }
      return item;
    };
    for (size_t k = 0; k < p.mapPaths.size(); ++k) {
      const QString path = QString::fromStdString(p.mapPaths[k]);
      QTableWidgetItem* name = cell(int(k), 0);
      name->setText(QFileInfo(path).fileName() + (k == 0 ? tr(" (shown)") : QString()));
      name->setToolTip(path);
      cell(int(k), kDateColumn)->setText(QString::fromStdString(k < p.mapDates.size() ? p.mapDates[k] : std::string()));
      const double hand = k < p.mapHandHeightsM.size() ? p.mapHandHeightsM[k] : NAN;
      cell(int(k), kHandColumn)->setText(std::isfinite(hand) ? QString::number(hand, 'g', 10) : QString());
      QTableWidgetItem* aligned = cell(int(k), kAlignColumn);
      aligned->setText(k == 0 ? tr("reference") : alignmentText(p, k, model_->map().get()));
      aligned->setToolTip(k < p.mapTransforms.size() && !aligned->text().isEmpty()
                              ? MapAligner::matrixText(p.mapTransforms[k])
                              : tr("Not aligned: used as flown"));
    }
  }
  updateButtons();
  width_->setValue(projectPastureParams(p).perimeterWidthM);
  if (p.growthRegion.size() >= 3) {
    const double area = std::abs(ringArea(p.growthRegion));
    region_->setText(tr("%1 vertices, %2 m²").arg(p.growthRegion.size()).arg(area, 0, 'f', 1));
  } else {
    region_->setText(tr("none (needed for the pasture method)"));
  }
  selections_->clear();
  for (const SelectionShape& s : p.selections)
    if (s.polygon.size() >= 3) selections_->addItem(QString::fromStdString(s.name.empty() ? "selection" : s.name));
  selections_->setEnabled(selections_->count() > 0);
  fromSelection_->setEnabled(selections_->count() > 0);
  refreshing_ = false;
}

void DatedMapsPanel::updateButtons() {
  const int row = table_->currentRow();
  const auto& t = model_->project().mapTransforms;
  remove_->setEnabled(row >= 1);
  align_->setEnabled(row >= 1);
  clearAlign_->setEnabled(row >= 1 && row < int(t.size()) && t[size_t(row)] != Eigen::Matrix4d::Identity());
}

void DatedMapsPanel::cellEdited(QTableWidgetItem* item) {
  if (refreshing_) return;
  if (item->column() == kDateColumn) dateEdited(item->row(), item->text());
  else if (item->column() == kHandColumn) handEdited(item->row(), item->text());
}

void DatedMapsPanel::dateEdited(int row, const QString& edited) {
  const std::string text = edited.trimmed().toStdString();
  try {
    const std::string date = text.empty() ? text : parseIsoDate(text, "date");
    const Project& p = model_->project();
    const std::string before = row < int(p.mapDates.size()) ? p.mapDates[size_t(row)] : std::string();
    if (date != before) model_->undoStack()->push(new SetMapDateCommand(model_, row, date));
    else refresh();
  } catch (const Error& e) {
    refresh();
    emit failed(tr("Map date"), QString::fromStdString(e.what()));
  }
}

void DatedMapsPanel::handEdited(int row, const QString& edited) {
  // Either decimal mark is accepted: the sheet the heights were noted on may use a comma.
  const QString text = edited.trimmed().replace(',', '.');
  bool ok = text.isEmpty();
  const double h = ok ? NAN : text.toDouble(&ok);
  if (!ok || (!text.isEmpty() && (!std::isfinite(h) || h < 0))) {
    refresh();
    emit failed(tr("Hand measurement"),
                tr("'%1' is not a height: type the hand-measured mean height in metres (0.48), or clear the cell.")
                    .arg(edited.trimmed()));
    return;
  }
  const Project& p = model_->project();
  const double before = row < int(p.mapHandHeightsM.size()) ? p.mapHandHeightsM[size_t(row)] : NAN;
  const bool same = std::isfinite(h) ? h == before : !std::isfinite(before);
  if (same) refresh();
  else model_->undoStack()->push(new SetHandHeightCommand(model_, row, h));
}

void DatedMapsPanel::requestAddDatedMap() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Add dated map"), {}, tr("Point clouds (*.las *.laz *.pcd *.ply *.xyz *.txt *.csv *.asc *.pts)"));
  if (path.isEmpty()) return;
  QString proposed = QDate::currentDate().toString(Qt::ISODate);
  try {
    const std::string fromFile = lasCreationDate(path.toStdString());
    if (!fromFile.empty()) proposed = QString::fromStdString(fromFile);
  } catch (const Error&) {
    // An unreadable header date is not fatal here: the user types the date.
  }
  bool ok = false;
  const QString date = QInputDialog::getText(this, tr("Date of %1").arg(QFileInfo(path).fileName()),
                                             tr("Flight date (YYYY-MM-DD):"), QLineEdit::Normal, proposed, &ok);
  if (ok) addDatedMap(path, date);
}

bool DatedMapsPanel::addDatedMap(const QString& path, const QString& date) {
  if (!model_->hasMap()) {
    emit failed(tr("Add dated map"), tr("Open the first map of the field before adding more dates."));
    return false;
  }
  try {
    const std::string d = date.trimmed().isEmpty() ? std::string() : parseIsoDate(date.trimmed().toStdString(), "date");
    model_->undoStack()->push(new AddDatedMapCommand(model_, QFileInfo(path).absoluteFilePath().toStdString(), d));
    return true;
  } catch (const Error& e) {
    emit failed(tr("Add dated map"), QString::fromStdString(e.what()));
    return false;
  }
}

bool DatedMapsPanel::setRegionFromGeoJson(const QString& path) {
  try {
    const std::vector<Region> regions = readGeoJsonRegions(path.toStdString());
    if (regions.empty() || regions.front().polygons.empty())
      throwInput(path.toStdString(), "the file holds no polygon");
    model_->undoStack()->push(new SetGrowthRegionCommand(model_, regions.front().polygons.front().outer,
                                                         tr("Growth region from %1").arg(QFileInfo(path).fileName())));
    return true;
  } catch (const Error& e) {
    emit failed(tr("Growth region"), QString::fromStdString(e.what()));
    return false;
  }
}

void DatedMapsPanel::regionFromSelection() {
  const int pick = selections_->currentIndex();
  int seen = -1;
  for (const SelectionShape& s : model_->project().selections) {
    if (s.polygon.size() < 3 || ++seen != pick) continue;
    model_->undoStack()->push(new SetGrowthRegionCommand(model_, s.polygon, tr("Growth region from selection")));
    return;
  }
}

}  // namespace cc::ui
