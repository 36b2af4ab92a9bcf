#include "view/CloudView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

namespace cc::ui {

CloudView::CloudView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  setRenderWindow(window);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.12, 0.13, 0.15);
  renderer_->SetBackground2(0.28, 0.30, 0.34);
  renderer_->GradientBackgroundOn();
  window->AddRenderer(renderer_);
}

void CloudView::showMap(const Map& map) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(map.size()));
  auto z = vtkSmartPointer<vtkFloatArray>::New();
  z->SetName("elevation");
  z->SetNumberOfValues(static_cast<vtkIdType>(map.size()));
  for (size_t i = 0; i < map.size(); ++i) {
    const auto& p = map.points[i];
    pts->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    z->SetValue(static_cast<vtkIdType>(i), p.z());
  }
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(map.size()); ++i) verts->InsertNextCell(1, &i);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(z);

  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetLookupTable(lut);
  const Bounds b = localBounds(map);
  if (b.valid) mapper->SetScalarRange(b.min.z(), b.max.z());
  if (cloudActor_) renderer_->RemoveActor(cloudActor_);
  cloudActor_ = vtkSmartPointer<vtkActor>::New();
  cloudActor_->SetMapper(mapper);
  cloudActor_->GetProperty()->SetPointSize(2);
  renderer_->AddActor(cloudActor_);
  resetView();
}

void CloudView::resetView() {
  renderer_->ResetCamera();
  renderWindow()->Render();
}

bool CloudView::saveScreenshot(const QString& path) {
  renderWindow()->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(renderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(path.toLocal8Bit().constData());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

}  // namespace cc::ui
