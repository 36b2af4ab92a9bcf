// bench_ui [POINTS...]: open-to-first-frame time and frame times (full detail / level of detail) of the real
// MainWindow on generated orchard maps (default 2 M and 20 M points). Run under xvfb-run; prints figures only.
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vtkRenderWindow.h>

#include "DocumentController.h"
#include "MainWindow.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"
#include "view/CloudView.h"

namespace {

double frameMs(cc::ui::MainWindow& w, int frames) {
  QElapsedTimer t;
  t.start();
  for (int i = 0; i < frames; ++i) w.view()->renderWindow()->Render();
  return static_cast<double>(t.nsecsElapsed()) / 1e6 / frames;
}

void run(size_t points) {
  const std::string path = (std::filesystem::temp_directory_path() / ("cc_bench_ui_" + std::to_string(points) + ".las")).string();
  if (!std::filesystem::exists(path)) {
    cc::OrchardParams p;
    p.common.points = points;
    p.furrows = 6;
    p.treesPerFurrow = 20;
    cc::writeMap(cc::makeOrchard(p).map, path);
  }
  cc::ui::MainWindow w;
  w.resize(1400, 900);
  w.show();
  QApplication::processEvents();
  QElapsedTimer open;
  open.start();
  bool done = false, ok = false;
  w.documents()->openMap(QString::fromStdString(path), [&](bool r) { done = true, ok = r; });
  while (!done) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  if (!ok) return (void)std::printf("%zu points: could not open\n", points);
  w.view()->renderWindow()->Render();
  const double firstFrameS = open.nsecsElapsed() / 1e9;
  const double full = frameMs(w, 5);
  w.view()->points().setInteracting(true);
  const double lod = frameMs(w, 5);
  w.view()->points().setInteracting(false);
  std::printf("%10zu points: open to first frame %.2f s, frame full detail %.1f ms, frame while moving (LOD) %.1f ms\n",
              points, firstFrameS, full, lod);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  std::vector<size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::stoull(argv[i]));
  if (sizes.empty()) sizes = {2000000, 20000000};
  for (size_t n : sizes) run(n);
  return 0;
}
