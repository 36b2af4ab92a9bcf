#include "test_documents.h"

#include <QCloseEvent>
#include <QFile>
#include <QTest>
#include <cmath>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "commands/ProjectCommands.h"
#include "panels/ResultTableModel.h"
#include "panels/TreesPanel.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {
void writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

// Three trees of the orchard's truth in two furrows and a level z-ref, pushed as the tools would.
void markSomeTrees(ui::ProjectModel* m) {
  const auto& truth = orchardFile().scene.trees;
  m->undoStack()->push(new ui::SetZRefCommand(m, ZRef{ZRef::Mode::Level, orchardFile().scene.groundZ, {}, {}},
                                              std::nullopt, "level"));
  m->undoStack()->push(new ui::AddTreeCommand(m, TreeMark{1, truth[0].centre, truth[0].crownDiameterM / 2, {}, false}));
  m->undoStack()->push(new ui::AddTreeCommand(m, TreeMark{1, truth[1].centre, truth[1].crownDiameterM / 2, {}, false}));
  m->undoStack()->push(new ui::SetActiveFurrowCommand(m, 2));
  const auto& t = truth.back();
  m->undoStack()->push(new ui::AddTreeCommand(m, TreeMark{2, t.centre, t.crownDiameterM / 2, {}, false}));
}
}  // namespace

void DocumentsTest::saveAndReopenProjectKeepsTreesAndTable() {
  auto a = makeWindow();
  QVERIFY(a && openMapAndWait(*a, orchardFile().lasPath));
  markSomeTrees(a->window->model());
  QVERIFY(a->window->isWindowModified());
  const QString path = scratchPath("saved.cropcloud");
  QVERIFY(a->window->documents()->saveAs(path));
  QVERIFY(!a->window->isWindowModified());
  QVERIFY(a->window->windowTitle().contains("saved.cropcloud"));

  auto b = makeWindow();
  QVERIFY(openProjectAndWait(*b, path));
  QVERIFY(b->errors.isEmpty());
  const auto& pa = a->window->model()->project();
  const auto& pb = b->window->model()->project();
  QCOMPARE(pb.trees.size(), pa.trees.size());
  for (size_t k = 0; k < pa.trees.size(); ++k) {
    // Original-frame coordinates survive the JSON round trip exactly (UTM-sized values).
    QCOMPARE(pb.trees[k].centre, pa.trees[k].centre);
    QCOMPARE(pb.trees[k].furrow, pa.trees[k].furrow);
  }
  QCOMPARE(pb.activeFurrow, 2);
  const auto* ta = a->window->treesPanel()->treesTable();
  const auto* tb = b->window->treesPanel()->treesTable();
  QCOMPARE(tb->rowCount(), ta->rowCount());
  for (int r = 0; r < ta->rowCount(); ++r)
    for (int c = 0; c < ta->columnCount(); ++c) {
      const double x = ta->value(r, c), y = tb->value(r, c);
      QVERIFY(std::isnan(x) ? std::isnan(y) : x == y);
    }
  QVERIFY(!b->window->isWindowModified());
}

void DocumentsTest::corruptedMapGivesDialogNotCrash() {
  auto w = makeWindow();
  QVERIFY(w);
  // A LAS signature followed by garbage: the header cannot be valid.
  const QString bad = scratchPath("corrupt.las");
  writeFile(bad, QByteArray("LASF") + QByteArray(300, '\x7f'));
  QVERIFY(!openMapAndWait(*w, bad));
  QCOMPARE(w->errors.size(), 1);
  QVERIFY(w->errors.first().contains("corrupt.las"));
  QVERIFY(!w->window->model()->hasMap());
  // The window still works: a good map opens afterwards.
  QVERIFY(openMapAndWait(*w, orchardFile().lasPath));
}

void DocumentsTest::corruptedProjectGivesDialogNotCrash() {
  auto w = makeWindow();
  QVERIFY(w && openMapAndWait(*w, orchardFile().lasPath));
  const QString bad = scratchPath("corrupt.cropcloud");
  writeFile(bad, "{\"schema_version\": 1, \"trees\": [{\"furrow\": 1, \"centre\": [1,");
  QVERIFY(!openProjectAndWait(*w, bad));
  QCOMPARE(w->errors.size(), 1);
  QVERIFY(w->errors.first().contains("corrupt.cropcloud"));
  const QString future = scratchPath("future.cropcloud");
  writeFile(future, "{\"schema_version\": 99}");
  QVERIFY(!openProjectAndWait(*w, future));
  QCOMPARE(w->errors.size(), 2);
  QVERIFY(w->errors.last().contains("schema_version 99"));
  QVERIFY(w->window->model()->hasMap());
}

void DocumentsTest::closingWithUnsavedChangesAsks() {
  auto w = makeWindow();
  QVERIFY(w && openMapAndWait(*w, orchardFile().lasPath));
  QVERIFY(w->window->close());
  QCOMPARE(w->questions, 0);
  w->window->show();
  markSomeTrees(w->window->model());
  w->answer = ui::Dialogs::Answer::Cancel;
  QVERIFY(!w->window->close());
  QCOMPARE(w->questions, 1);
  w->answer = ui::Dialogs::Answer::No;
  QVERIFY(w->window->close());
  QCOMPARE(w->questions, 2);
}

void DocumentsTest::recoveryFileIsOffered() {
  QString recovery;
  {
    auto w = makeWindow();
    QVERIFY(w && openMapAndWait(*w, orchardFile().lasPath));
    markSomeTrees(w->window->model());
    w->window->documents()->writeRecovery();
    recovery = w->window->documents()->recoveryPath();
    QVERIFY(QFile::exists(recovery));
    // Simulates a crash: the window goes away with unsaved changes, so the recovery file stays.
  }
  QVERIFY(QFile::exists(recovery));
  auto w = makeWindow();
  w->answer = ui::Dialogs::Answer::Yes;
  QVERIFY(w->window->documents()->offerRecovery());
  QTRY_VERIFY_WITH_TIMEOUT(w->window->model()->hasMap(), 60000);
  QTRY_COMPARE(w->window->model()->project().trees.size(), size_t(3));
  QCOMPARE(w->questions, 1);
  QVERIFY(w->window->isWindowModified());
  QVERIFY(w->window->model()->path().isEmpty());
  w->window->documents()->removeRecovery();
}

}  // namespace cc::test
