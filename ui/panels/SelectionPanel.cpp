#include "panels/SelectionPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "ProjectModel.h"
#include "commands/SelectionCommands.h"
#include "jobs/SelectionResults.h"

namespace cc::ui {
namespace {
QDoubleSpinBox* metres(QWidget* parent, double lo, double hi, double step, int decimals = 3) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setSuffix(" m");
  return s;
}
QGroupBox* group(const QString& title, QFormLayout*& form, QWidget* parent) {
  auto* g = new QGroupBox(title, parent);
  form = new QFormLayout(g);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  return g;
}
}  // namespace

SelectionPanel::SelectionPanel(ProjectModel* model, SelectionResults* results, QWidget* parent)
    : QWidget(parent), model_(model), results_(results) {
  list_ = new QListWidget(this);
  list_->setMaximumHeight(110);
  list_->setToolTip(tr("Draw selections with the Select tool (S). Double-click a name to rename it."));
  delete_ = new QPushButton(tr("Delete"), this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);

  const SelectionRoutine d;
  const StatisticalOutlierParams od = defaultPlantOutliers();
  outliers_ = new QCheckBox(tr("Remove first"), this);
  outliers_->setChecked(true);
  outliers_->setToolTip(tr("Outlier removal before every other step (seed 001): drops points whose mean distance to "
                           "their k nearest neighbours is above a multiple of the scan's median of it (isolated "
                           "strays; the default, as cropcloud-cli plants) or above the mean + sigma standard "
                           "deviations (seed 001's rule, which also thins clean soil and leaf tips); scattered noise "
                           "otherwise chains the floor to the plants"));
  outlierK_ = new QSpinBox(this);
  outlierK_->setRange(1, 1000);
  outlierK_->setValue(od.k);
  outlierK_->setPrefix(tr("k "));
  outlierSigma_ = new QDoubleSpinBox(this);
  outlierSigma_->setRange(0, 100);
  outlierSigma_->setDecimals(2);
  outlierSigma_->setSingleStep(0.5);
  outlierRule_ = new QComboBox(this);
  outlierRule_->addItem(tr("x median spacing"), true);
  outlierRule_->addItem(tr("sd above mean"), false);
  setOutlierRule(od);
  ground_ = new QComboBox(this);
  ground_->addItem(tr("z-ref of the project"), QString());
  for (const std::string& m : groundMethodNames()) ground_->addItem(QString::fromStdString(m), QString::fromStdString(m));
  ground_->setToolTip(tr("Heights are measured above this ground; a model is fitted on the selection's points only"));
  fit_ = new QPushButton(tr("Fit ground"), this);
  potHeight_ = metres(this, 0, 5, 0.01);
  potHeight_->setValue(d.potHeightM);
  potHeight_->setToolTip(tr("Known pot height subtracted from every height (seed 001); 0 = none"));
  heights_ = new QPushButton(tr("Percentile heights"), this);

  method_ = new QComboBox(this);
  method_->addItem(tr("Euclidean"), int(SelectionClustering::Euclidean));
  method_->addItem(tr("k-means"), int(SelectionClustering::KMeans));
  tolerance_ = metres(this, 0.001, 10, 0.005);
  tolerance_->setValue(d.euclidean.toleranceM);
  tolerance_->setToolTip(tr("A gap this wide starts a new cluster (seed 003: 0.075 m)"));
  minPoints_ = new QSpinBox(this);
  minPoints_->setRange(1, 10000000);
  minPoints_->setValue(int(d.euclidean.minPoints));
  minPoints_->setToolTip(tr("Smaller clusters are dropped as noise (seed 004: 5)"));
  maxPoints_ = new QSpinBox(this);
  maxPoints_->setRange(0, 100000000);
  maxPoints_->setValue(int(d.euclidean.maxPoints));
  maxPoints_->setSpecialValueText(tr("no limit"));
  k_ = new QSpinBox(this);
  k_->setRange(1, 100000);
  k_->setValue(4);
  k_->setToolTip(tr("Number of plants (seed 001: K touching plants)"));
  minHeight_ = metres(this, -0.001, 100, 0.01);
  minHeight_->setSpecialValueText(tr("auto"));
  minHeight_->setValue(-0.001);
  minHeight_->setToolTip(tr("Points higher than this above the ground are clustered; auto = pot height + 0.02 m, "
                            "or 0.05 m without a pot"));
  volume_ = new QCheckBox(tr("Hull volume"), this);
  volume_->setChecked(d.computeVolume);
  cluster_ = new QPushButton(tr("Cluster"), this);

  auto* listRow = new QHBoxLayout;
  listRow->addWidget(list_, 1);
  listRow->addWidget(delete_, 0, Qt::AlignTop);
  QFormLayout* f = nullptr;
  QGroupBox* groundBox = group(tr("Ground and heights"), f, this);
  auto* ob = new QHBoxLayout;
  ob->addWidget(outliers_);
  ob->addWidget(outlierK_);
  ob->addWidget(outlierSigma_);
  f->addRow(tr("Outliers"), ob);
  // On a row of its own: beside the check box and the two numbers it widened the dock and left the 3D view of a
  // 1500-pixel window under 640 pixels wide.
  f->addRow(tr("Outlier rule"), outlierRule_);
  f->addRow(tr("Ground"), ground_);
  f->addRow(tr("Pot height"), potHeight_);
  auto* hb = new QHBoxLayout;
  hb->addWidget(fit_);
  hb->addWidget(heights_);
  f->addRow(hb);
  QGroupBox* clusterBox = group(tr("Plants"), f, this);
  f->addRow(tr("Method"), method_);
  f->addRow(tr("Tolerance"), tolerance_);
  f->addRow(tr("Min points"), minPoints_);
  f->addRow(tr("Max points"), maxPoints_);
  f->addRow(tr("k"), k_);
  f->addRow(tr("Min height"), minHeight_);
  f->addRow(volume_, cluster_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(listRow);
  layout->addWidget(summary_);
  layout->addWidget(groundBox);
  layout->addWidget(clusterBox);
  layout->addStretch(1);

  auto methodShown = [this] {
    const bool km = method_->currentData().toInt() == int(SelectionClustering::KMeans);
    tolerance_->setEnabled(!km), minPoints_->setEnabled(!km), maxPoints_->setEnabled(!km), k_->setEnabled(km);
  };
  connect(method_, qOverload<int>(&QComboBox::currentIndexChanged), this, methodShown);
  methodShown();
  connect(outliers_, &QCheckBox::toggled, this, [this](bool on) {
    outlierK_->setEnabled(on);
    outlierSigma_->setEnabled(on);
    outlierRule_->setEnabled(on);
  });
  connect(fit_, &QPushButton::clicked, this, [this] { runStep("ground"); });
  connect(heights_, &QPushButton::clicked, this, [this] { runStep("heights"); });
  connect(cluster_, &QPushButton::clicked, this, [this] { runStep("cluster"); });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (model_->selectedSelection() >= 0)
      model_->undoStack()->push(new RemoveSelectionCommand(model_, model_->selectedSelection()));
  });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!filling_) model_->selectSelection(row);
  });
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    if (!filling_) rename(list_->row(item), item->text());
  });
  connect(model_, &ProjectModel::selectionsChanged, this, &SelectionPanel::refreshList);
  connect(model_, &ProjectModel::selectedSelectionChanged, this, [this] {
    refreshList();
    showRoutine();
  });
  connect(results_, &SelectionResults::resultsChanged, this, &SelectionPanel::refreshSummary);
  refreshList();
}

void SelectionPanel::refreshList() {
  filling_ = true;
  list_->clear();
  for (const SelectionShape& s : model_->project().selections) {
    auto* item = new QListWidgetItem(QString::fromStdString(s.name), list_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
  }
  list_->setCurrentRow(model_->selectedSelection());
  filling_ = false;
  const bool any = model_->selectedSelection() >= 0;
  for (QWidget* w : {static_cast<QWidget*>(fit_), static_cast<QWidget*>(heights_), static_cast<QWidget*>(cluster_),
                     static_cast<QWidget*>(delete_)})
    w->setEnabled(any);
  refreshSummary();
}

void SelectionPanel::setOutlierRule(const StatisticalOutlierParams& p) {
  outlierK_->setValue(p.k);
  const bool spacing = p.spacingMultiple > 0;
  outlierRule_->setCurrentIndex(outlierRule_->findData(spacing));
  outlierSigma_->setValue(spacing ? p.spacingMultiple : p.stdMultiplier);
}

void SelectionPanel::showRoutine() {
  const int i = model_->selectedSelection();
  if (i < 0) return;
  const SelectionRoutine& r = model_->project().selections.at(i).routine;
  if (!r.any()) return;  // a fresh selection keeps the parameters last used, so a series is quick to analyse
  outliers_->setChecked(r.outliers.k > 0);
  if (r.outliers.k > 0) setOutlierRule(r.outliers);
  ground_->setCurrentIndex(std::max(0, ground_->findData(QString::fromStdString(r.groundMethod))));
  potHeight_->setValue(r.potHeightM);
  if (r.clustering != SelectionClustering::None) method_->setCurrentIndex(method_->findData(int(r.clustering)));
  tolerance_->setValue(r.euclidean.toleranceM);
  minPoints_->setValue(int(r.euclidean.minPoints));
  maxPoints_->setValue(int(r.euclidean.maxPoints));
  if (r.kmeans.k > 0) k_->setValue(r.kmeans.k);
  minHeight_->setValue(r.canopyMinHeightM < 0 ? minHeight_->minimum() : r.canopyMinHeightM);
  volume_->setChecked(r.computeVolume);
}

void SelectionPanel::refreshSummary() {
  const int i = model_->selectedSelection();
  if (i < 0) {
    summary_->setText(model_->project().selections.empty()
                          ? tr("No selection. Use the Select tool (S): drag a box, or click a lasso and double-click.")
                          : tr("Pick a selection in the list or click inside one with the Select tool."));
    return;
  }
  const SelectionShape& s = model_->project().selections.at(i);
  auto r = results_->result(i);
  if (!s.routine.any()) return summary_->setText(tr("%1: nothing run yet.").arg(QString::fromStdString(s.name)));
  if (!r) return summary_->setText(tr("%1: computing...").arg(QString::fromStdString(s.name)));
  QStringList parts{tr("%L1 points").arg(r->points.size())};
  if (s.routine.outliers.k > 0) parts << tr("%L1 outliers removed").arg(r->outliersRemoved);
  if (!s.routine.groundMethod.empty())
    parts << tr("ground %1: %L2 ground points, RMS %3 m")
                 .arg(QString::fromStdString(r->groundName))
                 .arg(r->groundPoints)
                 .arg(r->groundResidualRms, 0, 'f', 3);
  if (r->hasStats) parts << tr("max %1 m, mean %2 m").arg(r->stats.maxM, 0, 'f', 3).arg(r->stats.meanM, 0, 'f', 3);
  if (s.routine.clustering != SelectionClustering::None)
    parts << tr("%n plant(s) above %1 m", "", int(r->traits.size())).arg(r->canopyThresholdM, 0, 'f', 3);
  for (const std::string& note : r->notes) parts << tr("note: %1").arg(QString::fromStdString(note));
  summary_->setText(QString::fromStdString(s.name) + ": " + parts.join("; "));
}

SelectionRoutine SelectionPanel::editedRoutine() const {
  SelectionRoutine r;
  if (outliers_->isChecked()) {
    r.outliers = {outlierK_->value(), 0.0, 0.0};
    (outlierRule_->currentData().toBool() ? r.outliers.spacingMultiple : r.outliers.stdMultiplier) =
        outlierSigma_->value();
  }
  r.groundMethod = ground_->currentData().toString().toStdString();
  r.potHeightM = potHeight_->value();
  r.euclidean.toleranceM = tolerance_->value();
  r.euclidean.minPoints = static_cast<size_t>(minPoints_->value());
  r.euclidean.maxPoints = static_cast<size_t>(maxPoints_->value());
  r.kmeans.k = k_->value();
  r.canopyMinHeightM = minHeight_->value() < 0 ? -1 : minHeight_->value();
  r.computeVolume = volume_->isChecked();
  return r;
}

void SelectionPanel::runStep(const QString& what) {
  const int i = model_->selectedSelection();
  if (i < 0) return;
  const SelectionRoutine current = model_->project().selections.at(i).routine;
  SelectionRoutine r = editedRoutine();
  // Each button adds its step to what was run before on this selection.
  r.heights = current.heights || what == "heights";
  r.clustering = current.clustering;
  if (what == "cluster") r.clustering = static_cast<SelectionClustering>(method_->currentData().toInt());
  const QString name = QString::fromStdString(model_->project().selections.at(i).name);
  const QString text = what == "ground"    ? tr("Fit ground on %1").arg(name)
                       : what == "heights" ? tr("Percentile heights of %1").arg(name)
                                           : tr("Cluster %1").arg(name);
  results_->run(i, r, text);
}

void SelectionPanel::rename(int row, const QString& name) {
  const auto& sel = model_->project().selections;
  if (row < 0 || row >= static_cast<int>(sel.size())) return;
  const std::string n = name.trimmed().toStdString();
  if (n.empty() || n == sel[row].name) return refreshList();
  SelectionShape s = sel[row];
  s.name = n;
  model_->undoStack()->push(new EditSelectionCommand(model_, row, s, tr("Rename selection to %1").arg(name.trimmed())));
}

}  // namespace cc::ui
