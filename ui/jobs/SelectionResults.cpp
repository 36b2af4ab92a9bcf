#include "jobs/SelectionResults.h"

#include <QTimer>
#include <cstdio>
#include <optional>

#include "ProjectModel.h"
#include "commands/SelectionCommands.h"
#include "cropcloud/project_tables.h"
#include "jobs/JobRunner.h"

namespace cc::ui {

SelectionResults::SelectionResults(ProjectModel* model, JobRunner* jobs, QObject* parent)
    : QObject(parent), model_(model), jobs_(jobs) {
  // Heights from the z-ref change with it; a new map invalidates every result.
  auto invalidate = [this] {
    ++generation_;
    cache_.clear();
    attempted_.clear();
    emit resultsChanged();
    scheduleRefresh();
  };
  connect(model_, &ProjectModel::zrefChanged, this, invalidate);
  connect(model_, &ProjectModel::mapChanged, this, invalidate);
  connect(model_, &ProjectModel::selectionsChanged, this, [this] {
    emit resultsChanged();
    scheduleRefresh();
  });
  connect(jobs_, &JobRunner::busyChanged, this, [this](bool busy) {
    if (!busy && running_) running_ = false, scheduleRefresh();  // a cancelled job reports neither outcome
  });
}

std::string SelectionResults::key(const SelectionShape& s) {
  std::string k = selectionRoutineToJson(s.routine);
  char buf[64];
  for (const auto& v : s.polygon) {
    std::snprintf(buf, sizeof buf, ";%.17g,%.17g", v.x(), v.y());
    k += buf;
  }
  return k;
}

std::shared_ptr<const SelectionResult> SelectionResults::result(int index) const {
  const auto& sel = model_->project().selections;
  if (index < 0 || index >= static_cast<int>(sel.size()) || !sel[index].routine.any()) return nullptr;
  auto it = cache_.find(key(sel[index]));
  return it == cache_.end() ? nullptr : it->second;
}

std::vector<NamedSelectionResult> SelectionResults::named() const {
  std::vector<NamedSelectionResult> out;
  const auto& sel = model_->project().selections;
  for (size_t k = 0; k < sel.size(); ++k)
    if (auto r = result(static_cast<int>(k))) out.push_back({sel[k].name, r.get()});
  return out;
}

namespace {
// The project's ground for a selection job (core's projectGround, the policy `run` applies): the model's when it is
// there, else fitted in the job when the routine needs it (no ground of its own) and handed back to the model.
struct SelectionJob {
  std::shared_ptr<const Map> map;
  std::optional<GroundModel> ready;
  Project project;
};
struct SelectionOutcome {
  std::shared_ptr<const SelectionResult> result;
  std::optional<GroundModel> fitted;
};

SelectionJob selectionJob(const ProjectModel& model) {
  SelectionJob j{model.map(), std::nullopt, model.project()};
  if (model.ground()) j.ready = *model.ground();
  return j;
}

SelectionOutcome analyse(const SelectionJob& j, const SelectionShape& s, Progress& p) {
  SelectionOutcome out;
  const GroundModel* ground = j.ready ? &*j.ready : nullptr;
  if (!ground && s.routine.groundMethod.empty()) {
    out.fitted = cc::projectGround(j.project, *j.map, p).model;
    ground = &*out.fitted;
  }
  out.result = std::make_shared<const SelectionResult>(analyseSelection(*j.map, s.polygon, s.routine, ground, p));
  return out;
}

void handBack(ProjectModel* model, const SelectionJob& j, const SelectionOutcome& o) {
  if (o.fitted && model->map() == j.map) model->setFittedGround(projectGroundMethod(j.project), *o.fitted);
}
}  // namespace

void SelectionResults::run(int index, const SelectionRoutine& routine, const QString& undoText) {
  if (!model_->hasMap()) return emit failed(tr("Selection"), tr("Open a map first."));
  const auto& sel = model_->project().selections;
  if (index < 0 || index >= static_cast<int>(sel.size()))
    return emit failed(tr("Selection"), tr("Select a selection first (draw one with the Select tool)."));
  SelectionShape after = sel[index];
  after.routine = routine;
  const std::string k = key(after);
  if (cache_.count(k)) {
    model_->undoStack()->push(new EditSelectionCommand(model_, index, after, undoText));
    return;
  }
  const SelectionJob job = selectionJob(*model_);
  const int generation = generation_;
  running_ = true;
  jobs_->run<SelectionOutcome>(
      undoText, [job, after](Progress& p) { return analyse(job, after, p); },
      [this, index, after, k, generation, undoText, job](SelectionOutcome& o) {
        running_ = false;
        const std::shared_ptr<const SelectionResult> r = o.result;
        const auto& now = model_->project().selections;
        // The user may have deleted or redrawn the selection, or changed the z-ref, while the job ran.
        if (generation == generation_ && index < static_cast<int>(now.size()) && now[index].polygon == after.polygon) {
          cache_[k] = r;
          model_->undoStack()->push(new EditSelectionCommand(model_, index, after, undoText));
          emit routineDone(after.routine);
        }
        handBack(model_, job, o);
        scheduleRefresh();
      },
      [this, undoText](const QString& message) {
        running_ = false;
        emit failed(undoText, message);
        scheduleRefresh();
      });
}

void SelectionResults::scheduleRefresh() {
  if (refreshQueued_) return;
  refreshQueued_ = true;
  QTimer::singleShot(0, this, [this] {
    refreshQueued_ = false;
    refreshStale();
  });
}

void SelectionResults::refreshStale() {
  if (running_ || !model_->hasMap()) return;
  const auto& sel = model_->project().selections;
  for (size_t i = 0; i < sel.size(); ++i) {
    const SelectionShape& s = sel[i];
    if (!s.routine.any()) continue;
    const std::string k = key(s);
    if (cache_.count(k) || attempted_.count(k)) continue;
    attempted_.insert(k);
    const SelectionJob job = selectionJob(*model_);
    const int generation = generation_;
    running_ = true;
    const QString title = tr("Analysing %1").arg(QString::fromStdString(s.name));
    jobs_->run<SelectionOutcome>(
        title, [job, s](Progress& p) { return analyse(job, s, p); },
        [this, k, generation, job](SelectionOutcome& o) {
          running_ = false;
          if (generation == generation_) {
            cache_[k] = o.result;
            emit resultsChanged();
          }
          handBack(model_, job, o);
          scheduleRefresh();
        },
        [this, title](const QString& message) {
          running_ = false;
          emit failed(title, message);
          scheduleRefresh();
        });
    return;
  }
}

}  // namespace cc::ui
