// The selection routine's JSON form (inside the .cropcloud project) and the statistics / plants CSV tables.
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/csv_format.h"
#include "cropcloud/selection.h"

namespace cc {
namespace {
using nlohmann::json;

const char* clusteringName(SelectionClustering c) {
  switch (c) {
    case SelectionClustering::Euclidean: return "euclidean";
    case SelectionClustering::KMeans: return "kmeans";
    case SelectionClustering::None: break;
  }
  return "none";
}

// Formatted as every table (csv_format.h): fixed decimals, NaN as an empty cell.
std::string num(double v, int decimals = 4) { return csvNumber(v, decimals); }

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& what) const {
    throwInput(source, "selection routine: " + what, "the project file is damaged or was not written by cropcloud");
  }
  double num(const json& j, const char* key, double dflt) const {
    if (!j.contains(key)) return dflt;
    if (!j.at(key).is_number() || !std::isfinite(j.at(key).get<double>()))
      fail(std::string("'") + key + "' is not a finite number");
    return j.at(key).get<double>();
  }
  size_t count(const json& j, const char* key, size_t dflt) const {
    const double v = num(j, key, double(dflt));
    if (v < 0 || v != std::floor(v) || v > double(std::numeric_limits<int>::max()))
      fail(std::string("'") + key + "' is not a whole number from 0 to " + std::to_string(std::numeric_limits<int>::max()));
    return static_cast<size_t>(v);
  }
  bool flag(const json& j, const char* key, bool dflt) const {
    if (!j.contains(key)) return dflt;
    if (!j.at(key).is_boolean()) fail(std::string("'") + key + "' is not true or false");
    return j.at(key).get<bool>();
  }
  std::string str(const json& j, const char* key) const {
    if (!j.contains(key)) return {};
    if (!j.at(key).is_string()) fail(std::string("'") + key + "' is not text");
    return j.at(key).get<std::string>();
  }
};

}  // namespace

std::string selectionRoutineToJson(const SelectionRoutine& r) {
  json j;
  j["outliers_k"] = r.outliers.k;
  j["outliers_std"] = r.outliers.stdMultiplier;
  j["outliers_spacing"] = r.outliers.spacingMultiple;
  j["heights"] = r.heights;
  j["ground_method"] = r.groundMethod;
  j["clustering"] = clusteringName(r.clustering);
  j["tolerance_m"] = r.euclidean.toleranceM;
  j["min_points"] = r.euclidean.minPoints;
  j["max_points"] = r.euclidean.maxPoints;
  j["k"] = r.kmeans.k;
  j["kmeans_use_z"] = r.kmeans.useZ;
  j["kmeans_seed"] = r.kmeans.seed;
  j["percentiles"] = r.percentiles;
  j["pot_height_m"] = r.potHeightM;
  j["canopy_min_height_m"] = r.canopyMinHeightM;
  j["compute_volume"] = r.computeVolume;
  return j.dump();
}

SelectionRoutine selectionRoutineFromJson(const std::string& text, const std::string& source) {
  const Reader rd{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    rd.fail(std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) rd.fail("not an object");
  SelectionRoutine r;
  const size_t outlierK = rd.count(j, "outliers_k", size_t(r.outliers.k));
  if (outlierK > 1000000) rd.fail("'outliers_k' is above a million neighbours");
  r.outliers.k = static_cast<int>(outlierK);
  r.outliers.stdMultiplier = rd.num(j, "outliers_std", r.outliers.stdMultiplier);
  if (r.outliers.stdMultiplier < 0) rd.fail("'outliers_std' is negative");
  // Absent in files from before the spacing rule: 0, seed 001's mean + sd rule they ran.
  r.outliers.spacingMultiple = rd.num(j, "outliers_spacing", r.outliers.spacingMultiple);
  if (r.outliers.spacingMultiple < 0) rd.fail("'outliers_spacing' is negative");
  r.heights = rd.flag(j, "heights", r.heights);
  r.groundMethod = rd.str(j, "ground_method");
  const std::string c = rd.str(j, "clustering");
  if (c == "euclidean") r.clustering = SelectionClustering::Euclidean;
  else if (c == "kmeans") r.clustering = SelectionClustering::KMeans;
  else if (!c.empty() && c != "none") rd.fail("unknown clustering '" + c + "'");
  r.euclidean.toleranceM = rd.num(j, "tolerance_m", r.euclidean.toleranceM);
  r.euclidean.minPoints = rd.count(j, "min_points", r.euclidean.minPoints);
  r.euclidean.maxPoints = rd.count(j, "max_points", r.euclidean.maxPoints);
  r.kmeans.k = static_cast<int>(rd.count(j, "k", 0));
  r.kmeans.useZ = rd.flag(j, "kmeans_use_z", r.kmeans.useZ);
  if (j.contains("kmeans_seed")) {
    if (!j["kmeans_seed"].is_number_unsigned()) rd.fail("'kmeans_seed' is not a whole number >= 0");
    r.kmeans.seed = j["kmeans_seed"].get<uint64_t>();
  }
  if (j.contains("percentiles")) {
    if (!j["percentiles"].is_array()) rd.fail("'percentiles' is not a list");
    r.percentiles.clear();
    for (const auto& p : j["percentiles"]) {
      if (!p.is_number() || !(p.get<double>() >= 0 && p.get<double>() <= 100))
        rd.fail("a percentile is not a number within 0..100");
      r.percentiles.push_back(p.get<double>());
    }
  }
  r.potHeightM = rd.num(j, "pot_height_m", r.potHeightM);
  r.canopyMinHeightM = rd.num(j, "canopy_min_height_m", r.canopyMinHeightM);
  r.computeVolume = rd.flag(j, "compute_volume", r.computeVolume);
  return r;
}

std::vector<double> selectionStatsPercentiles(const std::vector<NamedSelectionResult>& results) {
  std::set<double> ps;
  for (const auto& n : results)
    if (n.result && n.result->hasStats) ps.insert(n.result->stats.percentiles.begin(), n.result->stats.percentiles.end());
  return {ps.begin(), ps.end()};
}

std::string selectionStatsCsv(const std::vector<NamedSelectionResult>& results, const TableDigits& d) {
  const std::vector<double> ps = selectionStatsPercentiles(results);
  std::ostringstream os;
  os << "selection,n_points,ground,h_max,h_mean";
  for (double p : ps) os << ',' << percentileColumnName(p);
  os << '\n';
  for (const auto& n : results) {
    if (!n.result || !n.result->hasStats) continue;
    const HeightStats& s = n.result->stats;
    os << csvField(n.name) << ',' << s.count << ',' << csvField(n.result->groundName) << ',' << num(s.maxM, d.length)
       << ',' << num(s.meanM, d.length);
    for (double p : ps) {
      double v = NAN;
      for (size_t i = 0; i < s.percentiles.size(); ++i)
        if (s.percentiles[i] == p) v = s.valuesM[i];
      os << ',' << num(v, d.length);
    }
    os << '\n';
  }
  return os.str();
}

namespace {
// One plant's columns from plant_id on, as `plants` and the selection dock write them.
void plantColumns(std::ostream& os, size_t id, const PlantTraits& t, const Eigen::Vector3d& at, const TableDigits& d) {
  os << id << ',' << num(at.x(), d.coordinate) << ',' << num(at.y(), d.coordinate) << ','
     << num(t.position.z(), d.coordinate) << ',' << t.points << ',' << num(t.heightM, d.length) << ','
     << num(t.crownWidthM, d.length) << ',' << num(t.crownAreaM2, d.area) << ',' << num(t.hullVolumeM3, d.volume)
     << '\n';
}
}  // namespace

std::string selectionPlantsCsv(const std::vector<NamedSelectionResult>& results, const TableDigits& d) {
  std::ostringstream os;
  os << "selection,plant_id,x,y,z,n_points,height,crown_width,crown_area,hull_volume\n";
  for (const auto& n : results) {
    if (!n.result) continue;
    for (size_t k = 0; k < n.result->traits.size(); ++k) {
      os << csvField(n.name) << ',';
      plantColumns(os, k + 1, n.result->traits[k], n.result->traits[k].position, d);
    }
  }
  return os.str();
}

std::string plantsCsv(const PlantDetection& found, const TableDigits& d) {
  std::ostringstream os;
  os << "plant_id,x,y,z,n_points,height,crown_width,crown_area,hull_volume\n";
  for (size_t k = 0; k < found.traits.size(); ++k)
    plantColumns(os, k + 1, found.traits[k], found.stems.empty() ? found.traits[k].position : found.stems[k], d);
  return os.str();
}

}  // namespace cc
