#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/plot_grid.h"

namespace cc {

bool PlotGrid::isEnabled(int row, int col) const {
  if (enabled.empty()) return true;
  return enabled[size_t(row) * size_t(cols) + size_t(col)] != 0;
}

Eigen::Vector2d PlotGrid::nudge(int row, int col) const {
  if (nudges.empty()) return Eigen::Vector2d::Zero();
  return nudges[size_t(row) * size_t(cols) + size_t(col)];
}

void PlotGrid::normalise() {
  if (rows < 1 || cols < 1) throwUsage("plot grid", "rows and cols must be at least 1");
  if (enabled.empty()) enabled.assign(cellCount(), 1);
  if (nudges.empty()) nudges.assign(cellCount(), Eigen::Vector2d::Zero());
  if (enabled.size() != cellCount() || nudges.size() != cellCount())
    throwUsage("plot grid", "enabled/nudges do not have rows*cols entries");
}

void validatePlotGrid(const PlotGrid& g) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(g.origin.x()) || !finite(g.origin.y()) || !finite(g.angleRad))
    throwUsage("plot grid", "origin and angle must be finite numbers");
  if (!(g.plotLengthM > 0) || !(g.plotWidthM > 0) || !finite(g.plotLengthM) || !finite(g.plotWidthM))
    throwUsage("plot grid", "plot length and width must be positive");
  if (!(g.colPitchM > 0) || !(g.rowPitchM > 0) || !finite(g.colPitchM) || !finite(g.rowPitchM))
    throwUsage("plot grid", "row and column pitch must be positive");
  if (g.rows < 1 || g.cols < 1) throwUsage("plot grid", "rows and cols must be at least 1");
  if (g.cellCount() > 1000000) throwUsage("plot grid", "more than a million cells; check rows and cols");
  if (!g.enabled.empty() && g.enabled.size() != g.cellCount())
    throwUsage("plot grid", "enabled has " + std::to_string(g.enabled.size()) + " entries, rows*cols is " +
                                std::to_string(g.cellCount()));
  if (!g.nudges.empty() && g.nudges.size() != g.cellCount())
    throwUsage("plot grid", "nudges has " + std::to_string(g.nudges.size()) + " entries, rows*cols is " +
                                std::to_string(g.cellCount()));
  for (const auto& n : g.nudges)
    if (!finite(n.x()) || !finite(n.y())) throwUsage("plot grid", "nudges must be finite");
  if (!finite(g.canopyThresholdM) || g.canopyThresholdM < 0)
    throwUsage("plot grid", "the canopy threshold must be a finite number >= 0");
  if (!g.confidence.empty() && g.confidence.size() != g.cellCount())
    throwUsage("plot grid", "confidence has " + std::to_string(g.confidence.size()) + " entries, rows*cols is " +
                                std::to_string(g.cellCount()));
}

std::string plotId(int row, int col, int rows, int cols) {
  const int width = (rows > 99 || cols > 99) ? 3 : 2;
  char buf[32];
  std::snprintf(buf, sizeof buf, "R%0*dC%0*d", width, row, width, col);
  return buf;
}

namespace {

// Order in which cells receive plot numbers: rows from the start corner's row, within a row from its column,
// serpentine reversing every other row.
std::vector<std::pair<int, int>> numberingOrder(const PlotGrid& g) {
  const bool lastRow = g.startCorner == StartCorner::LastRowFirstCol || g.startCorner == StartCorner::LastRowLastCol;
  const bool lastCol = g.startCorner == StartCorner::FirstRowLastCol || g.startCorner == StartCorner::LastRowLastCol;
  std::vector<std::pair<int, int>> order;
  order.reserve(g.cellCount());
  for (int i = 0; i < g.rows; ++i) {
    const int r = lastRow ? g.rows - 1 - i : i;
    bool reverse = lastCol;
    if (g.numbering == PlotNumbering::Serpentine && i % 2 == 1) reverse = !reverse;
    for (int j = 0; j < g.cols; ++j) order.emplace_back(r, reverse ? g.cols - 1 - j : j);
  }
  return order;
}

}  // namespace

std::vector<PlotCell> plotCells(const PlotGrid& g) {
  validatePlotGrid(g);
  std::vector<PlotCell> cells(g.cellCount());
  const Eigen::Vector2d u = gridAxisU(g), v = gridAxisV(g);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      PlotCell& cell = cells[size_t(r) * g.cols + c];
      cell.row = r + 1;
      cell.col = c + 1;
      cell.id = plotId(r + 1, c + 1, g.rows, g.cols);
      cell.enabled = g.isEnabled(r, c);
      const Eigen::Vector2d lo = g.origin + g.nudge(r, c) + u * (c * g.colPitchM) + v * (r * g.rowPitchM);
      cell.corners = {lo, lo + u * g.plotLengthM, lo + u * g.plotLengthM + v * g.plotWidthM, lo + v * g.plotWidthM};
      cell.centre = lo + 0.5 * (u * g.plotLengthM + v * g.plotWidthM);
    }
  int number = 0;
  for (const auto& [r, c] : numberingOrder(g)) {
    PlotCell& cell = cells[size_t(r) * g.cols + c];
    if (cell.enabled) cell.plotNumber = ++number;
  }
  return cells;
}

std::vector<PlotCell> enabledPlots(const PlotGrid& g) {
  std::vector<PlotCell> all = plotCells(g);
  std::vector<PlotCell> out;
  for (const auto& [r, c] : numberingOrder(g))
    if (all[size_t(r) * g.cols + c].enabled) out.push_back(all[size_t(r) * g.cols + c]);
  return out;
}

std::string plotCornersCsv(const PlotGrid& g) {
  std::ostringstream os;
  os << "plot_id,row,col,plot_number,enabled,x1,y1,x2,y2,x3,y3,x4,y4\n";
  char buf[64];
  for (const PlotCell& c : plotCells(g)) {
    os << c.id << ',' << c.row << ',' << c.col << ',' << c.plotNumber << ',' << (c.enabled ? 1 : 0);
    for (const auto& p : c.corners) {
      std::snprintf(buf, sizeof buf, ",%.4f,%.4f", p.x(), p.y());
      os << buf;
    }
    os << '\n';
  }
  return os.str();
}

std::string_view numberingName(PlotNumbering n) { return n == PlotNumbering::RowMajor ? "row-major" : "serpentine"; }

PlotNumbering parseNumbering(const std::string& name) {
  if (name == "row-major") return PlotNumbering::RowMajor;
  if (name == "serpentine") return PlotNumbering::Serpentine;
  throwUsage("--numbering", "unknown numbering '" + name + "'", "use row-major or serpentine");
}

std::string_view startCornerName(StartCorner c) {
  switch (c) {
    case StartCorner::FirstRowFirstCol: return "first-row-first-col";
    case StartCorner::FirstRowLastCol: return "first-row-last-col";
    case StartCorner::LastRowFirstCol: return "last-row-first-col";
    case StartCorner::LastRowLastCol: return "last-row-last-col";
  }
  return "first-row-first-col";
}

StartCorner parseStartCorner(const std::string& name) {
  for (StartCorner c : {StartCorner::FirstRowFirstCol, StartCorner::FirstRowLastCol, StartCorner::LastRowFirstCol,
                        StartCorner::LastRowLastCol})
    if (name == startCornerName(c)) return c;
  throwUsage("start corner", "unknown start corner '" + name + "'",
             "use first-row-first-col, first-row-last-col, last-row-first-col or last-row-last-col");
}

}  // namespace cc
