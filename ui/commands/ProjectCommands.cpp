#include "commands/ProjectCommands.h"

#include "ProjectModel.h"

namespace cc::ui {

SetZRefCommand::SetZRefCommand(ProjectModel* m, ZRef next, std::optional<GroundModel> fitted, const QString& text)
    : QUndoCommand(text),
      model_(m),
      before_(m->project().zref),
      after_(std::move(next)),
      fittedAfter_(std::move(fitted)) {
  if (before_.mode == ZRef::Mode::Ground && m->ground()) fittedBefore_ = *m->ground();
}
void SetZRefCommand::redo() { model_->setZRef(after_, fittedAfter_); }
void SetZRefCommand::undo() { model_->setZRef(before_, fittedBefore_); }

SetFieldGroundCommand::SetFieldGroundCommand(ProjectModel* m, std::string method)
    : QUndoCommand(QObject::tr("Field ground %1").arg(QString::fromStdString(method))),
      model_(m),
      before_(m->project().fieldGround),
      after_(std::move(method)) {}
void SetFieldGroundCommand::redo() { model_->setFieldGround(after_); }
void SetFieldGroundCommand::undo() { model_->setFieldGround(before_); }

AddTreeCommand::AddTreeCommand(ProjectModel* m, TreeMark t)
    : QUndoCommand(QObject::tr("Add tree")), model_(m), tree_(t),
      index_(static_cast<int>(m->project().trees.size())) {}
void AddTreeCommand::redo() {
  model_->insertTree(index_, tree_);
  model_->selectTree(index_);
}
void AddTreeCommand::undo() { model_->removeTree(index_); }

RemoveTreeCommand::RemoveTreeCommand(ProjectModel* m, int index)
    : QUndoCommand(QObject::tr("Delete tree")), model_(m), tree_(m->project().trees.at(index)), index_(index) {}
void RemoveTreeCommand::redo() { model_->removeTree(index_); }
void RemoveTreeCommand::undo() {
  model_->insertTree(index_, tree_);
  model_->selectTree(index_);
}

EditTreeCommand::EditTreeCommand(ProjectModel* m, int index, TreeMark after, int dragId, const QString& text)
    : QUndoCommand(text), model_(m), index_(index), dragId_(dragId), before_(m->project().trees.at(index)),
      after_(after) {}
void EditTreeCommand::redo() { model_->setTree(index_, after_); }
void EditTreeCommand::undo() { model_->setTree(index_, before_); }
bool EditTreeCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditTreeCommand*>(other);
  if (o->index_ != index_ || o->dragId_ != dragId_) return false;
  after_ = o->after_;
  return true;
}

SetActiveFurrowCommand::SetActiveFurrowCommand(ProjectModel* m, int furrow)
    : QUndoCommand(QObject::tr("New furrow")), model_(m), before_(m->project().activeFurrow), after_(furrow) {}
void SetActiveFurrowCommand::redo() { model_->setActiveFurrow(after_); }
void SetActiveFurrowCommand::undo() { model_->setActiveFurrow(before_); }

SetPlotGridCommand::SetPlotGridCommand(ProjectModel* m, std::string gridJson, PlotTable table, const QString& text)
    : QUndoCommand(text), model_(m), beforeJson_(m->project().plotGridJson), afterJson_(std::move(gridJson)),
      beforeTable_(m->plotTable()), afterTable_(std::move(table)) {}
void SetPlotGridCommand::redo() { model_->setPlotGrid(afterJson_, afterTable_); }
void SetPlotGridCommand::undo() { model_->setPlotGrid(beforeJson_, beforeTable_); }

}  // namespace cc::ui
