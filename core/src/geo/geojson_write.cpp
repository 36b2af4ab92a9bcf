#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/io.h"

namespace cc {

using nlohmann::json;

namespace {

json ringJson(const Ring& r) {
  json a = json::array();
  for (const auto& v : r) a.push_back({v.x(), v.y()});
  if (!r.empty()) a.push_back({r.front().x(), r.front().y()});
  return a;
}

json propertyValue(const std::string& s) {
  // Numbers stay numbers so GIS tools can style by them; everything else is a string.
  if (!s.empty()) {
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (end && *end == '\0' && std::isfinite(d) && s.find_first_not_of("+-0123456789.eE") == std::string::npos)
      return s.find_first_of(".eE") == std::string::npos ? json(std::stoll(s)) : json(d);
  }
  return json(s);
}

}  // namespace

void writeGeoJsonRegions(const std::vector<Region>& regions, const std::string& path, const std::string& crs) {
  json fc = {{"type", "FeatureCollection"}, {"features", json::array()}};
  if (!crs.empty()) {
    const bool shortName = crs.rfind("EPSG:", 0) == 0 || crs.rfind("urn:", 0) == 0;
    if (shortName)
      fc["crs"] = {{"type", "name"}, {"properties", {{"name", crs}}}};
    else
      fc["crs_wkt"] = crs;
  }
  for (const Region& r : regions) {
    json geom;
    auto polyJson = [](const Polygon& p) {
      json rings = json::array({ringJson(p.outer)});
      for (const Ring& h : p.holes) rings.push_back(ringJson(h));
      return rings;
    };
    if (r.polygons.size() == 1) {
      geom = {{"type", "Polygon"}, {"coordinates", polyJson(r.polygons[0])}};
    } else {
      json mp = json::array();
      for (const Polygon& p : r.polygons) mp.push_back(polyJson(p));
      geom = {{"type", "MultiPolygon"}, {"coordinates", mp}};
    }
    json props = json::object();
    bool hasId = false;
    for (const auto& [k, v] : r.properties) {
      props[k] = propertyValue(v);
      hasId = hasId || k == "plot_id";
    }
    if (!hasId) props["plot_id"] = r.id;
    fc["features"].push_back({{"type", "Feature"}, {"properties", props}, {"geometry", geom}});
  }
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throwInput(tmp, "cannot create the GeoJSON file");
    out << fc.dump(1) << "\n";
    if (!out) throwInput(tmp, "writing the GeoJSON file failed (disk full?)");
  });
}

}  // namespace cc
