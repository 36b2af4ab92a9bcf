#include "panels/ZRefPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "ProjectModel.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/units.h"

namespace cc::ui {

ZRefPanel::ZRefPanel(ProjectModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  level_ = new QDoubleSpinBox(this);
  level_->setRange(-1e7, 1e7);
  level_->setDecimals(3);
  level_->setSuffix(" m");
  auto* setLevel = new QPushButton(tr("Set level"), this);
  method_ = new QComboBox(this);
  for (const auto& n : groundMethodNames()) method_->addItem(QString::fromStdString(n));
  auto* fit = new QPushButton(tr("Fit ground"), this);
  auto* clear = new QPushButton(tr("Clear z-ref"), this);
  field_ = new QComboBox(this);
  for (const auto& n : groundMethodNames()) field_->addItem(QString::fromStdString(n));
  field_->setToolTip(tr("Without a z-ref, plots, trees and selections are measured above this ground model, fitted "
                        "on the whole map (saved with the project; cropcloud-cli run uses it too)"));
  hide_ = new QCheckBox(tr("Hide points below z-ref +"), this);
  margin_ = new QDoubleSpinBox(this);
  margin_->setRange(-5, 50);
  margin_->setValue(0.15);
  margin_->setSingleStep(0.05);
  margin_->setSuffix(" m");
  canopyMin_ = new QDoubleSpinBox(this);
  canopyMin_->setRange(0, 50);
  canopyMin_->setSingleStep(0.05);
  canopyMin_->setSuffix(" m");
  canopyMin_->setValue(model_->canopyMinHeightM());
  canopyMin_->setToolTip(tr("Points at least this far above the z-ref inside a tree's circle count as its canopy"));

  auto* form = new QFormLayout(this);
  form->addRow(status_);
  auto* levelRow = new QHBoxLayout;
  levelRow->addWidget(level_, 1);
  levelRow->addWidget(setLevel);
  form->addRow(tr("Level"), levelRow);
  auto* fitRow = new QHBoxLayout;
  fitRow->addWidget(method_, 1);
  fitRow->addWidget(fit);
  form->addRow(tr("Ground"), fitRow);
  form->addRow(clear);
  form->addRow(tr("No z-ref"), field_);
  auto* hideRow = new QHBoxLayout;
  hideRow->addWidget(hide_);
  hideRow->addWidget(margin_);
  form->addRow(hideRow);
  form->addRow(tr("Canopy from"), canopyMin_);

  connect(setLevel, &QPushButton::clicked, this, [this] {
    model_->undoStack()->push(new SetZRefCommand(model_, ZRef{ZRef::Mode::Level, level_->value(), {}, {}},
                                                 std::nullopt, tr("Set z-ref level")));
  });
  connect(fit, &QPushButton::clicked, this, [this] { emit fitRequested(method_->currentText()); });
  connect(clear, &QPushButton::clicked, this, [this] {
    model_->undoStack()->push(new SetZRefCommand(model_, ZRef{}, std::nullopt, tr("Clear z-ref")));
  });
  connect(field_, &QComboBox::currentTextChanged, this, [this](const QString& method) {
    if (method.toStdString() != model_->project().fieldGround)
      model_->undoStack()->push(new SetFieldGroundCommand(model_, method.toStdString()));
  });
  connect(hide_, &QCheckBox::toggled, this, &ZRefPanel::hideBelowChanged);
  connect(margin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
    if (hide_->isChecked()) emit hideBelowChanged();
  });
  connect(canopyMin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { model_->setParameter("canopy_min_height_m", v); });
  connect(model_, &ProjectModel::zrefChanged, this, &ZRefPanel::refresh);
  connect(model_, &ProjectModel::mapChanged, this, &ZRefPanel::refresh);
  connect(model_, &ProjectModel::projectReset, this, [this] {
    const QSignalBlocker block(canopyMin_);
    canopyMin_->setValue(model_->canopyMinHeightM());
  });
  refresh();
}

void ZRefPanel::refresh() {
  const ZRef& z = model_->project().zref;
  {
    const QSignalBlocker block(field_);
    field_->setCurrentText(QString::fromStdString(model_->project().fieldGround));
  }
  QString s;
  switch (z.mode) {
    case ZRef::Mode::None:
      s = tr("No z-ref: heights stand on the field ground (%1). Use the Z-ref tool to click ground points, type a "
             "level or fit the ground.")
              .arg(QString::fromStdString(model_->project().fieldGround));
      break;
    case ZRef::Mode::Level: s = tr("Level z-ref."); break;
    case ZRef::Mode::Points: s = tr("%n picked point(s).", nullptr, static_cast<int>(z.points.size())); break;
    case ZRef::Mode::Ground: s = tr("Fitted ground: %1.").arg(QString::fromStdString(z.groundMethod)); break;
  }
  // Levels and margins are in the map's unit: feet for much US LiDAR.
  const QString unit = model_->hasMap() ? QString::fromStdString(crsLengthUnit(model_->map()->crs).symbol) : "m";
  for (QDoubleSpinBox* box : {level_, margin_, canopyMin_}) box->setSuffix(" " + unit);
  if (const GroundModel* g = model_->ground(); g && model_->hasMap()) {
    const Map& m = *model_->map();
    const Bounds b = localBounds(m);
    const double zc = g->groundZAt((b.min.x() + b.max.x()) / 2, (b.min.y() + b.max.y()) / 2) + m.offset.z();
    s += tr(" z at the map centre: %1 %2").arg(zc, 0, 'f', 3).arg(unit);
    if (g->kind == GroundModel::Kind::Plane && g->normal.z() < 0.99999)
      s += tr(", tilt %1°").arg(std::acos(std::min(1.0, g->normal.z())) * 180 / M_PI, 0, 'f', 2);
    if (g->groundPoints > 0)
      s += tr(", %1 ground points, RMS %2 %3").arg(g->groundPoints).arg(g->residualRms, 0, 'f', 3).arg(unit);
    const QSignalBlocker block(level_);
    level_->setValue(zc);
  }
  if (!model_->groundProblem().isEmpty()) s += "\n" + model_->groundProblem();
  status_->setText(s);
}

bool ZRefPanel::hideBelow() const { return hide_->isChecked(); }
double ZRefPanel::hideMarginM() const { return margin_->value(); }
void ZRefPanel::setHideBelow(bool on) { hide_->setChecked(on); }

}  // namespace cc::ui
