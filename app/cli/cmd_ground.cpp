// cropcloud-cli ground MAP --method M [params] --out OUT.las [--json]: fits a ground model and writes every input
// point with classification 2 (ground) or 1 (other), in its original coordinates.
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

// The outer ring of the first polygon in a GeoJSON file (core's reader), original frame, without the closing vertex.
std::vector<Eigen::Vector2d> readPolygon(const std::string& path) {
  const std::vector<Region> regions = readGeoJsonRegions(path);
  if (regions.empty() || regions.front().polygons.empty())
    throwInput(path, "no Polygon geometry found", "give a GeoJSON Polygon (or a FeatureCollection holding one)");
  std::vector<Eigen::Vector2d> poly = regions.front().polygons.front().outer;
  if (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  return poly;
}

}  // namespace

void addGround(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("ground", "Fit a ground model; write the map with class 2 (ground) / 1 (other)");
  struct Opts {
    std::string in, out, method = "auto", polygon, units;
    RansacPlaneParams ransac;
    LocalGroundParams local;
    WeightedSumParams ws;
    PerimeterParams perimeter;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  std::string methods = "ransac-plane|weighted-sum|local|perimeter|auto";
  cmd->add_option("MAP", o->in, "Input map")->required();
  cmd->add_option("--method", o->method, methods + " (auto: local unless the field is flat)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output map (.las): every input point, class 2 ground or 1 other")->required();
  cmd->add_option("--distance", o->ransac.distanceThresholdM, "ransac-plane inlier distance (m)")->capture_default_str();
  cmd->add_option("--iterations", o->ransac.iterations, "ransac-plane iterations")->capture_default_str();
  cmd->add_option("--seed", o->ransac.seed, "ransac-plane random seed")->capture_default_str();
  cmd->add_option("--cell", o->local.cellM, "local: DTM cell (map units, 0 = from point spacing); weighted-sum: "
                                           "ground grid cell")->capture_default_str();
  cmd->add_option("--slope", o->local.maxSlope, "local: opening slope threshold (rise/run)")->capture_default_str();
  cmd->add_option("--radius", o->ws.radiusM, "weighted-sum neighbourhood radius (m)")->capture_default_str();
  cmd->add_option("--threshold", o->ws.threshold, "weighted-sum cut, relative to the soil's J level")
      ->capture_default_str();
  cmd->add_option("--polygon", o->polygon, "perimeter: GeoJSON polygon of the sward (original coordinates)");
  cmd->add_option("--band", o->perimeter.bandM, "perimeter: band width outside the polygon (m)")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print method, points, ground_points, residual_rms and the plane as JSON");
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      Map m = readMapIn(o->in, o->units, progress);
      if (m.empty()) throwInput(o->in, "the map holds no points");
      const Indices all = allIndices(m);
      GroundModel g;
      if (o->method == "perimeter") {
        if (o->polygon.empty()) throwUsage("--polygon", "the perimeter method needs --polygon FILE.geojson");
        for (const auto& v : readPolygon(o->polygon)) o->perimeter.polygon.push_back(v - m.offset.head<2>());
        g = fitPerimeterPlane(m, all, o->perimeter, progress);
      } else if (o->method == "ransac-plane") {
        g = fitRansacPlane(m, all, o->ransac, progress);
      } else if (o->method == "local") {
        g = fitLocalGround(m, all, o->local, progress);
      } else if (o->method == "weighted-sum") {
        if (o->local.cellM > 0) o->ws.gridCellM = o->local.cellM;
        g = fitWeightedSum(m, all, o->ws, progress);
      } else {
        g = fitGroundByName(m, all, o->method, progress);
      }
      m.classification.resize(m.size());
      for (size_t i = 0; i < m.size(); ++i) m.classification[i] = g.isGround[i] ? 2 : 1;
      writeMapOut(m, o->out, progress);
      if (o->json) {
        nlohmann::json j;
        j["method"] = g.method;
        j["points"] = uint64_t(m.size());
        j["ground_points"] = uint64_t(g.groundPoints);
        j["residual_rms"] = g.residualRms;
        const GroundQuality q = assessGround(m, all, g, {}, progress);
        j["quality"] = nlohmann::json::parse(groundQualityJson(q));
        j["problem"] = q.problem;
        if (g.kind == GroundModel::Kind::Plane) {
          // n.(p_local) + d = 0 and p_local = p - offset, so d_original = d - n.offset.
          j["plane"] = {{"normal", {g.normal.x(), g.normal.y(), g.normal.z()}}, {"d", g.d - g.normal.dot(m.offset)}};
        } else {
          j["plane"] = nullptr;
          j["grid"] = {{"nx", g.nx}, {"ny", g.ny}, {"cell", g.cellM}, {"x0", g.x0 + m.offset.x()},
                       {"y0", g.y0 + m.offset.y()}};
        }
        std::cout << j.dump(2) << "\n";
      } else {
        std::cerr << g.method << ": " << g.groundPoints << " of " << m.size() << " points are ground, residual RMS "
                  << g.residualRms << "; wrote " << o->out << "\n";
      }
      return kOk;
    };
  });
}

}  // namespace cc::cli
