#include "test_viewer_detail.h"

#include <QImage>
#include <QTest>
#include <algorithm>
#include <array>
#include <memory>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "ui_fixture.h"
#include "view/CloudView.h"
#include "view/Colouring.h"
#include "view/PickIndex.h"

namespace cc::test {
namespace {

// The orchard (200,000 points) with a 20,000 point level of detail, so the layer culls as it does for 20 M points.
struct DetailView {
  std::shared_ptr<Map> map = std::make_shared<Map>(orchardFile().scene.map);
  std::unique_ptr<ui::CloudView> view = std::make_unique<ui::CloudView>();

  bool show() {
    view->resize(900, 640);
    view->show();
    if (!QTest::qWaitForWindowExposed(view.get())) return false;
    view->setMapData(map, ui::buildPointGeometry(*map, 20000), std::make_shared<ui::PickIndex>(*map));
    view->setColouring(ui::colourMap(*map, ui::ColourBy::Elevation, nullptr, nullptr));
    return view->points().hasLod();
  }
  QImage frame() {
    view->renderWindow()->Render();
    return view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  }
  QImage everyPoint() {
    view->points().setOcclusionCulling(false);
    QImage img = frame();
    view->points().setOcclusionCulling(true);
    return img;
  }
  QImage fullDetail() {
    view->points().prepareFullDetailNow(view->renderer());
    return frame();
  }
};

// Pixels whose colour differs by more than a rounding step.
int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int d = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                              std::abs(qBlue(p) - qBlue(q))});
      n += d > 2;
    }
  return n;
}

void compareViews(DetailView& d) {
  for (bool top : {false, true}) {
    d.view->setTopView(top);
    const QImage every = d.everyPoint();
    const QImage front = d.fullDetail();
    QVERIFY(d.view->points().fullDetailShown());
    const size_t drawn = d.view->points().fullDetailDrawnCount();
    // Culling must actually leave most points out, or this test says nothing.
    QVERIFY2(drawn > 1000 && drawn < d.view->points().drawnCount() / 2, qPrintable(QString::number(drawn)));
    const int bad = differingPixels(every, front);
    qInfo("%s view: %zu of %zu points drawn, %d of %d pixels differ from drawing every point", top ? "top" : "3D",
          drawn, d.view->points().drawnCount(), bad, every.width() * every.height());
    // A point exactly on a pixel's edge may be painted one pixel over by the GPU; allow a handful in 576,000.
    QVERIFY2(bad <= 20, qPrintable(QString("%1 pixels differ (top view %2)").arg(bad).arg(top)));
  }
}

}  // namespace

void ViewerDetailTest::frontPointsLookLikeEveryPoint() {
  DetailView d;
  QVERIFY(d.show());
  compareViews(d);
  // Zoomed in close, where points are larger than the gaps between them.
  d.view->setTopView(false);
  d.view->renderer()->GetActiveCamera()->Zoom(4);
  d.view->setPointSize(4);
  compareViews(d);
}

void ViewerDetailTest::frontPointsLookLikeEveryPointWithHiddenPoints() {
  DetailView d;
  QVERIFY(d.show());
  // Hide the lower half of the points, as "hide below z-ref" does: the hidden ones must not occlude anything.
  const Bounds b = localBounds(*d.map);
  const double mid = (b.min.z() + b.max.z()) / 2;
  std::vector<uint8_t> mask(d.map->size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = d.map->points[i].z() >= mid;
  d.view->points().setVisibleMask(mask);
  compareViews(d);
}

void ViewerDetailTest::movingDrawsDecimatedThenFullDetailReturns() {
  DetailView d;
  QVERIFY(d.show());
  ui::PointLayer& layer = d.view->points();
  d.frame();
  // Right after opening: the level of detail, with full detail worked out in the background and drawn unasked.
  QTRY_VERIFY_WITH_TIMEOUT(layer.fullDetailShown(), 20000);
  layer.setInteracting(true);
  d.frame();
  QVERIFY(!layer.fullDetailShown());
  QVERIFY(layer.drawnIds().size() > 15000 && layer.drawnIds().size() < 25000);
  d.view->renderer()->GetActiveCamera()->Azimuth(20);
  d.frame();
  layer.setInteracting(false);
  d.frame();
  QVERIFY(!layer.fullDetailShown());  // the old camera's front-most points are no use for the new one
  QTRY_VERIFY_WITH_TIMEOUT(layer.fullDetailShown(), 20000);
  // Picking over a drawn point finds a point, and one of those drawn (the front-most ones).
  const auto& ids = layer.drawnIds();
  const uint32_t target = ids[ids.size() / 2];
  const ui::ViewEvent ev = d.view->pickAt(d.view->worldToWidget(d.map->points[target].cast<double>()));
  QVERIFY(ev.onPoint);
  QVERIFY(std::binary_search(ids.begin(), ids.end(), static_cast<uint32_t>(ev.pointIndex)));
}

void ViewerDetailTest::categoryColoursFollowTheLabels() {
  const Map& map = orchardFile().scene.map;
  const ui::Colouring cls = ui::colourMap(map, ui::ColourBy::Classification, nullptr, nullptr);
  QCOMPARE(static_cast<size_t>(cls.rgb->GetNumberOfTuples()), map.size());
  const unsigned char* c = cls.rgb->GetPointer(0);
  for (size_t i = 0; i < map.size(); ++i) {
    // The ASPRS palette: ground brown, unclassified light grey.
    const std::array<int, 3> want = map.classification[i] == 2 ? std::array<int, 3>{166, 118, 60}
                                                               : std::array<int, 3>{200, 200, 200};
    QVERIFY(map.classification[i] == 1 || map.classification[i] == 2);
    QCOMPARE((std::array<int, 3>{c[3 * i], c[3 * i + 1], c[3 * i + 2]}), want);
  }
  // Plot-style labels: -1 (outside every plot) grey, the same colour within a label, different ones between labels.
  std::vector<int> labels(map.size());
  for (size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<int>(i % 7) - 1;
  const ui::Colouring plots = ui::colourMap(map, ui::ColourBy::Plot, nullptr, &labels);
  const unsigned char* p = plots.rgb->GetPointer(0);
  auto at = [p](size_t i) { return std::array<int, 3>{p[3 * i], p[3 * i + 1], p[3 * i + 2]}; };
  QCOMPARE(at(0), (std::array<int, 3>{90, 90, 90}));
  for (size_t i = 7; i < 7000; ++i) QCOMPARE(at(i), at(i % 7));
  for (size_t a = 0; a < 7; ++a)
    for (size_t b = a + 1; b < 7; ++b) QVERIFY(at(a) != at(b));
  QVERIFY(plots.lut != nullptr);  // 7 categories: a legend
  // 112 plots: no legend (its swatches and labels would overlap), the colours stay.
  for (size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<int>(i % 113) - 1;
  const ui::Colouring many = ui::colourMap(map, ui::ColourBy::Plot, nullptr, &labels);
  QVERIFY(many.lut == nullptr);
  QCOMPARE(static_cast<size_t>(many.rgb->GetNumberOfTuples()), map.size());
}

}  // namespace cc::test
