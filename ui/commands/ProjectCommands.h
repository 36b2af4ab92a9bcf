// Undoable edits of the project: every change a user makes goes through one of these QUndoCommands.
// A drag (moving or resizing a tree) is one undo step: repeated EditTree commands of one drag merge.
#pragma once
#include <QUndoCommand>
#include <optional>

#include "cropcloud/plots.h"
#include "cropcloud/project.h"

namespace cc::ui {
class ProjectModel;

class SetZRefCommand : public QUndoCommand {
 public:
  SetZRefCommand(ProjectModel* m, ZRef next, std::optional<GroundModel> fitted, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  ZRef before_, after_;
  std::optional<GroundModel> fittedBefore_, fittedAfter_;
};

// The ground heights stand on when no z-ref is set (Project::fieldGround).
class SetFieldGroundCommand : public QUndoCommand {
 public:
  SetFieldGroundCommand(ProjectModel* m, std::string method);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  std::string before_, after_;
};

class AddTreeCommand : public QUndoCommand {
 public:
  AddTreeCommand(ProjectModel* m, TreeMark t);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  TreeMark tree_;
  int index_;
};

class RemoveTreeCommand : public QUndoCommand {
 public:
  RemoveTreeCommand(ProjectModel* m, int index);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  TreeMark tree_;
  int index_;
};

class EditTreeCommand : public QUndoCommand {
 public:
  // dragId: commands with the same tree and drag id merge into one undo step.
  EditTreeCommand(ProjectModel* m, int index, TreeMark after, int dragId, const QString& text);
  void redo() override;
  void undo() override;
  int id() const override { return 1001; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ProjectModel* model_;
  int index_, dragId_;
  TreeMark before_, after_;
};

class SetActiveFurrowCommand : public QUndoCommand {
 public:
  SetActiveFurrowCommand(ProjectModel* m, int furrow);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int before_, after_;
};

// Sets (or, with an empty JSON, removes) the plot grid together with its measured table.
class SetPlotGridCommand : public QUndoCommand {
 public:
  SetPlotGridCommand(ProjectModel* m, std::string gridJson, PlotTable table, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  std::string beforeJson_, afterJson_;
  PlotTable beforeTable_, afterTable_;
};

}  // namespace cc::ui
