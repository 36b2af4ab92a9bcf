// bench_ui [--stages] [--shots=DIR] [POINTS...]: open-to-first-frame time and frame times (full detail / level of detail) of the real
// MainWindow on generated orchard maps (default 2 M and 20 M points), then the same stages called one by one so a
// slow figure can be traced to its stage. Run under xvfb-run; prints figures only, never asserts.
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "DocumentController.h"
#include "MainWindow.h"
#include "ProjectModel.h"
#include "cropcloud/io.h"
#include "cropcloud/progress.h"
#include "cropcloud/synth.h"
#include "view/CloudView.h"
#include "view/Colouring.h"
#include "view/OcclusionCull.h"
#include "view/PickIndex.h"
#include "view/ScenePresenter.h"

namespace {

double sinceMs(const QElapsedTimer& t) { return static_cast<double>(t.nsecsElapsed()) / 1e6; }

// Process CPU time (all threads, software OpenGL's included): on a loaded machine it tells stages apart better
// than the wall clock does.
double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double frameMs(cc::ui::MainWindow& w, int frames, double* cpu = nullptr) {
  QElapsedTimer t;
  t.start();
  const double c0 = cpuMs();
  for (int i = 0; i < frames; ++i) w.view()->renderWindow()->Render();
  if (cpu) *cpu = (cpuMs() - c0) / frames;
  return sinceMs(t) / frames;
}

// Lets the background work finish and the view draw full detail; the time it took.
double untilFullDetail(cc::ui::MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while (!w.view()->points().fullDetailShown() && t.elapsed() < 120000)
    QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
  return sinceMs(t);
}

std::string mapFor(size_t points) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("cc_bench_ui_" + std::to_string(points) + ".las")).string();
  if (!std::filesystem::exists(path)) {
    cc::OrchardParams p;
    p.common.points = points;
    p.furrows = 6;
    p.treesPerFurrow = 20;
    cc::writeMap(cc::makeOrchard(p).map, path);
  }
  return path;
}

// --shots=DIR: the level-of-detail and full-detail frames are also saved there as PNGs, to look at.
std::string shotsDir;

void saveShot(cc::ui::MainWindow& w, size_t points, const char* what) {
  if (shotsDir.empty()) return;
  const QString file = QString::fromStdString(shotsDir + "/bench_ui_" + std::to_string(points) + "_" + what + ".png");
  w.view()->grabFramebuffer().save(file, "PNG");
}

void runGui(size_t points, const std::string& path) {
  cc::ui::MainWindow w;
  w.resize(1400, 900);
  w.show();
  QApplication::processEvents();
  QElapsedTimer open;
  open.start();
  const double openCpu = cpuMs();
  bool done = false, ok = false;
  double loadedMs = 0, loadedCpu = 0;
  w.documents()->openMap(QString::fromStdString(path), [&](bool r) {
    done = true, ok = r;
    loadedMs = sinceMs(open);
    loadedCpu = cpuMs() - openCpu;
  });
  while (!done) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  if (!ok) return (void)std::printf("%zu points: could not open\n", points);
  w.view()->renderWindow()->Render();
  const double firstFrameS = open.nsecsElapsed() / 1e9, firstFrameCpu = cpuMs() - openCpu;
  cc::ui::PointLayer& layer = w.view()->points();
  const bool lodFirst = !layer.fullDetailShown();
  const double waitMs = untilFullDetail(w);
  const double openFullS = open.nsecsElapsed() / 1e9;
  double fullCpu = 0, lodCpu = 0, emptyCpu = 0;
  const double full = frameMs(w, 3, &fullCpu);
  saveShot(w, points, "full");
  layer.setVisible(false);
  const double empty = frameMs(w, 3, &emptyCpu);
  layer.setVisible(true);
  layer.setInteracting(true);
  const double lod = frameMs(w, 5, &lodCpu);
  saveShot(w, points, "lod");
  const size_t lodDrawn = layer.drawnIds().size();
  layer.setInteracting(false);
  // A camera that moved and stopped: the level of detail at once, full detail when the background work is done.
  vtkCamera* cam = w.view()->renderer()->GetActiveCamera();
  cam->Azimuth(12);
  cam->Elevation(5);
  w.view()->renderer()->ResetCameraClippingRange();
  QElapsedTimer stop;
  stop.start();
  w.view()->renderWindow()->Render();
  untilFullDetail(w);
  const double stopMs = sinceMs(stop);
  const size_t fullDrawn = layer.fullDetailDrawnCount();
  std::printf("%10zu points: open to first frame %.2f s (cpu %.2f s; %s; map loaded and handed to the view at %.2f s, "
              "cpu %.2f s), full detail on screen at %.2f s (+%.0f ms)\n",
              points, firstFrameS, firstFrameCpu / 1e3, lodFirst ? "level of detail" : "full detail", loadedMs / 1e3,
              loadedCpu / 1e3, openFullS, waitMs);
  std::printf("%10s frame full detail %.1f ms (cpu %.0f; %zu front-most points drawn), frame while moving "
              "(LOD, %zu points) %.1f ms (cpu %.0f), camera stop to full detail %.0f ms; frame without points %.1f ms "
              "(cpu %.0f)\n",
              "", full, fullCpu, fullDrawn, lodDrawn, lod, lodCpu, stopMs, empty, emptyCpu);
  std::fflush(stdout);
  // Reference: every visible point drawn at rest, as before occlusion culling.
  QElapsedTimer upload;
  upload.start();
  layer.setOcclusionCulling(false);
  w.view()->renderWindow()->Render();
  const double uploadMs = sinceMs(upload);
  double everyCpu = 0;
  const double every = frameMs(w, 1, &everyCpu);
  std::printf("%10s reference, every point drawn: first frame (with upload) %.0f ms, frame %.0f ms (cpu %.0f)\n", "",
              uploadMs, every, everyCpu);
  std::fflush(stdout);
}

// The open path's stages called one by one, as loadMapForView and the view call them.
void runStages(const std::string& path, size_t lodPoints) {
  cc::Progress& progress = cc::noProgress();
  QElapsedTimer t;
  double c0 = cpuMs();
  t.start();
  auto lap = [&](double& wall, double& cpu) {
    wall = sinceMs(t), cpu = cpuMs() - c0;
    t.restart(), c0 = cpuMs();
  };
  double readMs, readCpu, indexMs, indexCpu, geometryMs, geometryCpu, colourMs, colourCpu, cullMs, cullCpu;
  const cc::Map map = cc::readMap(path, progress);
  lap(readMs, readCpu);
  const cc::ui::PickIndex index(map);
  lap(indexMs, indexCpu);
  const cc::ui::PointGeometry g = cc::ui::buildPointGeometry(map, lodPoints);
  lap(geometryMs, geometryCpu);
  const cc::ui::Colouring c = cc::ui::colourMap(map, cc::ui::ColourBy::Elevation, nullptr, nullptr);
  lap(colourMs, colourCpu);
  // The front-most points for the oblique start view of a 1400 x 900 window.
  cc::ui::CullView view;
  {
    auto ren = vtkSmartPointer<vtkRenderer>::New();
    const cc::Bounds b = cc::localBounds(map);
    vtkCamera* cam = ren->GetActiveCamera();
    const Eigen::Vector3d mid = (b.min + b.max) / 2;
    const double span = std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
    cam->SetFocalPoint(mid.data());
    cam->SetPosition(mid.x(), mid.y() - 1.1 * span, mid.z() + 0.8 * span);
    cam->SetViewUp(0, 0, 1);
    const double bounds[6] = {b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z()};
    ren->ResetCamera(bounds);
    cam->Zoom(1.5);
    ren->ResetCameraClippingRange(bounds);
    view.widthPx = 1400;
    view.heightPx = 780;
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(double(view.widthPx) / view.heightPx, -1, 1);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) view.worldToClip(i, j) = m->GetElement(i, j);
    vtkMatrix4x4* vt = cam->GetViewTransformMatrix();
    for (int j = 0; j < 4; ++j) view.eyeDepth[j] = -vt->GetElement(2, j);
    view.nearM = cam->GetClippingRange()[0];
    view.farM = cam->GetClippingRange()[1];
  }
  t.restart(), c0 = cpuMs();
  const auto* xyz = vtkFloatArray::FastDownCast(g.points->GetData())->GetPointer(0);
  const std::vector<uint32_t> front = cc::ui::frontPoints(xyz, map.size(), {}, view);
  lap(cullMs, cullCpu);
  std::printf("%10s stages (wall / cpu ms): read %.0f / %.0f, pick index %.0f / %.0f, VTK points + LOD subset "
              "%.0f / %.0f, elevation colours %.0f / %.0f, front-most points %.0f / %.0f (%zu of %zu)\n",
              "", readMs, readCpu, indexMs, indexCpu, geometryMs, geometryCpu, colourMs, colourCpu, cullMs, cullCpu,
              front.size(), map.size());
  std::fflush(stdout);
  (void)c;
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  std::vector<size_t> sizes;
  bool stagesOnly = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--stages")
      stagesOnly = true;
    else if (a.rfind("--shots=", 0) == 0)
      shotsDir = a.substr(8);
    else
      sizes.push_back(std::stoull(argv[i]));
  }
  if (sizes.empty()) sizes = {2000000, 20000000};
  for (size_t n : sizes) {
    const std::string path = mapFor(n);
    if (!stagesOnly) runGui(n, path);
    if (stagesOnly) std::printf("%10zu points:\n", n);
    runStages(path, 400000);
  }
  return 0;
}
