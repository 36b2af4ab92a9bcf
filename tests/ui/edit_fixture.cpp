#include "edit_fixture.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/io.h"
#include "jobs/JobRunner.h"
#include "panels/PlotsPanel.h"
#include "view/CloudView.h"

namespace cc::test {

const EditWheat& editWheat() {
  static const EditWheat f = [] {
    EditWheat w;
    w.params.rows = 4;
    w.params.cols = 5;
    w.params.common.seed = 5;
    w.params.common.points = 50000;
    w.scene = makeWheatPlots(w.params);
    for (const PlotTruth& t : w.scene.plots)
      if (t.id == "R01C01") w.grid.origin = t.corners[0];
    w.grid.angleRad = w.params.angleDeg * M_PI / 180;
    w.grid.plotLengthM = w.params.plotLengthM;
    w.grid.plotWidthM = w.params.plotWidthM;
    w.grid.colPitchM = w.params.plotLengthM + w.params.gapLengthM;
    w.grid.rowPitchM = w.params.plotWidthM + w.params.gapWidthM;
    w.grid.rows = w.params.rows;
    w.grid.cols = w.params.cols;
    w.grid.numbering = PlotNumbering::RowMajor;
    w.lasPath = scratchPath("wheat_edit.las");
    writeMap(w.scene.map, w.lasPath.toStdString());
    return w;
  }();
  return f;
}

bool waitForJobs(Window& w) {
  QElapsedTimer t;
  t.start();
  // Jobs can chain (a result queues the next one from a timer): idle means idle on two looks 60 ms apart.
  int idleLooks = 0;
  while (idleLooks < 2 && t.elapsed() < 60000 && w.errors.isEmpty()) {
    QTest::qWait(30);
    QApplication::processEvents();
    idleLooks = w.window->jobs()->busy() ? 0 : idleLooks + 1;
  }
  return !w.window->jobs()->busy() && w.errors.isEmpty();
}

bool openWithGrid(Window& w) {
  if (!openMapAndWait(w, editWheat().lasPath)) return false;
  w.window->plotsPanel()->commitGrid(editWheat().grid, "Lay grid");
  if (!waitForJobs(w)) return false;
  renderNow(*w.window);
  return w.window->model()->plotGrid().has_value() && w.window->model()->plotTable().plots.size() == 20;
}

Eigen::Vector2d plotCentre(const ui::MainWindow& w, const std::string& id) {
  for (const PlotCell& c : plotCells(*w.model()->plotGrid()))
    if (c.id == id) return c.centre;
  return Eigen::Vector2d::Constant(std::nan(""));
}

namespace {
void send(ui::MainWindow& w, QEvent::Type type, const Eigen::Vector3d& local, Qt::KeyboardModifiers mods) {
  ui::CloudView* v = w.view();
  const QPoint p = v->worldToWidget(local);
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent e(type, p, v->mapToGlobal(p), button, held, mods);
  QApplication::sendEvent(v, &e);
}
}  // namespace

void clickAt(ui::MainWindow& w, const Eigen::Vector3d& l, Qt::KeyboardModifiers mods) {
  send(w, QEvent::MouseButtonPress, l, mods);
  send(w, QEvent::MouseButtonRelease, l, mods);
}

void dragFromTo(ui::MainWindow& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b, Qt::KeyboardModifiers mods) {
  send(w, QEvent::MouseButtonPress, a, mods);
  for (int k = 1; k <= 5; ++k) send(w, QEvent::MouseMove, a + (b - a) * (k / 5.0), mods);
  send(w, QEvent::MouseButtonRelease, b, mods);
}

void doubleClickAt(ui::MainWindow& w, const Eigen::Vector3d& l) {
  send(w, QEvent::MouseButtonPress, l, Qt::NoModifier);
  send(w, QEvent::MouseButtonRelease, l, Qt::NoModifier);
  send(w, QEvent::MouseButtonDblClick, l, Qt::NoModifier);
  send(w, QEvent::MouseButtonRelease, l, Qt::NoModifier);
}

Eigen::Vector3d pickedAt(ui::MainWindow& w, const Eigen::Vector3d& local) {
  const ui::ViewEvent ev = w.view()->pickAt(w.view()->worldToWidget(local));
  return {ev.world.x(), ev.world.y(), local.z()};
}

}  // namespace cc::test
