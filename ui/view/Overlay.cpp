#include "view/Overlay.h"

#include <cmath>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkLabeledDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace cc::ui {

Overlay::Overlay(double lineWidth)
    : lines_(vtkSmartPointer<vtkPolyData>::New()),
      labelsPoly_(vtkSmartPointer<vtkPolyData>::New()),
      markers_(vtkSmartPointer<vtkPolyData>::New()) {
  auto lm = vtkSmartPointer<vtkPolyDataMapper>::New();
  lm->SetInputData(lines_);
  lm->SetColorModeToDirectScalars();
  lm->SetScalarModeToUseCellData();
  linesActor_ = vtkSmartPointer<vtkActor>::New();
  linesActor_->SetMapper(lm);
  linesActor_->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
  linesActor_->GetProperty()->LightingOff();
  linesActor_->PickableOff();

  auto mm = vtkSmartPointer<vtkPolyDataMapper>::New();
  mm->SetInputData(markers_);
  mm->SetColorModeToDirectScalars();
  markersActor_ = vtkSmartPointer<vtkActor>::New();
  markersActor_->SetMapper(mm);
  markersActor_->GetProperty()->SetPointSize(11);
  markersActor_->GetProperty()->RenderPointsAsSpheresOn();
  markersActor_->PickableOff();

  auto tm = vtkSmartPointer<vtkLabeledDataMapper>::New();
  tm->SetInputData(labelsPoly_);
  tm->SetLabelModeToLabelFieldData();
  tm->SetFieldDataName("labels");
  tm->GetLabelTextProperty()->SetFontSize(13);
  tm->GetLabelTextProperty()->SetColor(1, 1, 1);
  tm->GetLabelTextProperty()->BoldOn();
  tm->GetLabelTextProperty()->ShadowOn();
  tm->GetLabelTextProperty()->SetJustificationToLeft();
  labelsActor_ = vtkSmartPointer<vtkActor2D>::New();
  labelsActor_->SetMapper(tm);
  labelsActor_->PickableOff();
  commit();
}

void Overlay::attach(vtkRenderer* r) {
  r->AddActor(linesActor_);
  r->AddActor(markersActor_);
  r->AddActor2D(labelsActor_);
}

void Overlay::clear() {
  pts_.clear();
  segs_.clear();
  segColour_.clear();
  labelPts_.clear();
  labels_.clear();
  markerPts_.clear();
  markerColour_.clear();
}

void Overlay::segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb c) {
  const int i = static_cast<int>(pts_.size());
  pts_.push_back(a);
  pts_.push_back(b);
  segs_.push_back({i, i + 1});
  segColour_.push_back(c);
}

void Overlay::cross(const Eigen::Vector3d& o, double h, Rgb c) {
  segment(o + Eigen::Vector3d(-h, -h, 0), o + Eigen::Vector3d(h, h, 0), c);
  segment(o + Eigen::Vector3d(-h, h, 0), o + Eigen::Vector3d(h, -h, 0), c);
}

void Overlay::circle(const Eigen::Vector3d& o, double r, Rgb c, int n) {
  std::vector<Eigen::Vector3d> ring;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    ring.push_back(o + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
  }
  polyline(ring, true, c);
}

void Overlay::dashed(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double dash, double gap, Rgb c) {
  const double len = (b - a).norm();
  if (len <= 0) return;
  const Eigen::Vector3d u = (b - a) / len;
  for (double s = 0; s < len; s += dash + gap) segment(a + u * s, a + u * std::min(s + dash, len), c);
}

void Overlay::polyline(const std::vector<Eigen::Vector3d>& p, bool closed, Rgb c) {
  for (size_t k = 0; k + 1 < p.size(); ++k) segment(p[k], p[k + 1], c);
  if (closed && p.size() > 2) segment(p.back(), p.front(), c);
}

void Overlay::label(const Eigen::Vector3d& at, const QString& text) {
  labelPts_.push_back(at);
  labels_.push_back(text);
}

void Overlay::marker(const Eigen::Vector3d& at, Rgb c) {
  markerPts_.push_back(at);
  markerColour_.push_back(c);
}

void Overlay::commit() {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  for (const auto& p : pts_) pts->InsertNextPoint(p.data());
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto col = vtkSmartPointer<vtkUnsignedCharArray>::New();
  col->SetNumberOfComponents(3);
  for (size_t k = 0; k < segs_.size(); ++k) {
    const vtkIdType ids[2] = {segs_[k][0], segs_[k][1]};
    cells->InsertNextCell(2, ids);
    col->InsertNextTypedTuple(segColour_[k].data());
  }
  lines_->Initialize();
  lines_->SetPoints(pts);
  lines_->SetLines(cells);
  lines_->GetCellData()->SetScalars(col);

  auto lp = vtkSmartPointer<vtkPoints>::New();
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("labels");
  for (size_t k = 0; k < labelPts_.size(); ++k) {
    lp->InsertNextPoint(labelPts_[k].data());
    names->InsertNextValue(labels_[k].toStdString());
  }
  labelsPoly_->Initialize();
  labelsPoly_->SetPoints(lp);
  labelsPoly_->GetPointData()->AddArray(names);

  auto mp = vtkSmartPointer<vtkPoints>::New();
  auto mv = vtkSmartPointer<vtkCellArray>::New();
  auto mc = vtkSmartPointer<vtkUnsignedCharArray>::New();
  mc->SetNumberOfComponents(3);
  for (size_t k = 0; k < markerPts_.size(); ++k) {
    const vtkIdType id = mp->InsertNextPoint(markerPts_[k].data());
    mv->InsertNextCell(1, &id);
    mc->InsertNextTypedTuple(markerColour_[k].data());
  }
  markers_->Initialize();
  markers_->SetPoints(mp);
  markers_->SetVerts(mv);
  markers_->GetPointData()->SetScalars(mc);
}

void Overlay::setVisible(bool on) {
  linesActor_->SetVisibility(on);
  markersActor_->SetVisibility(on);
  labelsActor_->SetVisibility(on);
}

}  // namespace cc::ui

namespace cc::ui {

void Overlay::setLabelColour(Rgb c) {
  auto* mapper = vtkLabeledDataMapper::SafeDownCast(labelsActor_->GetMapper());
  if (mapper) mapper->GetLabelTextProperty()->SetColor(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
}

}  // namespace cc::ui
