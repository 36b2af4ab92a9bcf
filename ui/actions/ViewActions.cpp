#include "actions/ViewActions.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QSpinBox>
#include <QToolBar>

#include "view/CloudView.h"
#include "view/Colouring.h"
#include "view/ScenePresenter.h"

namespace cc::ui {

ViewActions::ViewActions(QMainWindow* w, CloudView* view, ScenePresenter* scene) : QObject(w) {
  QMenu* menu = w->menuBar()->addMenu(tr("&View"));
  QToolBar* bar = w->addToolBar(tr("View"));
  bar->setObjectName("viewToolbar");
  top_ = menu->addAction(tr("&Top view"));
  top_->setCheckable(true);
  top_->setShortcut(Qt::Key_T);
  top_->setToolTip(tr("Orthographic plan view (T); off = 3D orbit"));
  connect(top_, &QAction::toggled, view, &CloudView::setTopView);
  QAction* reset = menu->addAction(tr("&Reset view"), view, &CloudView::resetView);
  reset->setShortcut(Qt::Key_R);
  bar->addAction(top_);
  bar->addAction(reset);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Colour by "), bar));
  colour_ = new QComboBox(bar);
  for (ColourBy c : {ColourBy::Elevation, ColourBy::Height, ColourBy::Intensity, ColourBy::Classification,
                     ColourBy::Rgb, ColourBy::Plot})
    colour_->addItem(colourByName(c), static_cast<int>(c));
  bar->addWidget(colour_);
  connect(colour_, qOverload<int>(&QComboBox::activated), this, [this](int) { fixed_ = true; });
  connect(colour_, qOverload<int>(&QComboBox::currentIndexChanged), scene,
          [this, scene](int) { scene->setColourBy(static_cast<ColourBy>(colour_->currentData().toInt())); });
  bar->addWidget(new QLabel(tr("  Point size "), bar));
  auto* size = new QSpinBox(bar);
  size->setRange(1, 10);
  size->setValue(2);
  bar->addWidget(size);
  connect(size, qOverload<int>(&QSpinBox::valueChanged), view, [view](int px) { view->setPointSize(px); });
}

void ViewActions::chooseColourFor(const Map& map) {
  if (fixed_ || !hasRealRgb(map)) return;
  const int rgb = colour_->findData(static_cast<int>(ColourBy::Rgb));
  if (rgb >= 0) colour_->setCurrentIndex(rgb);
}

}  // namespace cc::ui
