// DocumentController: opening maps (as a job) and projects, Save / Save As, recent files, autosave to a recovery
// file every minute and the recovery offer at the next start. Errors go to Dialogs::error, never a crash.
#pragma once
#include <QObject>
#include <QStringList>
#include <QTimer>
#include <functional>

#include "Dialogs.h"

namespace cc::ui {
class ProjectModel;
class JobRunner;

class DocumentController : public QObject {
  Q_OBJECT
 public:
  DocumentController(ProjectModel* model, JobRunner* jobs, Dialogs* dialogs, QObject* parent = nullptr);

  // done(ok) runs on the UI thread when the load finished or failed. A file that cannot say its unit and looks
  // like millimetres (looksLikeMillimetres, units.h) makes Dialogs::choose ask which unit it is in; the answer is
  // read into the map and kept in the project.
  void openMap(const QString& path, std::function<void(bool)> done = {});
  // unit: the declared unit of a file that cannot say its own ("" = none: ask if it looks like millimetres).
  void openMap(const QString& path, const QString& unit, std::function<void(bool)> done);
  // Loads a .cropcloud file and its map. keepCurrentMap: apply the project to the map already open instead.
  void openProject(const QString& path, bool keepCurrentMap = false, std::function<void(bool)> done = {});
  // File > Map unit...: asks the unit of the map on show and reopens it in that unit (after asking, since the
  // project's edits are in the old unit and are cleared). A map whose CRS names its unit cannot be changed.
  void chooseMapUnit();
  bool save();                          // Save As when the project has no path yet
  bool saveAs(const QString& path);
  // Asks about unsaved changes; false = the user cancelled (keep the window open).
  bool confirmDiscard();
  QStringList recentFiles() const;

  QString recoveryPath() const;
  void writeRecovery();
  void removeRecovery();
  // Offers the recovery file left by a crashed session; true when it was restored.
  bool offerRecovery();

 signals:
  void recentFilesChanged();

 private:
  void addRecent(const QString& path);
  ProjectModel* model_;
  JobRunner* jobs_;
  Dialogs* dialogs_;
  QTimer autosave_;
};

}  // namespace cc::ui
