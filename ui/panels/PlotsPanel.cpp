#include "panels/PlotsPanel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ProjectModel.h"
#include "commands/AnnotationCommands.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/annotations.h"
#include "cropcloud/error.h"
#include "cropcloud/map.h"
#include "cropcloud/plots.h"
#include "cropcloud/project_tables.h"
#include "jobs/JobRunner.h"
#include "panels/ResultTableModel.h"
#include "panels/TableExport.h"

namespace cc::ui {
namespace {
// The height percentiles the table shows (a subset of PlotMeasureParams::percentiles, seed 000 table 4).
const double kShown[] = {50, 90, 95, 99};

double percentileOf(const PlotTable& t, const PlotMeasurement& m, double p) {
  for (size_t i = 0; i < t.percentiles.size() && i < m.hPercentiles.size(); ++i)
    if (std::abs(t.percentiles[i] - p) < 1e-9) return m.hPercentiles[i];
  return std::numeric_limits<double>::quiet_NaN();
}

struct DetectResult {
  PlotDetection detection;
  PlotTable table;
  std::shared_ptr<const ProjectGround> fitted;  // the ground fitted by the job, when the model had none
};
struct Measured {
  PlotTable table;
  std::shared_ptr<const ProjectGround> fitted;
};
QDoubleSpinBox* metres(QWidget* parent, double lo, double hi, const QString& suffix = " m") {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(3);
  s->setSingleStep(0.05);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}
}  // namespace

PlotsPanel::PlotsPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent)
    : QWidget(parent), model_(model), jobs_(jobs) {
  std::vector<ResultColumn> cols{{tr("Plot id"), "plot_id", 0, ResultColumn::Kind::Text},
                                 {tr("Plot"), "plot_number", 0}, {tr("Row"), "row", 0}, {tr("Col"), "col", 0},
                                 {tr("Points"), "n_points", 0},  {tr("h max (m)"), "h_max", 3},
                                 {tr("h mean (m)"), "h_mean", 3}};
  for (double p : kShown)
    cols.push_back({tr("h p%1 (m)").arg(p), QString("h_p%1").arg(p), 3});
  cols.push_back({tr("Ground z"), "ground_z", 3});
  cols.push_back({tr("Cover"), "canopy_cover", 2});
  // The annotation columns (issue 5 tool 5): labels of the annotations on the plot, and its own note and flag,
  // edited in place (one undo step each).
  cols.push_back({tr("Annotations"), kAnnotationColumnNames[0], 0, ResultColumn::Kind::Text});
  cols.push_back({tr("Note"), kAnnotationColumnNames[1], 0, ResultColumn::Kind::Text, true});
  cols.push_back({tr("Flag"), kAnnotationColumnNames[2], 0, ResultColumn::Kind::Check, true});
  table_ = new ResultTableModel(cols, this);
  connect(table_, &ResultTableModel::cellEdited, this, &PlotsPanel::editCell);
  view_ = makeSortedResultTable(table_, QAbstractItemView::SingleSelection, this, &sorted_);
  view_->sortByColumn(1, Qt::AscendingOrder);  // by plot number, as the CSV lists them

  count_ = new QSpinBox(this);
  count_->setRange(0, 100000);
  count_->setSpecialValueText(tr("estimate"));
  count_->setToolTip(tr("Number of plots (k of the k-means, seed 000: 112); 0 estimates it from the layout"));
  minHeight_ = new QDoubleSpinBox(this);
  minHeight_->setRange(0, 20);
  minHeight_->setDecimals(2);
  minHeight_->setSingleStep(0.05);
  minHeight_->setSuffix(" m");
  minHeight_->setSpecialValueText(tr("auto"));
  minHeight_->setToolTip(tr("Canopy threshold above ground; auto = 0.4 x the map's p99 height"));
  detect_ = new QPushButton(tr("Detect plots"), this);
  export_ = new QPushButton(tr("Export CSV..."), this);
  exportGeo_ = new QPushButton(tr("Export GeoJSON..."), this);
  lay_ = new QPushButton(tr("Lay grid"), this);
  lay_->setToolTip(tr("Lay a grid by hand from the rows, columns, sizes, pitches and angle below, centred on the "
                      "map; then move and rotate it with the Plot grid tool (G)"));
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  connect(detect_, &QPushButton::clicked, this, &PlotsPanel::detect);
  connect(export_, &QPushButton::clicked, this, &PlotsPanel::exportCsv);
  connect(exportGeo_, &QPushButton::clicked, this, &PlotsPanel::exportGeoJson);
  connect(lay_, &QPushButton::clicked, this, &PlotsPanel::layGridByHand);

  rows_ = new QSpinBox(this);
  cols_ = new QSpinBox(this);
  for (QSpinBox* b : {rows_, cols_}) {
    b->setRange(1, 999);
    b->setKeyboardTracking(false);
  }
  colPitch_ = metres(this, 0.01, 1000);
  rowPitch_ = metres(this, 0.01, 1000);
  length_ = metres(this, 0.01, 1000);
  width_ = metres(this, 0.01, 1000);
  angle_ = metres(this, -180, 180, QString::fromUtf8(" °"));
  angle_->setSingleStep(0.25);
  // Until a grid exists these are the values Lay grid uses: seed 000's 4 x 1.5 m plots, 0.5 m alleys.
  {
    const QSignalBlocker b1(rows_), b2(cols_), b3(colPitch_), b4(rowPitch_), b5(length_), b6(width_);
    rows_->setValue(4), cols_->setValue(4);
    length_->setValue(4.0), width_->setValue(1.5);
    colPitch_->setValue(4.5), rowPitch_->setValue(2.0);
  }
  editTimer_.setSingleShot(true);
  editTimer_.setInterval(250);
  connect(&editTimer_, &QTimer::timeout, this, &PlotsPanel::applyEdits);
  for (QSpinBox* b : {rows_, cols_})
    connect(b, qOverload<int>(&QSpinBox::valueChanged), this, [this] { editTimer_.start(); });
  for (QDoubleSpinBox* b : {colPitch_, rowPitch_, length_, width_, angle_})
    connect(b, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { editTimer_.start(); });

  auto* form = new QFormLayout;
  form->addRow(tr("Expected plots"), count_);
  form->addRow(tr("Min height"), minHeight_);
  auto* rc = new QHBoxLayout;
  rc->addWidget(rows_);
  rc->addWidget(new QLabel(tr("x"), this));
  rc->addWidget(cols_);
  form->addRow(tr("Rows x cols"), rc);
  auto* size = new QHBoxLayout;
  size->addWidget(length_);
  size->addWidget(width_);
  form->addRow(tr("Plot length, width"), size);
  auto* pitch = new QHBoxLayout;
  pitch->addWidget(colPitch_);
  pitch->addWidget(rowPitch_);
  form->addRow(tr("Pitch along, across"), pitch);
  form->addRow(tr("Angle"), angle_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(detect_);
  buttons->addWidget(lay_);
  buttons->addStretch();
  buttons->addWidget(export_);
  buttons->addWidget(exportGeo_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(summary_);
  layout->addWidget(view_, 1);

  connect(model_, &ProjectModel::plotGridChanged, this, &PlotsPanel::refresh);
  connect(model_, &ProjectModel::mapChanged, this, &PlotsPanel::refresh);
  // A project opened with a grid carries no table (it is derived): measure it once the map is there.
  connect(model_, &ProjectModel::plotGridChanged, this, &PlotsPanel::measureIfUnmeasured, Qt::QueuedConnection);
  connect(model_, &ProjectModel::mapChanged, this, &PlotsPanel::measureIfUnmeasured, Qt::QueuedConnection);
  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& cur) {
    model_->selectPlot(cur.isValid() ? sorted_->mapToSource(cur).row() : -1);
  });
  connect(model_, &ProjectModel::annotationsChanged, this, &PlotsPanel::refresh);
  connect(model_, &ProjectModel::zrefChanged, this, &PlotsPanel::remeasure, Qt::QueuedConnection);
  connect(model_, &ProjectModel::selectedPlotChanged, this, &PlotsPanel::showSelectedPlot);
  connect(jobs_, &JobRunner::busyChanged, detect_, [this](bool busy) {
    detect_->setEnabled(!busy);
    if (!busy) measuring_ = false;  // a cancelled job reports neither success nor failure
  });
  refresh();
}

namespace {
// The project's ground for a plots job: the model's when it is there, else fitted in the job (core's projectGround,
// the policy `run` applies) and handed back to the model.
struct JobGround {
  std::shared_ptr<const ProjectGround> ready;
  Project project;
  const ProjectGround& get(const Map& map, Progress& progress, std::shared_ptr<const ProjectGround>& fitted) const {
    if (ready) return *ready;
    fitted = std::make_shared<const ProjectGround>(cc::projectGround(project, map, progress));
    return *fitted;
  }
};

JobGround jobGround(const ProjectModel& model) {
  JobGround g;
  if (model.projectGround()) g.ready = std::make_shared<const ProjectGround>(*model.projectGround());
  g.project = model.project();
  return g;
}

void handBack(ProjectModel* model, const std::shared_ptr<const Map>& map,
              const std::shared_ptr<const ProjectGround>& fitted) {
  if (fitted && model->map() == map && !fitted->userLevel) model->setFittedGround(fitted->name, fitted->model);
}
}  // namespace

void PlotsPanel::detect() {
  if (!model_->hasMap()) return emit failed(tr("Detect plots"), tr("Open a map first."));
  std::shared_ptr<const Map> map = model_->map();
  const JobGround ground = jobGround(*model_);
  PlotDetectParams params;
  params.expectedCount = count_->value();
  params.minHeightM = minHeight_->value();
  const std::string key = groundKey();
  jobs_->run<DetectResult>(
      tr("Detecting plots"),
      [map, ground, params](Progress& progress) {
        DetectResult r;
        const ProjectGround& g = ground.get(*map, progress, r.fitted);
        r.detection = detectPlots(*map, g.model, params, progress);
        // The grid carries the detection's threshold and confidence: the table is the project's, as `run` gives.
        r.table = projectPlots(r.detection.grid, *map, g, progress);
        return r;
      },
      [this, map, key](DetectResult& r) {
        handBack(model_, map, r.fitted);
        measuredOn_ = key;
        model_->undoStack()->push(new SetPlotGridCommand(model_, plotGridToJson(r.detection.grid),
                                                         std::move(r.table), tr("Detect plots")));
        remeasure();
        QStringList notes;
        for (const std::string& n : r.detection.notes) notes << QString::fromStdString(n);
        if (!notes.isEmpty()) summary_->setText(summary_->text() + "\n" + notes.join("\n"));
      },
      [this](const QString& message) {
        emit failed(tr("Detect plots"), message);
      });
}

void PlotsPanel::refresh() {
  const PlotTable& t = model_->plotTable();
  const std::vector<AnnotationColumns> notes = plotAnnotationColumns(model_->project(), t);
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<QString>> text;
  for (size_t k = 0; k < t.plots.size(); ++k) {
    const PlotMeasurement& m = t.plots[k];
    std::vector<double> r{none, double(m.cell.plotNumber), double(m.cell.row), double(m.cell.col), double(m.nPoints),
                          m.hMax, m.hMean};
    for (double p : kShown) r.push_back(percentileOf(t, m, p));
    r.push_back(m.groundZ);
    r.push_back(m.canopyCover);
    std::vector<QString> s(r.size());
    s[0] = QString::fromStdString(m.cell.id);
    s.push_back(QString::fromStdString(notes[k].labels));
    s.push_back(QString::fromStdString(notes[k].note));
    s.push_back(QString::fromStdString(notes[k].flag));
    r.insert(r.end(), 3, none);
    rows.push_back(std::move(r));
    text.push_back(std::move(s));
  }
  table_->setRows(std::move(rows), std::move(text));
  showSelectedPlot();
  const auto& g = model_->plotGrid();
  if (!g) {
    summary_->setText(model_->hasMap() ? tr("No plot grid. Detect plots to lay one over the canopy.")
                                       : tr("Open a map to detect plots."));
  } else {
    summary_->setText(tr("%1 x %2 grid, plots %3 x %4 m, pitch %5 x %6 m, angle %7 deg; %8 plots measured.")
                          .arg(g->rows)
                          .arg(g->cols)
                          .arg(g->plotLengthM, 0, 'f', 2)
                          .arg(g->plotWidthM, 0, 'f', 2)
                          .arg(g->colPitchM, 0, 'f', 2)
                          .arg(g->rowPitchM, 0, 'f', 2)
                          .arg(g->angleRad * 180.0 / M_PI, 0, 'f', 2)
                          .arg(t.plots.size()));
  }
  export_->setEnabled(!t.plots.empty());
  exportGeo_->setEnabled(!t.plots.empty());
  lay_->setEnabled(model_->hasMap());
  for (QWidget* e : std::initializer_list<QWidget*>{rows_, cols_, colPitch_, rowPitch_, length_, width_, angle_})
    e->setEnabled(model_->hasMap());
  if (g) {
    // Showing the model's values must not read as a user edit.
    const QSignalBlocker b1(rows_), b2(cols_), b3(colPitch_), b4(rowPitch_), b5(length_), b6(width_), b7(angle_);
    rows_->setValue(g->rows);
    cols_->setValue(g->cols);
    colPitch_->setValue(g->colPitchM);
    rowPitch_->setValue(g->rowPitchM);
    length_->setValue(g->plotLengthM);
    width_->setValue(g->plotWidthM);
    angle_->setValue(g->angleRad * 180.0 / M_PI);
  }
}

void PlotsPanel::measureIfUnmeasured() {
  const auto& g = model_->plotGrid();
  if (measuring_ || !g || !model_->hasMap() || !model_->plotTable().plots.empty()) return;
  std::shared_ptr<const Map> map = model_->map();
  const JobGround ground = jobGround(*model_);
  const PlotGrid grid = *g;
  const std::string json = model_->project().plotGridJson;
  if (json == unmeasurable_) return;
  measuring_ = true;
  const std::string key = measuredOn_ = groundKey();
  jobs_->run<Measured>(
      tr("Measuring plots"),
      [map, ground, grid](Progress& progress) {
        Measured m;
        m.table = projectPlots(grid, *map, ground.get(*map, progress, m.fitted), progress);
        return m;
      },
      [this, json, map, key](Measured& m) {
        measuring_ = false;
        handBack(model_, map, m.fitted);
        if (key != groundKey()) return remeasure();  // the ground changed while the job ran
        if (m.table.plots.empty()) unmeasurable_ = json;
        model_->setPlotTableFor(json, m.table);
      },
      [this](const QString& message) {
        measuring_ = false;
        emit failed(tr("Measure plots"), message);
      });
}

std::string PlotsPanel::groundKey() const {
  // What the table's ground follows from: the z-ref and the field ground (a fitted model is a function of them).
  const Project& p = model_->project();
  std::ostringstream k;
  k.precision(17);
  k << int(p.zref.mode) << ' ' << p.zref.levelZ << ' ' << p.zref.groundMethod << ' ' << p.fieldGround;
  for (const Eigen::Vector3d& q : p.zref.points) k << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return k.str();
}

void PlotsPanel::remeasure() {
  // The ground changed (another z-ref or field ground): the table follows, as `run` computes it.
  if (!model_->plotGrid() || !model_->hasMap() || groundKey() == measuredOn_) return;
  model_->setPlotTableFor(model_->project().plotGridJson, PlotTable{});
  unmeasurable_.clear();
  measureIfUnmeasured();
}

void PlotsPanel::applyEdits() {
  const auto& current = model_->plotGrid();
  if (!current || !model_->hasMap()) return;
  PlotGrid g = *current;
  if (g.rows != rows_->value() || g.cols != cols_->value()) {
    g.rows = rows_->value();
    g.cols = cols_->value();
    g.enabled.clear();
    g.nudges.clear();
    g.confidence.clear();
  }
  g.colPitchM = colPitch_->value();
  g.rowPitchM = rowPitch_->value();
  g.plotLengthM = length_->value();
  g.plotWidthM = width_->value();
  g.angleRad = angle_->value() * M_PI / 180.0;
  commitGrid(g, tr("Edit plot grid"));
}

void PlotsPanel::commitGrid(const PlotGrid& edited, const QString& text) {
  if (!model_->hasMap()) return;
  // The detection's confidence describes the cells it found, not hand-edited ones; its canopy threshold stays.
  PlotGrid g = edited;
  std::string json;
  try {
    if (plotGridToJson(edited) == model_->project().plotGridJson) return;
    g.confidence.clear();
    json = plotGridToJson(g);
  } catch (const Error& e) {
    emit failed(text, QString::fromStdString(e.what()));
    return refresh();
  }
  std::shared_ptr<const Map> map = model_->map();
  const JobGround ground = jobGround(*model_);
  const std::string key = groundKey();
  jobs_->run<Measured>(
      tr("Measuring plots"),
      [map, ground, g](Progress& progress) {
        Measured m;
        m.table = projectPlots(g, *map, ground.get(*map, progress, m.fitted), progress);
        return m;
      },
      [this, json, text, map, key](Measured& m) {
        handBack(model_, map, m.fitted);
        measuredOn_ = key;
        model_->undoStack()->push(new SetPlotGridCommand(model_, json, std::move(m.table), text));
        remeasure();
      },
      [this, text](const QString& message) {
        emit failed(text, message);
        refresh();
      });
}

void PlotsPanel::layGridByHand() {
  if (!model_->hasMap()) return emit failed(tr("Lay grid"), tr("Open a map first."));
  editTimer_.stop();  // the spin-box values are used here, not as an edit of the old grid
  PlotGrid g;
  g.rows = rows_->value();
  g.cols = cols_->value();
  g.plotLengthM = length_->value();
  g.plotWidthM = width_->value();
  g.colPitchM = colPitch_->value();
  g.rowPitchM = rowPitch_->value();
  g.angleRad = angle_->value() * M_PI / 180.0;
  g.crs = model_->map()->crs;
  // Centred on the map.
  const Bounds b = originalBounds(*model_->map());
  commitGrid(centredGrid(g, 0.5 * (b.min + b.max).head<2>()), tr("Lay plot grid"));
}

void PlotsPanel::exportGeoJson() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export plots GeoJSON"), "plots.geojson", tr("GeoJSON (*.geojson *.json)"));
  if (path.isEmpty()) return;
  try {
    writeGeoJson(path);
  } catch (const std::exception& e) {
    emit failed(tr("Export"), QString::fromStdString(e.what()));
  }
}

void PlotsPanel::exportCsv() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export plots CSV"), "plots.csv", tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  try {
    writeCsv(path);
  } catch (const std::exception& e) {
    emit failed(tr("Export"), QString::fromStdString(e.what()));
  }
}

}  // namespace cc::ui

namespace cc::ui {

void PlotsPanel::writeCsv(const QString& path) const {
  writeTextFile(path.toStdString(), plotsCsv(model_->plotTable(), model_->project()));
}

void PlotsPanel::writeGeoJson(const QString& path) const {
  PlotTable t = model_->plotTable();
  joinAnnotations(t, model_->project());
  writeTextFile(path.toStdString(), plotTableGeoJson(t));
}

void PlotsPanel::editCell(int row, int col, const QString& value) {
  const auto& plots = model_->plotTable().plots;
  if (row < 0 || row >= static_cast<int>(plots.size())) return;
  const std::string id = plots[row].cell.id;
  ItemNote n;
  const auto it = model_->project().plotNotes.find(id);
  if (it != model_->project().plotNotes.end()) n = it->second;
  const QString csvName = table_->headerData(col, Qt::Horizontal, Qt::UserRole).toString();
  if (csvName == kAnnotationColumnNames[1]) n.note = value.trimmed().toStdString();
  else if (csvName == kAnnotationColumnNames[2]) n.flagged = value == "1";
  else return;
  if (it != model_->project().plotNotes.end() ? it->second.note == n.note && it->second.flagged == n.flagged
                                               : n.empty())
    return;
  model_->undoStack()->push(new SetPlotNoteCommand(model_, id, n));
}

void PlotsPanel::showSelectedPlot() {
  const int sel = model_->selectedPlot();
  if (sel < 0 || sel >= table_->rowCount()) {
    if (view_->selectionModel()->hasSelection()) view_->clearSelection();
    return;
  }
  const QModelIndex at = sorted_->mapFromSource(table_->index(sel, 0));
  if (view_->selectionModel()->currentIndex().row() == at.row() && view_->selectionModel()->isRowSelected(at.row(), {}))
    return;
  view_->selectRow(at.row());
  view_->scrollTo(at);
}

}  // namespace cc::ui
