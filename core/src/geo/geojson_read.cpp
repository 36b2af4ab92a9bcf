#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"

namespace cc {

namespace {

using nlohmann::json;

Ring readRing(const json& j, const std::string& path, const std::string& where) {
  if (!j.is_array()) throwInput(path, where + ": a ring is not an array of positions");
  Ring r;
  for (const json& pos : j) {
    if (!pos.is_array() || pos.size() < 2 || !pos[0].is_number() || !pos[1].is_number())
      throwInput(path, where + ": a position is not [x, y]");
    const Eigen::Vector2d v(pos[0].get<double>(), pos[1].get<double>());
    if (!v.allFinite()) throwInput(path, where + ": a coordinate is not finite");
    r.push_back(v);
  }
  if (r.size() >= 2 && r.front() == r.back()) r.pop_back();  // GeoJSON repeats the first position
  if (r.size() < 3) throwInput(path, where + ": a ring has fewer than 3 distinct vertices");
  return r;
}

Polygon readPolygon(const json& coords, const std::string& path, const std::string& where) {
  if (!coords.is_array() || coords.empty()) throwInput(path, where + ": a Polygon needs at least one ring");
  Polygon p;
  p.outer = readRing(coords[0], path, where);
  for (size_t i = 1; i < coords.size(); ++i) p.holes.push_back(readRing(coords[i], path, where));
  return p;
}

std::vector<Polygon> readGeometry(const json& g, const std::string& path, const std::string& where) {
  if (!g.is_object() || !g.contains("type")) throwInput(path, where + ": no geometry");
  const std::string type = g["type"].is_string() ? g["type"].get<std::string>() : "";
  if (!g.contains("coordinates")) throwInput(path, where + ": the geometry has no coordinates");
  const json& c = g["coordinates"];
  if (type == "Polygon") return {readPolygon(c, path, where)};
  if (type == "MultiPolygon") {
    if (!c.is_array() || c.empty()) throwInput(path, where + ": an empty MultiPolygon");
    std::vector<Polygon> out;
    for (const json& pc : c) out.push_back(readPolygon(pc, path, where));
    return out;
  }
  throwInput(path, where + ": geometry type '" + type + "' is not a Polygon or MultiPolygon",
             "regions must be polygons");
}

std::string scalarText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  return v.dump();
}

}  // namespace

std::vector<Region> readGeoJsonRegions(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the GeoJSON file");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::exception& e) {
    throwInput(path, std::string("not valid JSON: ") + e.what());
  }
  std::vector<json> features;
  const std::string type = root.is_object() && root.contains("type") && root["type"].is_string()
                               ? root["type"].get<std::string>()
                               : "";
  if (type == "FeatureCollection") {
    if (!root.contains("features") || !root["features"].is_array())
      throwInput(path, "a FeatureCollection without a features array");
    for (const json& f : root["features"]) features.push_back(f);
  } else if (type == "Feature") {
    features.push_back(root);
  } else if (type == "Polygon" || type == "MultiPolygon") {
    features.push_back(json{{"type", "Feature"}, {"geometry", root}, {"properties", json::object()}});
  } else {
    throwInput(path, "not a GeoJSON FeatureCollection, Feature or Polygon");
  }
  if (features.empty()) throwInput(path, "the FeatureCollection holds no features");
  std::vector<Region> out;
  for (size_t i = 0; i < features.size(); ++i) {
    const json& f = features[i];
    const std::string where = "feature " + std::to_string(i);
    if (!f.is_object()) throwInput(path, where + " is not an object");
    Region r;
    r.polygons = readGeometry(f.value("geometry", json()), path, where);
    const json props = f.contains("properties") && f["properties"].is_object() ? f["properties"] : json::object();
    for (const char* key : {"plot_id", "id", "name"})
      if (props.contains(key) && !props[key].is_null()) {
        r.id = scalarText(props[key]);
        break;
      }
    if (r.id.empty() && f.contains("id") && !f["id"].is_null()) r.id = scalarText(f["id"]);
    if (r.id.empty()) r.id = std::to_string(i);
    for (const auto& [k, v] : props.items()) r.properties.emplace_back(k, scalarText(v));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace cc
