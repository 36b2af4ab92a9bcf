#include "test_soil_free.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QtTest>
#include <algorithm>

#include "ProjectModel.h"
#include "../core/ground_scenes.h"
#include "cropcloud/io.h"
#include "jobs/JobRunner.h"
#include "panels/ZRefPanel.h"
#include "ui_fixture.h"

namespace cc::test {

namespace {
QPushButton* button(QWidget* parent, const QString& text) {
  for (QPushButton* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}
}  // namespace

void SoilFreeTest::fittedGroundIsRefusedAndALevelMeasures() {
  const SegmentedPlant plant = segmentedMaizePlant(5);
  const QString path = scratchPath("segmented-plant.ply");
  writeMap(plant.map, path.toStdString());
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, path));
  ui::MainWindow& mw = *w->window;
  ui::ZRefPanel* panel = mw.zrefPanel();
  for (const char* method : {"auto", "ransac-plane"}) {
    auto* methods = panel->findChild<QComboBox*>();
    QVERIFY(methods);
    methods->setCurrentText(method);
    w->errors.clear();
    QTest::mouseClick(button(panel, "Fit ground"), Qt::LeftButton);
    QElapsedTimer t;
    t.start();
    while (w->errors.isEmpty() && t.elapsed() < 60000) QTest::qWait(30);
    while (mw.jobs()->busy() && t.elapsed() < 60000) QTest::qWait(30);
    QVERIFY2(w->errors.size() == 1, qPrintable(QString(method) + ": " + w->errors.join(" | ")));
    QVERIFY2(w->errors[0].contains("z-ref") && w->errors[0].contains("Z-ref panel"), qPrintable(w->errors[0]));
    QCOMPARE(int(mw.model()->project().zref.mode), int(ZRef::Mode::None));
    QVERIFY(mw.model()->heights().empty());
  }
  // The stem base is the soil: a level at 0 (original frame) gives the plant its height.
  QDoubleSpinBox* level = nullptr;
  for (QDoubleSpinBox* b : panel->findChildren<QDoubleSpinBox*>())
    if (b->decimals() == 3 && b->minimum() < -1e6) level = b;
  QVERIFY(level);
  level->setValue(0);
  QTest::mouseClick(button(panel, "Set level"), Qt::LeftButton);
  QCOMPARE(int(mw.model()->project().zref.mode), int(ZRef::Mode::Level));
  const std::vector<float>& h = mw.model()->heights();
  QVERIFY(!h.empty());
  const double top = *std::max_element(h.begin(), h.end());
  QVERIFY2(std::abs(top - plant.heightM) < 0.03 * plant.heightM,
           qPrintable(QString("highest point %1 m above the level, the plant is %2 m").arg(top).arg(plant.heightM)));
}

}  // namespace cc::test
