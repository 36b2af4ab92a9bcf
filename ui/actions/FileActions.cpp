#include "actions/FileActions.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>

#include "Dialogs.h"
#include "DocumentController.h"
#include "view/CloudView.h"

namespace cc::ui {

FileActions::FileActions(QMainWindow* w, DocumentController* docs, CloudView* view, Dialogs* dialogs)
    : QObject(w), window_(w), docs_(docs), view_(view), dialogs_(dialogs) {
  QMenu* file = w->menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open map..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        window_, tr("Open map"), {}, tr("Point clouds (*.las *.laz *.pcd *.ply *.xyz *.txt *.csv *.asc *.pts)"));
    if (!p.isEmpty() && docs_->confirmDiscard()) docs_->openMap(p);
  });
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open &project..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(window_, tr("Open project"), {}, tr("cropcloud projects (*.cropcloud)"));
    if (!p.isEmpty() && docs_->confirmDiscard()) docs_->openProject(p);
  });
  recent_ = file->addMenu(tr("Open &recent"));
  file->addAction(tr("Add &dated map..."), this, &FileActions::addDatedMapRequested);
  file->addAction(tr("Map &unit..."), docs_, &DocumentController::chooseMapUnit)
      ->setToolTip(tr("The unit of a map file that cannot say its own (PLY, PCD, ASCII, LAS without a CRS)"));
  file->addSeparator();
  file->addAction(tr("&Save project"), docs_, &DocumentController::save, QKeySequence::Save);
  file->addAction(tr("Save project &as..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(window_, tr("Save project as"), "project.cropcloud",
                                                   tr("cropcloud projects (*.cropcloud)"));
    if (!p.isEmpty()) docs_->saveAs(p);
  }, QKeySequence::SaveAs);
  file->addSeparator();
  file_ = file;
  screenshot_ = file->addAction(tr("Save s&creenshot..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(window_, tr("Save screenshot"), "cropcloud.png", tr("PNG (*.png)"));
    if (!p.isEmpty() && !view_->saveScreenshot(p)) dialogs_->error(tr("Screenshot"), tr("Could not write %1").arg(p));
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), window_, &QWidget::close, QKeySequence::Quit);
  connect(docs_, &DocumentController::recentFilesChanged, this, &FileActions::rebuildRecent);
  rebuildRecent();
}

void FileActions::openAny(const QString& path) {
  if (path.endsWith(".cropcloud", Qt::CaseInsensitive))
    docs_->openProject(path);
  else
    docs_->openMap(path);
}

void FileActions::addExportAction(QAction* action) { file_->insertAction(screenshot_, action); }

void FileActions::rebuildRecent() {
  recent_->clear();
  for (const QString& p : docs_->recentFiles())
    recent_->addAction(QFileInfo(p).fileName(), this, [this, p] {
      if (docs_->confirmDiscard()) openAny(p);
    })->setToolTip(p);
  recent_->setEnabled(!recent_->isEmpty());
}

}  // namespace cc::ui
