#include "test_annotate.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <map>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "actions/ToolActions.h"
#include "commands/ProjectCommands.h"
#include "edit_fixture.h"
#include "panels/AnnotationsPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultTableModel.h"
#include "panels/TableExport.h"
#include "panels/TreesPanel.h"
#include "test_paths.h"
#include "tools/AnnotateTool.h"
#include "view/CloudView.h"

namespace cc::test {
namespace {
int columnOf(const QAbstractItemModel* t, const QString& csvName) {
  for (int c = 0; c < t->columnCount(); ++c)
    if (t->headerData(c, Qt::Horizontal, Qt::UserRole).toString() == csvName) return c;
  return -1;
}
// Cell text of the plot table row with this plot id.
QString plotCell(const ui::ResultTableModel* t, const QString& id, const QString& csvName) {
  const int idCol = columnOf(t, "plot_id"), c = columnOf(t, csvName);
  for (int r = 0; r < t->rowCount(); ++r)
    if (t->text(r, idCol) == id) return t->text(r, c);
  return "<no row " + id + ">";
}
int proxyRowOf(const QAbstractItemModel* m, const QString& id) {
  const int idCol = columnOf(m, "plot_id");
  for (int r = 0; r < m->rowCount(); ++r)
    if (m->index(r, idCol).data(Qt::EditRole).toString() == id) return r;
  return -1;
}
// A CSV with quoted fields as rows of column name -> text.
std::vector<std::map<QString, QString>> readCsv(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  std::vector<QStringList> rows;
  for (const QString& line : QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts)) {
    QStringList cells{QString()};
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
      const QChar c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.last() += '"', ++i;
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells << QString();
      else cells.last() += c;
    }
    rows.push_back(cells);
  }
  std::vector<std::map<QString, QString>> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    std::map<QString, QString> m;
    for (int c = 0; c < rows[0].size() && c < rows[r].size(); ++c) m[rows[0][c]] = rows[r][c];
    out.push_back(m);
  }
  return out;
}
Eigen::Vector3d localOfPlot(ui::MainWindow& w, const std::string& id, double scale, int corner) {
  const Eigen::Vector2d off = w.model()->map()->offset.head<2>();
  for (const PlotCell& c : plotCells(*w.model()->plotGrid()))
    if (c.id == id) {
      const Eigen::Vector2d p = corner < 0 ? c.centre : c.centre + scale * (c.corners[corner] - c.centre);
      return localOf(w, p);
    }
  (void)off;
  return Eigen::Vector3d::Zero();
}
void setLabel(ui::MainWindow& w, const QString& label) {
  QLineEdit* e = w.annotationsPanel()->labelEdit()->lineEdit();
  e->setFocus();
  e->selectAll();
  QTest::keyClicks(e, label);
  QTest::keyClick(e, Qt::Key_Return);
  w.view()->setFocus();
}
}  // namespace

void AnnotateTest::placeLabelEditSaveAndRun() {
  auto w = makeWindow();
  QVERIFY(w);
  QVERIFY2(openWithGrid(*w), qPrintable(w->errors.join("\n")));
  ui::MainWindow& mw = *w->window;
  ui::ProjectModel* model = mw.model();
  QUndoStack* undo = model->undoStack();
  ui::AnnotationsPanel* panel = mw.annotationsPanel();
  QVERIFY(panel);
  const ui::ResultTableModel* plots = mw.plotsPanel()->table();
  mw.tools()->annotate()->trigger();
  renderNow(mw);
  const double tol = 1.5 * mw.view()->pickAt(mw.view()->worldToWidget(localOfPlot(mw, "R02C03", 1, -1))).worldPerPixel;
  const Eigen::Vector2d off = model->map()->offset.head<2>();
  const auto& annotations = model->project().annotations;

  // A marker (the default label) at R01C01's centre.
  QCOMPARE(mw.tools()->annotateTool()->label(), QString("lodging"));
  clickAt(mw, localOfPlot(mw, "R01C01", 1, -1));
  QCOMPARE(annotations.size(), size_t(1));
  QCOMPARE(annotations[0].kind, std::string("marker"));
  QCOMPARE(annotations[0].label, std::string("lodging"));
  QVERIFY((annotations[0].vertices[0] - plotCentre(mw, "R01C01")).norm() <= tol);

  // A polygon inside R03C04 closed by a double click, one over R04C01 closed with Enter.
  QTest::keyClick(mw.view(), Qt::Key_Escape);
  QCOMPARE(model->selectedAnnotation(), -1);
  setLabel(mw, "missing plants");
  QTest::mouseClick(panel->polygonButton(), Qt::LeftButton);
  for (int k = 0; k < 3; ++k) clickAt(mw, localOfPlot(mw, "R03C04", 0.6, k));
  doubleClickAt(mw, localOfPlot(mw, "R03C04", 0.6, 3));
  QCOMPARE(annotations.size(), size_t(2));
  QCOMPARE(annotations[1].kind, std::string("polygon"));
  QCOMPARE(annotations[1].vertices.size(), size_t(4));
  QCOMPARE(annotations[1].label, std::string("missing plants"));
  QTest::keyClick(mw.view(), Qt::Key_Escape);
  setLabel(mw, "flooded");
  for (int k = 0; k < 4; ++k) clickAt(mw, localOfPlot(mw, "R04C01", 1.1, k));
  QCOMPARE(annotations.size(), size_t(2));
  QTest::keyClick(mw.view(), Qt::Key_Return);
  QCOMPARE(annotations.size(), size_t(3));
  QCOMPARE(annotations[2].vertices.size(), size_t(4));

  // A tree on R01C05 with a marker on its canopy (it lands on the plot too).
  TreeMark tree;
  tree.centre = plotCentre(mw, "R01C05");
  tree.radiusM = 0.8;
  undo->push(new ui::AddTreeCommand(model, tree));
  QTest::keyClick(mw.view(), Qt::Key_Escape);
  QTest::mouseClick(panel->markerButton(), Qt::LeftButton);
  clickAt(mw, localOf(mw, tree.centre + Eigen::Vector2d(0.2, 0.1)));
  QCOMPARE(annotations.size(), size_t(4));
  QCOMPARE(annotations[3].label, std::string("flooded"));

  // The plot table's annotation columns: the labels fall on the plots they were drawn in, nowhere else.
  for (const PlotMeasurement& m : model->plotTable().plots) {
    const QString id = QString::fromStdString(m.cell.id);
    const QString want = id == "R01C01" ? "lodging" : id == "R03C04" ? "missing plants"
                         : id == "R04C01" || id == "R01C05" ? "flooded" : "";
    QCOMPARE(plotCell(plots, id, "annotations"), want);
    QCOMPARE(plotCell(plots, id, "flag"), QString("0"));
  }
  QCOMPARE(panel->table()->rowCount(), 4);
  QCOMPARE(panel->table()->text(0, columnOf(panel->table(), "plots")), QString("R01C01"));
  QCOMPARE(panel->table()->text(3, columnOf(panel->table(), "trees")), QString("F1 T1"));

  // A note and a flag from a plot's row and from the tree's row, each one undo step.
  QAbstractItemModel* plotView = mw.plotsPanel()->tableView()->model();
  const int r22 = proxyRowOf(plotView, "R02C02");
  QVERIFY(r22 >= 0);
  int steps = undo->index();
  QVERIFY(plotView->setData(plotView->index(r22, columnOf(plotView, "note")), "resown", Qt::EditRole));
  QVERIFY(plotView->setData(plotView->index(proxyRowOf(plotView, "R02C02"), columnOf(plotView, "flag")), Qt::Checked,
                            Qt::CheckStateRole));
  QCOMPARE(undo->index(), steps + 2);
  QCOMPARE(model->project().plotNotes.at("R02C02").note, std::string("resown"));
  QVERIFY(model->project().plotNotes.at("R02C02").flagged);
  QCOMPARE(plotCell(plots, "R02C02", "note"), QString("resown"));
  QCOMPARE(plotCell(plots, "R02C02", "flag"), QString("1"));
  undo->undo();
  QCOMPARE(plotCell(plots, "R02C02", "flag"), QString("0"));
  undo->redo();
  QAbstractItemModel* treeView = mw.treesPanel()->treesView()->model();
  QVERIFY(treeView->setData(treeView->index(0, columnOf(treeView, "note")), "dead branch", Qt::EditRole));
  QCOMPARE(model->project().trees.at(0).note, std::string("dead branch"));
  QCOMPARE(mw.treesPanel()->treesTable()->text(0, columnOf(treeView, "annotations")), QString("flooded"));

  // Move the marker by dragging it (one step), undo and redo; delete a polygon with Delete, undo.
  const Eigen::Vector2d m0 = annotations[0].vertices[0];
  steps = undo->index();
  dragFromTo(mw, localOf(mw, m0), localOf(mw, m0 + Eigen::Vector2d(0.6, 0)));
  QCOMPARE(undo->index(), steps + 1);
  QVERIFY((annotations[0].vertices[0] - m0 - Eigen::Vector2d(0.6, 0)).norm() <= tol);
  undo->undo();
  QCOMPARE(annotations[0].vertices[0], m0);
  undo->redo();
  undo->undo();
  mw.annotationsPanel()->tableView()->selectRow(1);
  QCOMPARE(model->selectedAnnotation(), 1);
  mw.view()->setFocus();
  QTest::keyClick(mw.view(), Qt::Key_Delete);
  QCOMPARE(annotations.size(), size_t(3));
  QCOMPARE(plotCell(plots, "R03C04", "annotations"), QString());
  undo->undo();
  QCOMPARE(annotations.size(), size_t(4));
  QCOMPARE(annotations[1].label, std::string("missing plants"));
  QCOMPARE(plotCell(plots, "R03C04", "annotations"), QString("missing plants"));
  renderNow(mw);
  QVERIFY(mw.view()->saveScreenshot(scratchPath("annotate.png")));
  if (auto* dock = qobject_cast<QDockWidget*>(panel->parentWidget())) dock->raise();
  QVERIFY(mw.grab().save(scratchPath("annotate_window.png")));
  if (auto* dock = qobject_cast<QDockWidget*>(mw.plotsPanel()->parentWidget())) dock->raise();
  QVERIFY(mw.grab().save(scratchPath("annotate_plots_table.png")));

  // GeoJSON: points and closed polygons in the original frame.
  const QString geojson = scratchPath("annotations.geojson");
  panel->exportGeoJson(geojson);
  QFile gf(geojson);
  QVERIFY(gf.open(QIODevice::ReadOnly));
  const QJsonArray features = QJsonDocument::fromJson(gf.readAll()).object()["features"].toArray();
  QCOMPARE(features.size(), 4);
  const QJsonArray pt = features[0].toObject()["geometry"].toObject()["coordinates"].toArray();
  QVERIFY(std::abs(pt[0].toDouble() - m0.x()) < 1e-6 && std::abs(pt[1].toDouble() - m0.y()) < 1e-6);
  const QJsonArray ring = features[1].toObject()["geometry"].toObject()["coordinates"].toArray()[0].toArray();
  QCOMPARE(ring.size(), 5);
  QCOMPARE(ring[0], ring[4]);

  // Save; `cropcloud-cli run` writes the same annotation columns as the GUI's CSV exports.
  ZRef level;
  level.mode = ZRef::Mode::Level;
  level.levelZ = model->map()->offset.z() + localBounds(*model->map()).min.z();
  undo->push(new ui::SetZRefCommand(model, level, std::nullopt, "Level"));
  const QString project = scratchPath("annotate.cropcloud");
  QVERIFY(mw.documents()->saveAs(project));
  const QString guiPlots = scratchPath("annotate_gui_plots.csv"), guiTrees = scratchPath("annotate_gui_trees.csv");
  mw.plotsPanel()->writeCsv(guiPlots);
  mw.treesPanel()->writeTreesCsv(guiTrees);
  const QString out = scratchPath("annotate_run");
  QProcess cli;
  cli.start(QString(CC_BIN_DIR) + "/cropcloud-cli", {"run", project, "--out", out});
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  const auto a = readCsv(guiPlots), b = readCsv(out + "/plots.csv");
  QCOMPARE(a.size(), size_t(20));
  QCOMPARE(b.size(), a.size());
  for (size_t k = 0; k < a.size(); ++k)
    for (const char* col : {"plot_id", "annotations", "note", "flag"}) QCOMPARE(b[k].at(col), a[k].at(col));
  const auto ta = readCsv(guiTrees), tb = readCsv(out + "/trees.csv");
  QCOMPARE(tb.size(), size_t(1));
  QCOMPARE(ta.size(), tb.size());
  for (const char* col : {"annotations", "note", "flag"}) QCOMPARE(tb[0].at(col), ta[0].at(col));
  QCOMPARE(tb[0].at("note"), QString("dead branch"));
  QVERIFY(QFile::exists(out + "/annotations.geojson"));

  // Reopen in a fresh window: the annotations, notes and flags come back, and with them the columns.
  auto w2 = makeWindow();
  QVERIFY(openMapAndWait(*w2, editWheat().lasPath));
  QVERIFY(openProjectAndWait(*w2, project));
  QVERIFY(waitForJobs(*w2));
  const Project& p2 = w2->window->model()->project();
  QCOMPARE(p2.annotations.size(), size_t(4));
  for (size_t k = 0; k < 4; ++k) {
    QCOMPARE(p2.annotations[k].label, annotations[k].label);
    QCOMPARE(p2.annotations[k].vertices, annotations[k].vertices);
  }
  QCOMPARE(p2.plotNotes.at("R02C02").note, std::string("resown"));
  QCOMPARE(p2.trees.at(0).note, std::string("dead branch"));
  QTRY_COMPARE(w2->window->plotsPanel()->table()->rowCount(), 20);
  QCOMPARE(plotCell(w2->window->plotsPanel()->table(), "R03C04", "annotations"), QString("missing plants"));
  QCOMPARE(plotCell(w2->window->plotsPanel()->table(), "R02C02", "flag"), QString("1"));
  QCOMPARE(w2->window->annotationsPanel()->table()->rowCount(), 4);
  (void)off;
}

}  // namespace cc::test
