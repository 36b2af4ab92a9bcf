#include "ui_fixture.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>
#include <vtkRenderWindow.h>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "jobs/JobRunner.h"
#include "panels/GrowthChartPanel.h"
#include "cropcloud/io.h"
#include "test_paths.h"
#include "view/CloudView.h"

namespace cc::test {

QString scratchPath(const QString& name) {
  const QString dir = QString(CC_BUILD_DIR) + "/test_scratch/ui";
  QDir().mkpath(dir);
  return dir + "/" + name;
}

const OrchardFile& orchardFile() {
  static const OrchardFile f = [] {
    OrchardFile o;
    OrchardParams p;
    p.common.seed = 7;
    o.scene = makeOrchard(p);
    o.lasPath = scratchPath("orchard.las");
    writeMap(o.scene.map, o.lasPath.toStdString());
    return o;
  }();
  return f;
}

std::unique_ptr<Window> makeWindow() {
  auto w = std::make_unique<Window>();
  w->window = std::make_unique<ui::MainWindow>();
  ui::Dialogs d;
  Window* raw = w.get();
  d.error = [raw](const QString& title, const QString& text) { raw->errors << title + ": " + text; };
  d.ask = [raw](const QString&, const QString&, bool) {
    ++raw->questions;
    return raw->answer;
  };
  d.choose = [raw](const QString&, const QString&, const QStringList&, int) {
    ++raw->unitQuestions;
    return raw->unitAnswer;
  };
  w->window->setDialogs(d);
  w->window->resize(1400, 900);
  w->window->show();
  if (!QTest::qWaitForWindowExposed(w->window.get())) return nullptr;
  return w;
}

namespace {
bool waitFor(const bool& flag) {
  QElapsedTimer t;
  t.start();
  while (!flag && t.elapsed() < 60000) QTest::qWait(20);
  return flag;
}
}  // namespace

bool openMapAndWait(Window& w, const QString& path) {
  bool finished = false, ok = false;
  w.window->documents()->openMap(path, [&](bool r) { finished = true, ok = r; });
  if (!waitFor(finished)) return false;
  if (ok) renderNow(*w.window);
  return ok;
}

bool openProjectAndWait(Window& w, const QString& path) {
  bool finished = false, ok = false;
  w.window->documents()->openProject(path, false, [&](bool r) { finished = true, ok = r; });
  return waitFor(finished) && ok;
}

Eigen::Vector3d localOf(const ui::MainWindow& w, const Eigen::Vector2d& original) {
  const Map& m = *w.model()->map();
  const Eigen::Vector2d l = original - m.offset.head<2>();
  return {l.x(), l.y(), localBounds(m).max.z()};
}

void renderNow(ui::MainWindow& w) {
  QApplication::processEvents();
  w.view()->renderWindow()->Render();
}

namespace {
void send(ui::MainWindow& w, QEvent::Type type, const Eigen::Vector3d& local) {
  ui::CloudView* v = w.view();
  const QPoint p = v->worldToWidget(local);
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent e(type, p, v->mapToGlobal(p), button, held, Qt::NoModifier);
  QApplication::sendEvent(v, &e);
}
}  // namespace

void pressAt(ui::MainWindow& w, const Eigen::Vector3d& l) { send(w, QEvent::MouseButtonPress, l); }
void moveTo(ui::MainWindow& w, const Eigen::Vector3d& l) { send(w, QEvent::MouseMove, l); }
void releaseAt(ui::MainWindow& w, const Eigen::Vector3d& l) { send(w, QEvent::MouseButtonRelease, l); }

bool computeGrowthAndWait(Window& w, ui::GrowthChartPanel* growth) {
  growth->compute();
  QElapsedTimer t;
  t.start();
  while ((w.window->jobs()->busy() || !growth->hasTable()) && t.elapsed() < 120000 && w.errors.isEmpty()) {
    if (!w.window->jobs()->busy() && !growth->hasTable()) growth->compute();
    QTest::qWait(50);
  }
  return growth->hasTable();
}

}  // namespace cc::test
