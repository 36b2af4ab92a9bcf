// Exports of the per-plot table: wide CSV, long CSV (plot_id, trait, value, unit, method: what Field Book and BrAPI
// observation imports take), GeoJSON polygons, and the detection summary.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cropcloud/csv_format.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

using nlohmann::json;

// Fixed decimals, as every table writes them (csv_format.h): 4 for heights, 3 for coordinates.
std::string num(double v, int decimals = 4) { return csvNumber(v, decimals); }

// A percentile as its shortest text ("97.5", "99").
std::string percentText(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", p);
  return buf;
}

// The numeric traits of a plot: name, value, unit, how it was measured.
struct Trait {
  std::string name;
  double value;
  const char* unit;
  std::string method;
};

std::vector<Trait> traitsOf(const PlotTable& t, const PlotMeasurement& m) {
  const std::string g = "ground " + t.groundMethod;
  std::vector<Trait> out{{"n_points", double(m.nPoints), "count", "points in the box, all z"},
                         {"n_canopy_points", double(m.nCanopyPoints), "count", "points above the canopy threshold"},
                         {"ground_z", m.groundZ, "m", g},
                         {"h_max", m.hMax, "m", "max height above " + g},
                         {"h_mean", m.hMean, "m", "mean height above " + g}};
  for (size_t i = 0; i < t.percentiles.size(); ++i)
    out.push_back({percentileColumnName(t.percentiles[i]), m.hPercentiles[i], "m",
                   percentText(t.percentiles[i]) + "th percentile (linear interpolation) above " + g});
  out.push_back({"canopy_cover", m.canopyCover, "fraction", "share of the box's points above the canopy threshold"});
  out.push_back({"density_per_m2", m.densityPerM2, "1/m2", "points per square metre of the box"});
  return out;
}

json qaJson(const PlotMeasurement& m) {
  auto orNull = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"empty", m.empty},
          {"low_density", m.lowDensity},
          {"density_per_m2", m.densityPerM2},
          {"canopy_cover", m.canopyCover},
          {"ground_residual", orNull(m.groundResidualM)},
          {"touching", m.touching},
          {"overlapping", m.overlapping},
          {"confidence", orNull(m.confidence)}};
}

}  // namespace

std::string plotTableWideCsv(const PlotTable& t) {
  std::ostringstream os;
  os << "plot_id,row,col,plot_number,center_x,center_y,n_points,n_canopy_points,ground_z,h_max,h_mean";
  for (double p : t.percentiles) os << ',' << percentileColumnName(p);
  os << ",empty,low_density,density_per_m2,canopy_cover,ground_residual,touching,overlapping,confidence";
  for (const auto& c : t.designColumns) os << ',' << csvField(c);
  os << '\n';
  for (const PlotMeasurement& m : t.plots) {
    os << m.cell.id << ',' << m.cell.row << ',' << m.cell.col << ',' << m.cell.plotNumber << ','
       << num(m.cell.centre.x(), 3) << ',' << num(m.cell.centre.y(), 3) << ',' << m.nPoints << ','
       << m.nCanopyPoints << ',' << num(m.groundZ, 3) << ',' << num(m.hMax) << ',' << num(m.hMean);
    for (double v : m.hPercentiles) os << ',' << num(v);
    os << ',' << int(m.empty) << ',' << int(m.lowDensity) << ',' << num(m.densityPerM2, 2) << ','
       << num(m.canopyCover) << ',' << num(m.groundResidualM) << ',' << int(m.touching) << ',' << int(m.overlapping)
       << ',' << num(m.confidence, 3);
    for (size_t i = 0; i < t.designColumns.size(); ++i) os << ',' << csvField(i < m.design.size() ? m.design[i] : "");
    os << '\n';
  }
  return os.str();
}

std::string plotTableLongCsv(const PlotTable& t) {
  std::ostringstream os;
  os << "plot_id,trait,value,unit,method\n";
  for (const PlotMeasurement& m : t.plots)
    for (const Trait& tr : traitsOf(t, m)) {
      if (!std::isfinite(tr.value)) continue;  // a missing observation is left out, not written as 0
      os << m.cell.id << ',' << tr.name << ',' << num(tr.value, tr.value == std::floor(tr.value) ? 0 : 4)
         << ',' << tr.unit << ',' << csvField(tr.method) << '\n';
    }
  return os.str();
}

std::string plotTableGeoJson(const PlotTable& t) {
  json fc = {{"type", "FeatureCollection"}, {"features", json::array()}};
  if (!t.crs.empty()) fc["crs"] = {{"type", "name"}, {"properties", {{"name", t.crs}}}};
  for (const PlotMeasurement& m : t.plots) {
    json ring = json::array();
    for (int k = 0; k <= 4; ++k) ring.push_back({m.cell.corners[k % 4].x(), m.cell.corners[k % 4].y()});
    json props = {{"plot_id", m.cell.id},       {"row", m.cell.row},
                  {"col", m.cell.col},          {"plot_number", m.cell.plotNumber},
                  {"center_x", m.cell.centre.x()}, {"center_y", m.cell.centre.y()}};
    for (const Trait& tr : traitsOf(t, m))
      props[tr.name] = std::isfinite(tr.value) ? json(tr.value) : json(nullptr);
    const json qa = qaJson(m);
    for (const auto& [k, v] : qa.items()) props[k] = v;
    for (size_t i = 0; i < t.designColumns.size(); ++i)
      props[t.designColumns[i]] = i < m.design.size() ? m.design[i] : "";
    fc["features"].push_back({{"type", "Feature"},
                              {"geometry", {{"type", "Polygon"}, {"coordinates", json::array({ring})}}},
                              {"properties", props}});
  }
  return fc.dump(1);
}

std::string detectionSummaryJson(const PlotDetection& d) {
  const double deg = 180 / M_PI;
  const PlotGrid& g = d.grid;
  json j = {{"angle_deg", g.angleRad * deg},
            {"plot_length_m", g.plotLengthM},
            {"plot_width_m", g.plotWidthM},
            {"row_pitch_m", g.rowPitchM},
            {"col_pitch_m", g.colPitchM},
            {"rows", g.rows},
            {"cols", g.cols},
            {"plots", d.occupiedCells},
            {"origin", {g.origin.x(), g.origin.y()}},
            {"k", d.k},
            {"count_estimated", d.countEstimated},
            // One height when the user gave it; the local split's range otherwise.
            {"canopy_threshold_m", d.thresholdDerived ? json(nullptr) : json(d.canopyThresholdM)},
            {"canopy_threshold_derived", d.thresholdDerived},
            {"canopy_threshold_low_m", d.canopyThresholdLowM},
            {"canopy_threshold_high_m", d.canopyThresholdHighM},
            {"canopy_points", d.canopyPoints},
            {"sampled_points", d.sampledPoints},
            {"clusters", d.clusterBoxes.size()},
            {"voting",
             {{"angle_deg", d.votedAngleRad * deg},
              {"angle_votes", d.angleVotes},
              {"length_m", d.votedLengthM},
              {"length_votes", d.lengthVotes},
              {"width_m", d.votedWidthM},
              {"width_votes", d.widthVotes}}},
            {"notes", d.notes}};
  return j.dump(2);
}

}  // namespace cc
