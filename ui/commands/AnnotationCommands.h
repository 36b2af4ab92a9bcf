// Undoable edits of the annotations (issue 5 tool 5) and of the notes and flags set on plots and trees from their
// table rows. A drag of an annotation (or of one of its vertices) is one undo step: its edits merge.
#pragma once
#include <QUndoCommand>

#include "cropcloud/project.h"

namespace cc::ui {
class ProjectModel;

class AddAnnotationCommand : public QUndoCommand {
 public:
  AddAnnotationCommand(ProjectModel* m, Annotation a);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  Annotation annotation_;
  int index_;
};

class RemoveAnnotationCommand : public QUndoCommand {
 public:
  RemoveAnnotationCommand(ProjectModel* m, int index);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  Annotation annotation_;
  int index_;
};

class EditAnnotationCommand : public QUndoCommand {
 public:
  // dragId > 0: commands with the same annotation and drag id merge into one undo step; 0 never merges.
  EditAnnotationCommand(ProjectModel* m, int index, Annotation after, const QString& text, int dragId = 0);
  void redo() override;
  void undo() override;
  int id() const override { return 1101; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ProjectModel* model_;
  int index_, dragId_;
  Annotation before_, after_;
};

// The note and flag of a plot, by plot id.
class SetPlotNoteCommand : public QUndoCommand {
 public:
  SetPlotNoteCommand(ProjectModel* m, std::string plotId, ItemNote after);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  std::string id_;
  ItemNote before_, after_;
};

}  // namespace cc::ui
