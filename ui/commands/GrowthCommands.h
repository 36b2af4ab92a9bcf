// Undoable edits of the dated-map series and the growth region (issue 6): adding or removing a dated map, editing a
// map's date, its hand-measured height (seed 000 table 4.3) or its alignment onto the first map, setting the pasture region and its perimeter band
// width.
#pragma once
#include <Eigen/Core>
#include <QUndoCommand>
#include <string>
#include <vector>

namespace cc::ui {
class ProjectModel;

class AddDatedMapCommand : public QUndoCommand {
 public:
  AddDatedMapCommand(ProjectModel* m, std::string path, std::string date);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  std::string path_, date_;
  int index_ = -1;
};

class RemoveDatedMapCommand : public QUndoCommand {
 public:
  RemoveDatedMapCommand(ProjectModel* m, int index);  // index >= 1
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int index_;
  std::string path_, date_;
  double handM_;
  Eigen::Matrix4d transform_;
};

class SetMapDateCommand : public QUndoCommand {
 public:
  SetMapDateCommand(ProjectModel* m, int index, std::string date);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int index_;
  std::string before_, after_;
};

// heightM NaN clears the map's hand measurement.
class SetHandHeightCommand : public QUndoCommand {
 public:
  SetHandHeightCommand(ProjectModel* m, int index, double heightM);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int index_;
  double before_, after_;
};

// A dated map's rigid alignment onto the first map (identity clears it).
class SetMapTransformCommand : public QUndoCommand {
 public:
  SetMapTransformCommand(ProjectModel* m, int index, const Eigen::Matrix4d& transform, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  int index_;
  Eigen::Matrix4d before_, after_;
};

class SetGrowthRegionCommand : public QUndoCommand {
 public:
  SetGrowthRegionCommand(ProjectModel* m, std::vector<Eigen::Vector2d> polygon, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  std::vector<Eigen::Vector2d> before_, after_;
};

// The width of the mowed band around the region (project parameter "growth_perimeter_width_m").
class SetPerimeterWidthCommand : public QUndoCommand {
 public:
  SetPerimeterWidthCommand(ProjectModel* m, double widthM);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* model_;
  double before_, after_;
};

}  // namespace cc::ui
