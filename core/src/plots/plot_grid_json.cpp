// PlotGrid <-> JSON. Doubles are written by nlohmann with full round-trip precision, so origins of UTM size come back
// bit for bit.
#include <nlohmann/json.hpp>
#include <cmath>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/plot_grid.h"

namespace cc {

using nlohmann::json;

std::string plotGridToJson(const PlotGrid& g, int indent) {
  validatePlotGrid(g);
  json j;
  j["type"] = "cropcloud.plot_grid";
  const bool detected = g.canopyThresholdM > 0 || !g.confidence.empty();
  j["version"] = detected ? 2 : 1;
  j["origin"] = {g.origin.x(), g.origin.y()};
  j["angle_rad"] = g.angleRad;
  j["plot_length_m"] = g.plotLengthM;
  j["plot_width_m"] = g.plotWidthM;
  j["col_pitch_m"] = g.colPitchM;
  j["row_pitch_m"] = g.rowPitchM;
  j["rows"] = g.rows;
  j["cols"] = g.cols;
  j["numbering"] = std::string(numberingName(g.numbering));
  j["start_corner"] = std::string(startCornerName(g.startCorner));
  // Only the cells that differ from the default are listed, so a hand-edited file stays short and readable.
  json disabled = json::array(), nudges = json::array();
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      if (!g.isEnabled(r, c)) disabled.push_back(plotId(r + 1, c + 1, g.rows, g.cols));
      const Eigen::Vector2d n = g.nudge(r, c);
      if (n.x() != 0 || n.y() != 0)
        nudges.push_back({{"plot_id", plotId(r + 1, c + 1, g.rows, g.cols)}, {"dx", n.x()}, {"dy", n.y()}});
    }
  j["disabled"] = disabled;
  j["nudges"] = nudges;
  j["crs"] = g.crs.empty() ? json(nullptr) : json(g.crs);
  if (g.canopyThresholdM > 0) j["canopy_threshold_m"] = g.canopyThresholdM;
  if (!g.confidence.empty()) {
    json c = json::array();  // row-major, null where unknown (JSON has no NaN)
    for (double v : g.confidence) c.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    j["confidence"] = c;
  }
  return j.dump(indent);
}

namespace {

// "R03C07" -> (2, 6) 0-based; throws when it is not a cell of the grid.
std::pair<int, int> cellOf(const std::string& id, const PlotGrid& g, const std::string& source) {
  int r = 0, c = 0;
  char tail = 0;
  if (std::sscanf(id.c_str(), "R%dC%d%c", &r, &c, &tail) != 2 || r < 1 || c < 1 || r > g.rows || c > g.cols)
    throwInput(source, "plot id '" + id + "' is not a cell of the " + std::to_string(g.rows) + " x " +
                           std::to_string(g.cols) + " grid");
  return {r - 1, c - 1};
}

}  // namespace

PlotGrid plotGridFromJson(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throwInput(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("type", "") != "cropcloud.plot_grid")
    throwInput(source, "not a plot grid (\"type\" must be \"cropcloud.plot_grid\")");
  PlotGrid g;
  try {
    const int version = j.at("version").get<int>();
    if (version != 1 && version != 2)
      throwInput(source, "plot grid version " + std::to_string(version) + " is not supported",
                 "this cropcloud reads versions 1 and 2");
    const auto& o = j.at("origin");
    if (!o.is_array() || o.size() != 2) throwInput(source, "origin must be [x, y]");
    g.origin = {o[0].get<double>(), o[1].get<double>()};
    g.angleRad = j.at("angle_rad").get<double>();
    g.plotLengthM = j.at("plot_length_m").get<double>();
    g.plotWidthM = j.at("plot_width_m").get<double>();
    g.colPitchM = j.at("col_pitch_m").get<double>();
    g.rowPitchM = j.at("row_pitch_m").get<double>();
    g.rows = j.at("rows").get<int>();
    g.cols = j.at("cols").get<int>();
    g.numbering = parseNumbering(j.value("numbering", "serpentine"));
    g.startCorner = parseStartCorner(j.value("start_corner", "first-row-first-col"));
    if (j.contains("crs") && j["crs"].is_string()) g.crs = j["crs"].get<std::string>();
    if (j.contains("canopy_threshold_m")) g.canopyThresholdM = j["canopy_threshold_m"].get<double>();
    if (j.contains("confidence"))
      for (const auto& v : j["confidence"]) g.confidence.push_back(v.is_null() ? NAN : v.get<double>());
  } catch (const json::exception& e) {
    throwInput(source, std::string("plot grid field missing or of the wrong type: ") + e.what());
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Input) throw;
    throwInput(source, e.problem(), e.hint());
  }
  try {
    validatePlotGrid(g);
  } catch (const Error& e) {
    throwInput(source, e.problem(), "fix the grid file");
  }
  g.normalise();
  try {
    for (const auto& id : j.value("disabled", json::array())) {
      const auto [r, c] = cellOf(id.get<std::string>(), g, source);
      g.enabled[size_t(r) * g.cols + c] = 0;
    }
    for (const auto& n : j.value("nudges", json::array())) {
      const auto [r, c] = cellOf(n.at("plot_id").get<std::string>(), g, source);
      g.nudges[size_t(r) * g.cols + c] = {n.at("dx").get<double>(), n.at("dy").get<double>()};
    }
  } catch (const json::exception& e) {
    throwInput(source, std::string("bad disabled/nudges entry: ") + e.what());
  }
  validatePlotGrid(g);
  return g;
}

}  // namespace cc
