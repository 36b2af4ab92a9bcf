#include "DocumentController.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include "ProjectModel.h"
#include "cropcloud/error.h"
#include "cropcloud/project.h"
#include "jobs/JobRunner.h"

namespace cc::ui {

DocumentController::DocumentController(ProjectModel* model, JobRunner* jobs, Dialogs* dialogs, QObject* parent)
    : QObject(parent), model_(model), jobs_(jobs), dialogs_(dialogs) {
  autosave_.setInterval(60 * 1000);
  connect(&autosave_, &QTimer::timeout, this, [this] {
    if (model_->modified()) writeRecovery();
  });
  autosave_.start();
}

void DocumentController::openMap(const QString& path, std::function<void(bool)> done) {
  const std::string p = path.toStdString();
  jobs_->run<LoadedMap>(
      tr("Opening %1").arg(QFileInfo(path).fileName()), [p](Progress& pr) { return loadMapForView(p, pr); },
      [this, path, done](LoadedMap& m) {
        model_->setMap(std::move(m));
        addRecent(QFileInfo(path).absoluteFilePath());
        if (done) done(true);
      },
      [this, path, done](const QString& msg) {
        dialogs_->error(tr("Cannot open map"), msg);
        if (done) done(false);
      });
}

void DocumentController::openProject(const QString& path, bool keepCurrentMap, std::function<void(bool)> done) {
  Project p;
  try {
    p = loadProject(path.toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(tr("Cannot open project"), QString::fromStdString(e.what()));
    if (done) done(false);
    return;
  }
  const QString abs = QFileInfo(path).absoluteFilePath();
  const bool sameMap = model_->hasMap() && !p.mapPaths.empty() &&
                       QFileInfo(QString::fromStdString(p.mapPaths.front())).absoluteFilePath() ==
                           QString::fromStdString(model_->project().mapPaths.empty() ? "" : model_->project().mapPaths.front());
  auto apply = [this, p, abs, done](bool ok) {
    if (ok) {
      model_->resetProject(p, abs);
      addRecent(abs);
    }
    if (done) done(ok);
  };
  if (keepCurrentMap || sameMap || p.mapPaths.empty()) {
    if (!model_->hasMap() && !p.mapPaths.empty()) return openMap(QString::fromStdString(p.mapPaths.front()), apply);
    return apply(true);
  }
  openMap(QString::fromStdString(p.mapPaths.front()), apply);
}

bool DocumentController::save() {
  if (model_->path().isEmpty()) {
    const QString p = QFileDialog::getSaveFileName(nullptr, tr("Save project"), "project.cropcloud",
                                                   tr("cropcloud projects (*.cropcloud)"));
    return !p.isEmpty() && saveAs(p);
  }
  return saveAs(model_->path());
}

bool DocumentController::saveAs(const QString& path) {
  QString target = path;
  if (!target.endsWith(".cropcloud")) target += ".cropcloud";
  try {
    saveProject(model_->project(), target.toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(tr("Cannot save project"), QString::fromStdString(e.what()));
    return false;
  }
  model_->setPath(QFileInfo(target).absoluteFilePath());
  model_->markSaved();
  removeRecovery();
  addRecent(model_->path());
  return true;
}

bool DocumentController::confirmDiscard() {
  if (!model_->modified()) return true;
  const auto a = dialogs_->ask(tr("Unsaved changes"), tr("The project has unsaved changes. Save them?"), true);
  if (a == Dialogs::Answer::Cancel) return false;
  if (a == Dialogs::Answer::Yes) return save();
  removeRecovery();
  return true;
}

QStringList DocumentController::recentFiles() const {
  return QSettings().value("recentFiles").toStringList();
}

void DocumentController::addRecent(const QString& path) {
  QStringList r = recentFiles();
  r.removeAll(path);
  r.prepend(path);
  while (r.size() > 10) r.removeLast();
  QSettings().setValue("recentFiles", r);
  emit recentFilesChanged();
}

QString DocumentController::recoveryPath() const {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + "/recovery.cropcloud";
}

void DocumentController::writeRecovery() {
  try {
    saveProject(model_->project(), recoveryPath().toStdString());
  } catch (const std::exception& e) {
    dialogs_->status(tr("Autosave failed: %1").arg(e.what()));
  }
}

void DocumentController::removeRecovery() { QFile::remove(recoveryPath()); }

bool DocumentController::offerRecovery() {
  const QString p = recoveryPath();
  if (!QFileInfo::exists(p)) return false;
  const auto when = QFileInfo(p).lastModified().toString("yyyy-MM-dd hh:mm");
  const auto a = dialogs_->ask(tr("Recover unsaved work"),
                               tr("cropcloud did not close normally. Restore the work autosaved at %1?").arg(when),
                               false);
  if (a != Dialogs::Answer::Yes) {
    removeRecovery();
    return false;
  }
  openProject(p, false, [this](bool ok) {
    if (!ok) return;
    // The restored work is not saved anywhere yet: no path, and marked modified.
    model_->setPath(QString());
    model_->undoStack()->resetClean();
  });
  return true;
}

}  // namespace cc::ui
