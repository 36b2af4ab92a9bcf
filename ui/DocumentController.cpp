#include "DocumentController.h"

#include "cropcloud/project_tables.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include "ProjectModel.h"
#include "cropcloud/error.h"
#include "cropcloud/project.h"
#include "cropcloud/units.h"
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

namespace {

QStringList unitChoices() {
  QStringList c;
  for (const std::string& u : declarableUnitNames()) c << QString::fromStdString(u);
  return c;
}

// Whether the project holds work placed on the map (cleared when the map is reopened in another unit).
bool hasEdits(const Project& p) {
  return !p.trees.empty() || !p.plotGridJson.empty() || !p.selections.empty() || !p.annotations.empty() ||
         p.zref.mode != ZRef::Mode::None || !p.growthRegion.empty() || p.mapPaths.size() > 1;
}

}  // namespace

void DocumentController::openMap(const QString& path, std::function<void(bool)> done) {
  openMap(path, QString(), std::move(done));
}

void DocumentController::openMap(const QString& path, const QString& unit, std::function<void(bool)> done) {
  const std::string p = path.toStdString(), u = unit.toStdString();
  jobs_->run<LoadedMap>(
      tr("Opening %1").arg(QFileInfo(path).fileName()), [p, u](Progress& pr) { return loadMapForView(p, u, pr); },
      [this, path, unit, done](LoadedMap& m) {
        if (unit.isEmpty() && m.looksLikeMillimetres) {
          const Bounds b = localBounds(*m.map);
          const Eigen::Vector3d e = b.max - b.min;
          const QString answer = dialogs_->choose(
              tr("Which unit is this map in?"),
              tr("%1 does not say its unit. Read in metres it is %2 x %3 x %4 m with points %5 m apart, which looks "
                 "like a scan in millimetres. Unit of its coordinates:")
                  .arg(QFileInfo(path).fileName())
                  .arg(e.x(), 0, 'g', 3)
                  .arg(e.y(), 0, 'g', 3)
                  .arg(e.z(), 0, 'g', 3)
                  .arg(m.spacing, 0, 'g', 2),
              unitChoices(), 0);
          // Another unit: read again, converted to metres on read. Metres: kept, and not asked again.
          if (!answer.isEmpty() && answer != "m") return openMap(path, answer, done);
          if (answer == "m") applyDeclaredUnit(*m.map, "m");
        }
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
  // A map path relative to the project file is read from the project file's folder, as `run` reads it.
  const QString first =
      p.mapPaths.empty() ? QString() : QString::fromStdString(resolveProjectPath(p.mapPaths.front(), abs.toStdString()));
  const bool sameMap = model_->hasMap() && !p.mapPaths.empty() &&
                       QFileInfo(first).absoluteFilePath() ==
                           QString::fromStdString(model_->project().mapPaths.empty() ? "" : model_->project().mapPaths.front());
  const QString unit = p.mapUnits.empty() ? QString() : QString::fromStdString(p.mapUnits.front());
  auto apply = [this, p, abs, done](bool ok) {
    if (ok) {
      model_->resetProject(p, abs);
      addRecent(abs);
    }
    if (done) done(ok);
  };
  if (keepCurrentMap || sameMap || p.mapPaths.empty()) {
    if (!model_->hasMap() && !p.mapPaths.empty())
      return openMap(first, unit, apply);
    // The project declares another unit than the map on show was read in: read it again as the project says.
    if (model_->hasMap() && !unit.isEmpty() && model_->map()->declaredUnit != unit.toStdString())
      return openMap(QString::fromStdString(model_->map()->sourcePath), unit, apply);
    return apply(true);
  }
  openMap(first, unit, apply);
}

void DocumentController::chooseMapUnit() {
  if (!model_->hasMap()) return;
  const Map& m = *model_->map();
  const MapUnitInfo info = mapUnitInfo(m);
  if (info.source == "crs") {
    dialogs_->error(tr("Map unit"), tr("The file's CRS says its coordinates are in %1; that is the unit it is read "
                                       "in.").arg(QString::fromStdString(info.fileUnit.name)));
    return;
  }
  const QStringList choices = unitChoices();
  const QString current = m.declaredUnit.empty() ? QString("m") : QString::fromStdString(m.declaredUnit);
  const QString answer = dialogs_->choose(
      tr("Map unit"),
      tr("Unit of the coordinates in %1 (now %2%3):")
          .arg(QFileInfo(QString::fromStdString(m.sourcePath)).fileName(), current,
               m.declaredUnit.empty() ? tr(", assumed") : QString()),
      choices, std::max(0, int(choices.indexOf(current))));
  if (answer.isEmpty() || answer == current) return;
  if (hasEdits(model_->project()) &&
      dialogs_->ask(tr("Map unit"),
                    tr("Reopen the map in %1? The trees, plots, selections, annotations and z-ref placed on it are "
                       "in its present unit and will be cleared.").arg(answer),
                    false) != Dialogs::Answer::Yes)
    return;
  const QString path = QString::fromStdString(m.sourcePath);
  model_->resetProject(Project{}, QString());
  openMap(path, answer, {});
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
