#include "test_real_data.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QTest>
#include <QUndoStack>

#include "ProjectModel.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/plot_grid.h"
#include "test_paths.h"
#include "ui_fixture.h"
#include "panels/ZRefPanel.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace cc::test {
namespace {
QString real(const QString& sub) { return QString(CC_SHARED_DIR) + "/data/real/" + sub; }
#define CC_REQUIRE_REAL(path)                                                                  \
  if (!QFileInfo::exists(path)) QSKIP(qPrintable("../shared/data/real is not here (" + (path) + "); skipping"))

const QString kChablais = "chablais3-forest-inventory/las_chablais3.laz";
const QString kMaize = "maize-field-tls/pointcnn_test.txt";

// Every corner of the map's box projects into the view, and the box spans at least a third of its width or
// height: the map is framed, not a dot beside something else.
QString framed(ui::MainWindow& w) {
  const Bounds b = localBounds(*w.model()->map());
  int x0 = 1 << 30, x1 = -(1 << 30), y0 = 1 << 30, y1 = -(1 << 30);
  for (int c = 0; c < 8; ++c) {
    const QPoint p = w.view()->worldToWidget({c & 1 ? b.max.x() : b.min.x(), c & 2 ? b.max.y() : b.min.y(),
                                              c & 4 ? b.max.z() : b.min.z()});
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  const QSize s = w.view()->size();
  if (x0 < 0 || y0 < 0 || x1 > s.width() || y1 > s.height())
    return QString("the map's box (%1..%2, %3..%4) leaves the %5 x %6 view")
        .arg(x0).arg(x1).arg(y0).arg(y1).arg(s.width()).arg(s.height());
  if (x1 - x0 < s.width() / 3 && y1 - y0 < s.height() / 3)
    return QString("the map covers only %1 x %2 px of the %3 x %4 view")
        .arg(x1 - x0).arg(y1 - y0).arg(s.width()).arg(s.height());
  return {};
}
}  // namespace

void RealDataTest::anotherMapStartsANewProject() {
  CC_REQUIRE_REAL(real(kChablais));
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, real(kChablais)));
  ui::ProjectModel* model = w->window->model();
  // A grid and a z-ref on the forest, in its Lambert-93 coordinates (x ~ 974,000, y ~ 6,581,000).
  PlotGrid grid;
  grid.origin = model->map()->offset.head<2>() + Eigen::Vector2d(10, 10);
  grid.rows = 2, grid.cols = 3;
  grid.plotLengthM = 8, grid.plotWidthM = 5, grid.rowPitchM = 10, grid.colPitchM = 7;
  model->undoStack()->push(new ui::SetPlotGridCommand(model, plotGridToJson(grid), {}, "grid"));
  model->undoStack()->push(new ui::SetZRefCommand(model, ZRef{ZRef::Mode::Level, 1350, {}, {}}, std::nullopt, "level"));
  QVERIFY(model->plotGrid().has_value());
  // The user answers "don't save" and opens the maize scan (a local frame near 0).
  QVERIFY(openMapAndWait(*w, real(kMaize)));
  QVERIFY2(!model->plotGrid().has_value(), "the forest's plot grid stayed on the maize scan");
  QCOMPARE(int(model->project().zref.mode), int(ZRef::Mode::None));
  QVERIFY(!model->ground());
  QCOMPARE(model->undoStack()->count(), 0);
  QVERIFY(model->path().isEmpty());
  QCOMPARE(model->project().mapPaths.size(), size_t(1));
  QCOMPARE(QFileInfo(QString::fromStdString(model->project().mapPaths[0])).fileName(), QString("pointcnn_test.txt"));
  for (bool top : {false, true}) {
    w->window->view()->setTopView(top);
    renderNow(*w->window);
    const QString problem = framed(*w->window);
    QVERIFY2(problem.isEmpty(), qPrintable((top ? "top view: " : "3D view: ") + problem));
  }
  // Reopening the same map keeps the edits (a reload, not another map).
  model->undoStack()->push(new ui::SetZRefCommand(model, ZRef{ZRef::Mode::Level, 0.1, {}, {}}, std::nullopt, "level"));
  QVERIFY(openMapAndWait(*w, real(kMaize)));
  QCOMPARE(int(model->project().zref.mode), int(ZRef::Mode::Level));
}

void RealDataTest::feetMapsAreLabelledInFeet() {
  // Units as the providers' READMEs give them: autzen in international feet, 4_6_crop in US survey feet.
  const struct {
    QString file, unit;
  } cases[] = {{"autzen-als/autzen_trim.las", "ft"}, {"pdal-4_6-crop/4_6_crop.las", "US ft"}, {kChablais, "m"}};
  CC_REQUIRE_REAL(real(cases[0].file));
  auto w = makeWindow();
  for (const auto& c : cases) {
    QVERIFY(openMapAndWait(*w, real(c.file)));
    renderNow(*w->window);
    const QString title = w->window->scene()->legendTitle();
    QVERIFY2(title.contains("(" + c.unit + ")"), qPrintable(c.file + ": legend " + title));
    const QString bar = QString::fromStdString(w->window->view()->scaleBarLabel());
    const QString barUnit = bar.section(' ', 1);
    QVERIFY2(c.unit == "m" ? (barUnit == "m" || barUnit == "cm" || barUnit == "km") : barUnit == c.unit,
             qPrintable(c.file + ": scale bar " + bar));
    const auto boxes = w->window->zrefPanel()->findChildren<QDoubleSpinBox*>();
    QVERIFY(!boxes.isEmpty());
    for (const QDoubleSpinBox* b : boxes) QCOMPARE(b->suffix(), " " + c.unit);
  }
}

}  // namespace cc::test
