// Undoable edits of the project's selections (issue 5, tool 4): add a box or lasso, delete, rename, and set the
// routine run on a selection (its result is derived and cached by SelectionResults, so undo is instant).
#pragma once
#include <QUndoCommand>

#include "cropcloud/project.h"

namespace cc::ui {
class ProjectModel;

class AddSelectionCommand : public QUndoCommand {
 public:
  AddSelectionCommand(ProjectModel* m, SelectionShape s);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  SelectionShape shape_;
  int index_;
};

class RemoveSelectionCommand : public QUndoCommand {
 public:
  RemoveSelectionCommand(ProjectModel* m, int index);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  SelectionShape shape_;
  int index_;
};

// Rename (name) or change the routine (routine) of one selection: before and after are whole shapes.
class EditSelectionCommand : public QUndoCommand {
 public:
  EditSelectionCommand(ProjectModel* m, int index, SelectionShape after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int index_;
  SelectionShape before_, after_;
};

// A default name not used by another selection: "Selection 1", "Selection 2", ...
std::string nextSelectionName(const Project& p);

}  // namespace cc::ui
