#include "view/ScaleBar.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace cc::ui {

ScaleBar::ScaleBar()
    : bar_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor2D>::New()),
      text_(vtkSmartPointer<vtkTextActor>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(bar_);
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(0.95, 0.95, 0.95);
  actor_->GetProperty()->SetLineWidth(3);
  text_->GetTextProperty()->SetFontSize(14);
  text_->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
  text_->GetTextProperty()->ShadowOn();
  text_->GetTextProperty()->SetJustificationToCentered();
}

void ScaleBar::attach(vtkRenderer* r) {
  r->AddActor2D(actor_);
  r->AddActor2D(text_);
}

void ScaleBar::update(double mpp, int width, int height) {
  if (!(mpp > 0) || width <= 0 || height <= 0) return;
  const double target = width / 6.0 * mpp;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  const double f = target / decade;
  const double length = (f >= 5 ? 5 : f >= 2 ? 2 : 1) * decade;
  const double px = length / mpp;
  const double x0 = width / 2.0 - px / 2, y0 = 22;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  const double tick = 7;
  pts->InsertNextPoint(x0, y0 + tick, 0);
  pts->InsertNextPoint(x0, y0, 0);
  pts->InsertNextPoint(x0 + px, y0, 0);
  pts->InsertNextPoint(x0 + px, y0 + tick, 0);
  auto line = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[4] = {0, 1, 2, 3};
  line->InsertNextCell(4, ids);
  bar_->SetPoints(pts);
  bar_->SetLines(line);
  char label[48];
  // %.12g: a map with coordinates of 1e9 (random test files) gave "1e+06 km".
  if (unit_ != "m") std::snprintf(label, sizeof label, "%.12g %s", length, unit_.c_str());
  else if (length >= 1000) std::snprintf(label, sizeof label, "%.12g km", length / 1000);
  else if (length >= 1) std::snprintf(label, sizeof label, "%.12g m", length);
  else if (length >= 0.01) std::snprintf(label, sizeof label, "%.12g cm", length * 100);
  else std::snprintf(label, sizeof label, "%.12g mm", length * 1000);
  label_ = label;
  text_->SetInput(label);
  text_->SetPosition(width / 2.0, y0 + 6);
}

}  // namespace cc::ui
