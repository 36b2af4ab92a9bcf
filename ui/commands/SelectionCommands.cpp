#include "commands/SelectionCommands.h"

#include <QObject>
#include <algorithm>

#include "ProjectModel.h"

namespace cc::ui {

AddSelectionCommand::AddSelectionCommand(ProjectModel* m, SelectionShape s)
    : QUndoCommand(QObject::tr("Add selection %1").arg(QString::fromStdString(s.name))), model_(m),
      shape_(std::move(s)), index_(static_cast<int>(m->project().selections.size())) {}
void AddSelectionCommand::redo() {
  model_->insertSelection(index_, shape_);
  model_->selectSelection(index_);
}
void AddSelectionCommand::undo() { model_->removeSelection(index_); }

RemoveSelectionCommand::RemoveSelectionCommand(ProjectModel* m, int index)
    : QUndoCommand(QObject::tr("Delete selection %1").arg(QString::fromStdString(m->project().selections.at(index).name))),
      model_(m), shape_(m->project().selections.at(index)), index_(index) {}
void RemoveSelectionCommand::redo() { model_->removeSelection(index_); }
void RemoveSelectionCommand::undo() {
  model_->insertSelection(index_, shape_);
  model_->selectSelection(index_);
}

EditSelectionCommand::EditSelectionCommand(ProjectModel* m, int index, SelectionShape after, const QString& text)
    : QUndoCommand(text), model_(m), index_(index), before_(m->project().selections.at(index)),
      after_(std::move(after)) {}
void EditSelectionCommand::redo() { model_->setSelection(index_, after_); }
void EditSelectionCommand::undo() { model_->setSelection(index_, before_); }

std::string nextSelectionName(const Project& p) {
  for (int n = 1;; ++n) {
    const std::string name = "Selection " + std::to_string(n);
    if (std::none_of(p.selections.begin(), p.selections.end(), [&](const SelectionShape& s) { return s.name == name; }))
      return name;
  }
}

}  // namespace cc::ui
