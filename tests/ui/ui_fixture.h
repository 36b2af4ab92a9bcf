// Shared helpers of the GUI tests: a generated orchard scene written to a temporary LAS file, a MainWindow whose
// dialogs are recorded instead of shown, and mouse input at projected world coordinates.
#pragma once
#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <memory>

#include "MainWindow.h"
#include "cropcloud/synth.h"

namespace cc::test {

struct OrchardFile {
  OrchardScene scene;
  QString lasPath;
};
// Generated once per process (deterministic seed) under the build tree.
const OrchardFile& orchardFile();
QString scratchPath(const QString& name);

struct Window {
  std::unique_ptr<ui::MainWindow> window;
  QStringList errors;           // titles + texts the app tried to show as error dialogs
  ui::Dialogs::Answer answer = ui::Dialogs::Answer::No;  // reply to every question
  int questions = 0;
  QString unitAnswer;  // reply to the map unit question ("" = cancel, the map stays as read)
  int unitQuestions = 0;
};
// A shown, exposed MainWindow with recording dialogs.
std::unique_ptr<Window> makeWindow();
// Opens a map / project through the document controller and waits for the job; returns whether it loaded.
bool openMapAndWait(Window& w, const QString& path);
bool openProjectAndWait(Window& w, const QString& path);
// Presses Compute on the growth panel and waits (2 min at most) for its table or an error dialog. A job that lands
// late (the plots table's) can clear a growth table computed before it; then Compute is pressed again, as a user
// would. Returns whether the panel has a table.
bool computeGrowthAndWait(Window& w, ui::GrowthChartPanel* growth);

// Local frame of the loaded map for an original-frame XY (z at the overlay level).
Eigen::Vector3d localOf(const ui::MainWindow& w, const Eigen::Vector2d& original);
// Mouse input on the view at a local-frame world position.
void pressAt(ui::MainWindow& w, const Eigen::Vector3d& local);
void moveTo(ui::MainWindow& w, const Eigen::Vector3d& local);
void releaseAt(ui::MainWindow& w, const Eigen::Vector3d& local);
void renderNow(ui::MainWindow& w);

}  // namespace cc::test
