#include "commands/GrowthCommands.h"

#include <QFileInfo>
#include <cmath>
#include <limits>

#include "ProjectModel.h"
#include "cropcloud/growth.h"

namespace cc::ui {
namespace {
constexpr const char* kWidthKey = "growth_perimeter_width_m";

std::string dateAt(const Project& p, int index) {
  return index < int(p.mapDates.size()) ? p.mapDates[size_t(index)] : std::string();
}
Eigen::Matrix4d transformAt(const Project& p, int index) {
  return index < int(p.mapTransforms.size()) ? p.mapTransforms[size_t(index)] : Eigen::Matrix4d::Identity();
}
double handAt(const Project& p, int index) {
  return index < int(p.mapHandHeightsM.size()) ? p.mapHandHeightsM[size_t(index)]
                                               : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

AddDatedMapCommand::AddDatedMapCommand(ProjectModel* m, std::string path, std::string date)
    : model_(m), path_(std::move(path)), date_(std::move(date)) {
  setText(QObject::tr("Add dated map %1").arg(QFileInfo(QString::fromStdString(path_)).fileName()));
}
void AddDatedMapCommand::redo() {
  index_ = int(model_->project().mapPaths.size());
  model_->insertMap(index_, path_, date_);
}
void AddDatedMapCommand::undo() { model_->removeMap(index_); }

RemoveDatedMapCommand::RemoveDatedMapCommand(ProjectModel* m, int index)
    : model_(m),
      index_(index),
      path_(m->project().mapPaths.at(size_t(index))),
      date_(dateAt(m->project(), index)),
      handM_(handAt(m->project(), index)),
      transform_(transformAt(m->project(), index)) {
  setText(QObject::tr("Remove map %1").arg(QFileInfo(QString::fromStdString(path_)).fileName()));
}
void RemoveDatedMapCommand::redo() { model_->removeMap(index_); }
void RemoveDatedMapCommand::undo() { model_->insertMap(index_, path_, date_, handM_, transform_); }

SetMapTransformCommand::SetMapTransformCommand(ProjectModel* m, int index, const Eigen::Matrix4d& transform,
                                               const QString& text)
    : model_(m), index_(index), before_(transformAt(m->project(), index)), after_(transform) {
  setText(text);
}
void SetMapTransformCommand::redo() { model_->setMapTransform(index_, after_); }
void SetMapTransformCommand::undo() { model_->setMapTransform(index_, before_); }

SetHandHeightCommand::SetHandHeightCommand(ProjectModel* m, int index, double heightM)
    : model_(m), index_(index), before_(handAt(m->project(), index)), after_(heightM) {
  setText(std::isfinite(heightM) ? QObject::tr("Hand height %1 m").arg(heightM) : QObject::tr("Clear hand height"));
}
void SetHandHeightCommand::redo() { model_->setMapHandHeight(index_, after_); }
void SetHandHeightCommand::undo() { model_->setMapHandHeight(index_, before_); }

SetMapDateCommand::SetMapDateCommand(ProjectModel* m, int index, std::string date)
    : model_(m), index_(index), before_(dateAt(m->project(), index)), after_(std::move(date)) {
  setText(QObject::tr("Set map date %1").arg(QString::fromStdString(after_)));
}
void SetMapDateCommand::redo() { model_->setMapDate(index_, after_); }
void SetMapDateCommand::undo() { model_->setMapDate(index_, before_); }

SetGrowthRegionCommand::SetGrowthRegionCommand(ProjectModel* m, std::vector<Eigen::Vector2d> polygon,
                                               const QString& text)
    : model_(m), before_(m->project().growthRegion), after_(std::move(polygon)) {
  setText(text);
}
void SetGrowthRegionCommand::redo() { model_->setGrowthRegion(after_); }
void SetGrowthRegionCommand::undo() { model_->setGrowthRegion(before_); }

SetPerimeterWidthCommand::SetPerimeterWidthCommand(ProjectModel* m, double widthM) : model_(m), after_(widthM) {
  const auto& params = m->project().parameters;
  const auto it = params.find(kWidthKey);
  before_ = it != params.end() ? it->second : PastureGrowthParams{}.perimeterWidthM;
  setText(QObject::tr("Perimeter width %1 m").arg(widthM));
}
void SetPerimeterWidthCommand::redo() { model_->setParameter(kWidthKey, after_); }
void SetPerimeterWidthCommand::undo() { model_->setParameter(kWidthKey, before_); }

}  // namespace cc::ui
