#include "MainWindow.h"

#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "view/CloudView.h"

namespace cc::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), view_(new CloudView(this)) {
  setWindowTitle("cropcloud");
  setCentralWidget(view_);
  auto* file = menuBar()->addMenu("&File");
  file->addAction("&Open map...", this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, "Open map", {},
                                                   "Point clouds (*.las *.pcd *.ply *.xyz *.txt *.csv)");
    if (!p.isEmpty()) openMap(p);
  }, QKeySequence::Open);
  file->addAction("Save &screenshot...", this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, "Save screenshot", "cropcloud.png", "PNG (*.png)");
    if (!p.isEmpty() && !view_->saveScreenshot(p)) QMessageBox::warning(this, "cropcloud", "Could not write " + p);
  });
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  resize(1400, 900);
}

bool MainWindow::openMap(const QString& path) {
  try {
    map_ = readMap(path.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, "cropcloud: cannot open map", e.what());
    return false;
  }
  view_->showMap(map_);
  statusBar()->showMessage(QString("%1 points  -  %2").arg(map_.size()).arg(path));
  setWindowTitle("cropcloud - " + path);
  return true;
}

}  // namespace cc::ui
