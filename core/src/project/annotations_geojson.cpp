// Annotations as GeoJSON: what a GIS or a field-scouting app reads next to the plots' GeoJSON.
#include <nlohmann/json.hpp>

#include "cropcloud/annotations.h"
#include "cropcloud/plots.h"

namespace cc {

std::string annotationsGeoJson(const std::vector<Annotation>& annotations, const std::string& crs) {
  using nlohmann::json;
  json fc = {{"type", "FeatureCollection"}, {"features", json::array()}};
  // The same CRS convention as writeGeoJsonRegions, so both files open in one GIS project.
  if (!crs.empty()) {
    if (crs.rfind("EPSG:", 0) == 0 || crs.rfind("urn:", 0) == 0)
      fc["crs"] = {{"type", "name"}, {"properties", {{"name", crs}}}};
    else
      fc["crs_wkt"] = crs;
  }
  for (size_t k = 0; k < annotations.size(); ++k) {
    const Annotation& a = annotations[k];
    validateAnnotation(a);
    json geom;
    if (a.kind == "marker") {
      geom = {{"type", "Point"}, {"coordinates", {a.vertices[0].x(), a.vertices[0].y()}}};
    } else {
      json ring = json::array();
      for (size_t i = 0; i <= a.vertices.size(); ++i) {
        const Eigen::Vector2d& v = a.vertices[i % a.vertices.size()];
        ring.push_back({v.x(), v.y()});
      }
      geom = {{"type", "Polygon"}, {"coordinates", json::array({ring})}};
    }
    fc["features"].push_back(
        {{"type", "Feature"},
         {"properties", {{"id", k + 1}, {"kind", a.kind}, {"label", a.label}, {"note", a.note}}},
         {"geometry", geom}});
  }
  return fc.dump(1) + "\n";
}

void writeAnnotationsGeoJson(const std::vector<Annotation>& annotations, const std::string& path,
                             const std::string& crs) {
  writeTextFile(path, annotationsGeoJson(annotations, crs));
}

}  // namespace cc
