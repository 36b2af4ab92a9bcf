// SelectionResults: the derived results of the selections' routines (statistics, plants), computed by
// analyseSelection as jobs and cached by selection content (polygon + routine), so undo/redo finds the earlier
// result at once. Running a routine from the Selection dock pushes its undo step only once the job succeeded;
// selections that arrive with a routine (an opened project) are recomputed one by one in the background.
#pragma once
#include <QObject>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "cropcloud/project.h"

namespace cc::ui {
class JobRunner;
class ProjectModel;

class SelectionResults : public QObject {
  Q_OBJECT
 public:
  SelectionResults(ProjectModel* model, JobRunner* jobs, QObject* parent = nullptr);
  // The result for selection index as it is now; null while it is not computed (or nothing was run on it).
  std::shared_ptr<const SelectionResult> result(int index) const;
  // (name, result) of every selection with a result, in project order (the tables, the CSV exports).
  std::vector<NamedSelectionResult> named() const;
  // Runs routine on selection index; on success stores the result and pushes one undo step named undoText.
  void run(int index, const SelectionRoutine& routine, const QString& undoText);
  bool running() const { return running_; }

 signals:
  void resultsChanged();
  void failed(const QString& title, const QString& message);
  // A routine the user ran finished and its undo step was pushed (the docks bring its table forward).
  void routineDone(const SelectionRoutine& routine);

 private:
  static std::string key(const SelectionShape& s);
  void refreshStale();
  void scheduleRefresh();
  ProjectModel* model_;
  JobRunner* jobs_;
  std::map<std::string, std::shared_ptr<const SelectionResult>> cache_;
  std::set<std::string> attempted_;  // computed in the background once already (failed or cancelled): not retried
  bool running_ = false, refreshQueued_ = false;
  int generation_ = 0;  // bumped when the map or the z-ref changes: results of older jobs are dropped
};

}  // namespace cc::ui
