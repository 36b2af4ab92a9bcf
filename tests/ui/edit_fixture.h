// Helpers of the plot-grid editing and annotation GUI tests: a generated 4 x 5 wheat-plots trial with its grid laid
// by hand from the generator's layout (so the tests do not depend on detection), mouse input with modifiers and
// double clicks at world positions, and waiting for the measuring jobs.
#pragma once
#include <Eigen/Core>
#include <QString>

#include "cropcloud/plot_grid.h"
#include "cropcloud/synth.h"
#include "ui_fixture.h"

namespace cc::test {

struct EditWheat {
  WheatPlotsParams params;
  WheatPlotsScene scene;
  PlotGrid grid;  // the true layout as a PlotGrid (row-major numbering)
  QString lasPath;
};
const EditWheat& editWheat();
// Opens the trial, lays its true grid through the Plots panel (one undo step) and waits for the table.
bool openWithGrid(Window& w);
// Waits until no job runs (true) or 60 s passed / an error dialog showed (false).
bool waitForJobs(Window& w);
// Original-frame centre of the plot with this id in the model's current grid.
Eigen::Vector2d plotCentre(const ui::MainWindow& w, const std::string& id);

void clickAt(ui::MainWindow& w, const Eigen::Vector3d& local, Qt::KeyboardModifiers mods = Qt::NoModifier);
// Press at a, a few moves to b, release at b.
void dragFromTo(ui::MainWindow& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                Qt::KeyboardModifiers mods = Qt::NoModifier);
void doubleClickAt(ui::MainWindow& w, const Eigen::Vector3d& local);
// The local position the view picks at the pixel nearest local (what a user's click there means).
Eigen::Vector3d pickedAt(ui::MainWindow& w, const Eigen::Vector3d& local);

}  // namespace cc::test
