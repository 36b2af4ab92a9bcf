#include "test_orchard_workflow.h"

#include <QAction>
#include <QFileInfo>
#include <QTest>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/project_tables.h"
#include "cropcloud/geo.h"
#include "cropcloud/trees.h"
#include "actions/ToolActions.h"
#include "actions/ViewActions.h"
#include "panels/ResultTableModel.h"
#include "panels/TreesPanel.h"
#include "ui_fixture.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace cc::test {
namespace {
// Trees-table columns (TreesPanel): furrow, tree, x, y, radius, canopy height, crown diameter, crown diameter from
// the points, tree-to-tree.
enum Col { Furrow, Tree, X, Y, Radius, Height, Diameter, DiameterPoints, TreeToTree };
}  // namespace

OrchardWorkflowTest::OrchardWorkflowTest() = default;
OrchardWorkflowTest::~OrchardWorkflowTest() = default;

void OrchardWorkflowTest::initTestCase() {
  QVERIFY(!orchardFile().scene.trees.empty());
  w_ = makeWindow();
  QVERIFY(w_);
}

void OrchardWorkflowTest::opensOrchardMap() {
  QVERIFY2(openMapAndWait(*w_, orchardFile().lasPath), qPrintable(w_->errors.join("\n")));
  QCOMPARE(w_->window->model()->map()->size(), orchardFile().scene.map.size());
  QVERIFY(w_->errors.isEmpty());
  QVERIFY(w_->window->windowTitle().contains("orchard.las"));
}

void OrchardWorkflowTest::zrefByThreeGroundClicks() {
  ui::MainWindow& w = *w_->window;
  w.viewActions()->topView()->setChecked(true);
  w.tools()->zref()->trigger();
  renderNow(w);
  const auto& trees = orchardFile().scene.trees;
  // Between the furrows and between trees, and south of the first furrow: bare ground, not on one line.
  const Eigen::Vector2d between(2.5, 4.0);
  const std::vector<Eigen::Vector2d> clicks = {trees[0].centre + between, trees[3].centre + between,
                                               trees[1].centre + Eigen::Vector2d(2.5, -3.0)};
  for (const auto& c : clicks) {
    pressAt(w, localOf(w, c));
    releaseAt(w, localOf(w, c));
  }
  const ZRef& z = w.model()->project().zref;
  QCOMPARE(z.mode, ZRef::Mode::Points);
  QCOMPARE(z.points.size(), size_t(3));
  for (size_t k = 0; k < clicks.size(); ++k) {
    // Picks land where clicked (to a pixel or two) and on the generated flat ground (noise sd 3 cm).
    QVERIFY((z.points[k].head<2>() - clicks[k]).norm() < 0.15);
    QVERIFY(std::abs(z.points[k].z() - orchardFile().scene.groundZ) < 0.04);
  }
  QVERIFY(w.model()->ground());
  const Map& m = *w.model()->map();
  QVERIFY(std::abs(w.model()->ground()->groundZAt(10, 10) + m.offset.z() - orchardFile().scene.groundZ) < 0.04);
}

void OrchardWorkflowTest::treesByClickAndDragWithSpaceBetweenFurrows() {
  ui::MainWindow& w = *w_->window;
  w.tools()->trees()->trigger();
  QVERIFY(w.view()->topView());
  renderNow(w);
  int furrow = 1;
  for (const TreeTruth& t : orchardFile().scene.trees) {
    if (t.furrow != furrow) {
      QTest::keyClick(w.view(), Qt::Key_Space);
      furrow = t.furrow;
      QCOMPARE(w.model()->project().activeFurrow, furrow);
    }
    const Eigen::Vector3d c = localOf(w, t.centre);
    const double r = t.crownDiameterM / 2;
    pressAt(w, c);
    moveTo(w, c + Eigen::Vector3d(0.5 * r, 0.3 * r, 0));
    moveTo(w, c + Eigen::Vector3d(r, 0, 0));
    releaseAt(w, c + Eigen::Vector3d(r, 0, 0));
  }
  QCOMPARE(w.model()->project().trees.size(), orchardFile().scene.trees.size());
  QCOMPARE(w.model()->project().trees.back().furrow, orchardFile().scene.trees.back().furrow);
}

void OrchardWorkflowTest::treesTableMatchesTruth() {
  ui::MainWindow& w = *w_->window;
  const ui::ResultTableModel* table = w.treesPanel()->treesTable();
  const auto& truth = orchardFile().scene.trees;
  QCOMPARE(table->rowCount(), int(truth.size()));
  double se = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    const int r = static_cast<int>(k);
    QCOMPARE(int(table->value(r, Furrow)), truth[k].furrow);
    QCOMPARE(int(table->value(r, Tree)), truth[k].tree);
    // Clicked centres and dragged radii are as good as the screen pixel (about 3 cm here).
    QVERIFY(std::abs(table->value(r, X) - truth[k].centre.x()) < 0.1);
    QVERIFY(std::abs(table->value(r, Y) - truth[k].centre.y()) < 0.1);
    QVERIFY(std::abs(table->value(r, Diameter) - truth[k].crownDiameterM) < 0.15);
    const double dh = table->value(r, Height) - truth[k].heightM;
    se += dh * dh;
    if (truth[k].tree > 1) {
      const double d = (truth[k].centre - truth[k - 1].centre).norm();
      QVERIFY(std::abs(table->value(r, TreeToTree) - d) < 0.15);
    } else {
      QVERIFY(std::isnan(table->value(r, TreeToTree)));
    }
  }
  // Issue 3's bar for the orchard: canopy height RMSE under 10 cm against the generator's tree heights.
  const double rmse = std::sqrt(se / truth.size());
  qInfo("canopy height RMSE %.3f m over %zu trees", rmse, truth.size());
  QVERIFY(rmse < 0.10);
  const ui::ResultTableModel* furrows = w.treesPanel()->furrowsTable();
  QCOMPARE(furrows->rowCount(), 2);
  // Furrows are 8 m apart in the generator (OrchardParams::furrowSpacingM), jittered tree positions aside.
  QVERIFY(std::abs(furrows->value(0, 5) - OrchardParams{}.furrowSpacingM) < 0.3);
  QVERIFY(std::isnan(furrows->value(1, 5)));
  QVERIFY(!w.model()->treeMetrics().canopyPointIds.empty());
  QVERIFY(w.isWindowModified());
}

// The GUI's table is core's projectTrees on the whole map (what `cropcloud-cli run` computes), number for number.
void OrchardWorkflowTest::treesTableIsCoreMeasureOrchard() {
  ui::MainWindow& w = *w_->window;
  const Map& m = *w.model()->map();
  const Project& p = w.model()->project();
  // On an index of the whole map; the GUI indexes only the points near the trees.
  const OrchardResult core = projectTrees(p, m, XYGridIndex(m), *w.model()->ground()).result;
  const ui::TreeMetrics& gui = w.model()->treeMetrics();
  QCOMPARE(gui.trees.size(), core.trees.size());
  for (const ui::TreeRow& g : gui.trees) {
    const TreeResult* c = nullptr;
    for (const TreeResult& r : core.trees)
      if (r.furrow == g.furrow && r.tree == g.tree) c = &r;
    QVERIFY(c);
    QCOMPARE(g.centre, c->centre);
    QCOMPARE(g.canopyHeightM, c->canopyHeightM);
    QCOMPARE(g.crownDiameterM, c->crownDiameterM);
    QCOMPARE(g.canopyPoints, c->canopyPoints);
    QVERIFY(g.treeToTreeM == c->treeToTreeM || (std::isnan(g.treeToTreeM) && std::isnan(c->treeToTreeM)));
  }
  QCOMPARE(gui.furrows.size(), core.furrows.size());
  for (size_t k = 0; k < core.furrows.size(); ++k) {
    QCOMPARE(gui.furrows[k].meanCanopyHeightM, core.furrows[k].meanCanopyHeightM);
    const double a = gui.furrows[k].furrowToNextM, b = core.furrows[k].furrowToNextM;
    QVERIFY(a == b || (std::isnan(a) && std::isnan(b)));
  }
}

void OrchardWorkflowTest::undoRedoRestoresTheTable() {
  ui::MainWindow& w = *w_->window;
  const ui::ResultTableModel* table = w.treesPanel()->treesTable();
  const int n = table->rowCount();
  const double lastHeight = table->value(n - 1, Height);
  // Shortcuts only reach an active window.
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(table->rowCount(), n - 1);
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(table->rowCount(), n);
  QCOMPARE(table->value(n - 1, Height), lastHeight);
}

void OrchardWorkflowTest::dragMovesATreeAsOneUndoStep() {
  ui::MainWindow& w = *w_->window;
  const TreeMark before = w.model()->project().trees.at(0);
  const int steps = w.model()->undoStack()->count();
  const Eigen::Vector3d c = localOf(w, before.centre);
  pressAt(w, c);
  for (int k = 1; k <= 5; ++k) moveTo(w, c + Eigen::Vector3d(0.2 * k, 0, 0));
  releaseAt(w, c + Eigen::Vector3d(1.0, 0, 0));
  const TreeMark after = w.model()->project().trees.at(0);
  QVERIFY(std::abs(after.centre.x() - before.centre.x() - 1.0) < 0.1);
  QCOMPARE(after.radiusM, before.radiusM);
  QCOMPARE(w.model()->undoStack()->count(), steps + 1);
  w.model()->undoStack()->undo();
  QCOMPARE(w.model()->project().trees.at(0).centre, before.centre);
}

void OrchardWorkflowTest::screenshotIsWritten() {
  ui::MainWindow& w = *w_->window;
  w.scene()->flush();
  const QString path = scratchPath("orchard_trees.png");
  QFile::remove(path);
  QVERIFY(w.view()->saveScreenshot(path));
  QVERIFY(QFileInfo(path).size() > 10000);
}

void OrchardWorkflowTest::cleanupTestCase() {
  w_->answer = ui::Dialogs::Answer::No;
  w_.reset();
}

}  // namespace cc::test
