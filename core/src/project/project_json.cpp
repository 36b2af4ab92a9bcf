// The .cropcloud file: nlohmann-json with a schema_version; every number is checked to be finite on read.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/io.h"
#include "cropcloud/ground.h"
#include "cropcloud/project.h"
#include "cropcloud/units.h"

namespace cc {
namespace {
using nlohmann::json;

const char* modeName(ZRef::Mode m) {
  switch (m) {
    case ZRef::Mode::Level: return "level";
    case ZRef::Mode::Points: return "points";
    case ZRef::Mode::Ground: return "ground";
    case ZRef::Mode::None: break;
  }
  return "none";
}

json vec2(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }
json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec2List(const std::vector<Eigen::Vector2d>& vs) {
  json a = json::array();
  for (const auto& v : vs) a.push_back(vec2(v));
  return a;
}

// Reading helpers: each names the field that is wrong so the dialog can say it.
struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& what) const {
    throwInput(source, what, "the project file is damaged or was not written by cropcloud");
  }
  double num(const json& j, const std::string& field) const {
    if (!j.is_number()) fail("'" + field + "' is not a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail("'" + field + "' is not finite");
    return v;
  }
  const json& at(const json& j, const char* key) const {
    if (!j.is_object() || !j.contains(key)) fail(std::string("missing '") + key + "'");
    return j.at(key);
  }
  std::string str(const json& j, const char* key, const std::string& dflt = {}) const {
    if (!j.contains(key)) return dflt;
    if (!j.at(key).is_string()) fail(std::string("'") + key + "' is not text");
    return j.at(key).get<std::string>();
  }
  bool flag(const json& j, const char* key) const {
    if (!j.contains(key)) return false;
    if (!j.at(key).is_boolean()) fail(std::string("'") + key + "' is not true or false");
    return j.at(key).get<bool>();
  }
  const json& array(const json& j, const char* key) const {
    static const json empty = json::array();
    if (!j.contains(key)) return empty;
    if (!j.at(key).is_array()) fail(std::string("'") + key + "' is not a list");
    return j.at(key);
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vec(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != N) fail("'" + field + "' is not a list of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = num(j[i], field);
    return v;
  }
  std::vector<Eigen::Vector2d> vec2s(const json& j, const std::string& field) const {
    if (!j.is_array()) fail("'" + field + "' is not a list");
    std::vector<Eigen::Vector2d> out;
    for (const auto& e : j) out.push_back(vec<2>(e, field));
    return out;
  }
};

ZRef readZRef(const Reader& r, const json& j) {
  ZRef z;
  const std::string mode = r.str(j, "mode", "none");
  if (mode == "level") {
    z.mode = ZRef::Mode::Level;
    z.levelZ = r.num(r.at(j, "level_z"), "zref.level_z");
  } else if (mode == "points") {
    z.mode = ZRef::Mode::Points;
    for (const auto& p : r.array(j, "points")) z.points.push_back(r.vec<3>(p, "zref.points"));
    if (z.points.empty()) r.fail("zref mode 'points' without points");
  } else if (mode == "ground") {
    z.mode = ZRef::Mode::Ground;
    z.groundMethod = r.str(j, "ground_method");
  } else if (mode != "none") {
    r.fail("unknown zref mode '" + mode + "'");
  }
  return z;
}

// Added after schema 1 shipped: every key is optional, so older files load unchanged.
void readGrowth(const Reader& r, const json& j, Project& p) {
  for (const auto& d : r.array(j, "map_dates")) {
    if (!d.is_string()) r.fail("'map_dates' holds something that is not text");
    const std::string text = d.get<std::string>();
    try {
      p.mapDates.push_back(text.empty() ? text : parseIsoDate(text, "map_dates"));
    } catch (const Error& e) {
      r.fail("'map_dates': " + e.problem());
    }
  }
  if (p.mapDates.size() > p.mapPaths.size())
    r.fail("'map_dates' has " + std::to_string(p.mapDates.size()) + " dates for " +
           std::to_string(p.mapPaths.size()) + " maps");
  if (!p.mapDates.empty()) p.mapDates.resize(p.mapPaths.size());
  if (j.contains("growth_region")) p.growthRegion = r.vec2s(j["growth_region"], "growth_region");
  if (!p.growthRegion.empty() && p.growthRegion.size() < 3) r.fail("'growth_region' has fewer than 3 vertices");
  // null marks a map measured by LiDAR only (JSON has no NaN).
  for (const auto& h : r.array(j, "map_hand_heights_m")) {
    const double v = h.is_null() ? std::numeric_limits<double>::quiet_NaN() : r.num(h, "map_hand_heights_m");
    if (v < 0) r.fail("'map_hand_heights_m' holds a negative height");
    p.mapHandHeightsM.push_back(v);
  }
  if (p.mapHandHeightsM.size() > p.mapPaths.size())
    r.fail("'map_hand_heights_m' has " + std::to_string(p.mapHandHeightsM.size()) + " heights for " +
           std::to_string(p.mapPaths.size()) + " maps");
  if (!p.mapHandHeightsM.empty()) p.mapHandHeightsM.resize(p.mapPaths.size(), std::numeric_limits<double>::quiet_NaN());
  // A map's alignment: 4 rows of 4 numbers, a rotation plus a translation; null = used as flown.
  for (const auto& t : r.array(j, "map_transforms")) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (!t.is_null()) {
      if (!t.is_array() || t.size() != 4) r.fail("'map_transforms' holds something that is not 4 rows");
      for (int row = 0; row < 4; ++row) m.row(row) = r.vec<4>(t[size_t(row)], "map_transforms").transpose();
      const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
      const bool rotation = (rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6 &&
                            rot.determinant() > 0;
      if (!rotation || m.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
        r.fail("'map_transforms' holds a matrix that is not a rotation plus a translation");
    }
    p.mapTransforms.push_back(m);
  }
  if (p.mapTransforms.size() > p.mapPaths.size())
    r.fail("'map_transforms' has " + std::to_string(p.mapTransforms.size()) + " transforms for " +
           std::to_string(p.mapPaths.size()) + " maps");
  if (!p.mapTransforms.empty()) p.mapTransforms.resize(p.mapPaths.size(), Eigen::Matrix4d::Identity());
}

}  // namespace

std::string projectToJson(const Project& p) {
  json j;
  const bool units = std::any_of(p.mapUnits.begin(), p.mapUnits.end(), [](const std::string& u) { return !u.empty(); });
  const bool fieldGround = p.fieldGround != Project{}.fieldGround;
  j["schema_version"] = fieldGround ? 3 : units ? 2 : 1;
  j["maps"] = p.mapPaths;
  if (units) j["map_units"] = p.mapUnits;
  j["offset"] = vec3(p.offset);
  json z = {{"mode", modeName(p.zref.mode)}};
  if (p.zref.mode == ZRef::Mode::Level) z["level_z"] = p.zref.levelZ;
  if (p.zref.mode == ZRef::Mode::Points) {
    z["points"] = json::array();
    for (const auto& q : p.zref.points) z["points"].push_back(vec3(q));
  }
  if (p.zref.mode == ZRef::Mode::Ground) z["ground_method"] = p.zref.groundMethod;
  j["zref"] = z;
  j["trees"] = json::array();
  for (const auto& t : p.trees)
  {
    json tj = {{"furrow", t.furrow}, {"centre", vec2(t.centre)}, {"radius_m", t.radiusM}};
    // Written only when set, so projects without notes stay as they were.
    if (!t.note.empty()) tj["note"] = t.note;
    if (t.flagged) tj["flagged"] = true;
    j["trees"].push_back(tj);
  }
  j["active_furrow"] = p.activeFurrow;
  if (!p.plotGridJson.empty()) j["plot_grid"] = json::parse(p.plotGridJson);
  j["selections"] = json::array();
  for (const auto& s : p.selections) {
    json sel = {{"name", s.name}, {"polygon", vec2List(s.polygon)}};
    if (s.routine.any()) sel["routine"] = json::parse(selectionRoutineToJson(s.routine));
    j["selections"].push_back(sel);
  }
  j["annotations"] = json::array();
  for (const auto& a : p.annotations)
    j["annotations"].push_back(
        {{"kind", a.kind}, {"label", a.label}, {"note", a.note}, {"vertices", vec2List(a.vertices)}});
  j["plot_notes"] = json::object();
  for (const auto& [id, n] : p.plotNotes)
    if (!n.empty()) j["plot_notes"][id] = {{"note", n.note}, {"flagged", n.flagged}};
  j["parameters"] = p.parameters;
  if (fieldGround) j["field_ground"] = p.fieldGround;
  if (!p.mapDates.empty()) j["map_dates"] = p.mapDates;
  if (!p.growthRegion.empty()) j["growth_region"] = vec2List(p.growthRegion);
  if (std::any_of(p.mapHandHeightsM.begin(), p.mapHandHeightsM.end(), [](double h) { return std::isfinite(h); })) {
    json hand = json::array();
    for (double h : p.mapHandHeightsM) hand.push_back(std::isfinite(h) ? json(h) : json(nullptr));
    j["map_hand_heights_m"] = hand;
  }
  const auto moved = [](const Eigen::Matrix4d& t) { return t != Eigen::Matrix4d::Identity(); };
  if (std::any_of(p.mapTransforms.begin(), p.mapTransforms.end(), moved)) {
    json all = json::array();
    for (const Eigen::Matrix4d& t : p.mapTransforms) {
      if (t == Eigen::Matrix4d::Identity()) {
        all.push_back(nullptr);
        continue;
      }
      json rows = json::array();
      for (int row = 0; row < 4; ++row) rows.push_back({t(row, 0), t(row, 1), t(row, 2), t(row, 3)});
      all.push_back(rows);
    }
    j["map_transforms"] = all;
  }
  // Dumped with full double precision by nlohmann (round-trip), so UTM coordinates keep their millimetres.
  return j.dump(2) + "\n";
}

Project projectFromJson(const std::string& text, const std::string& source) {
  const Reader r{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and out_of_range for a number too large for a double
    r.fail(std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) r.fail("not a cropcloud project (the top level is not an object)");
  const json& version = r.at(j, "schema_version");
  if (!version.is_number_integer()) r.fail("'schema_version' is not an integer");
  if (!version.is_number_unsigned() || version.get<uint64_t>() > uint64_t(Project::kSchemaVersion) ||
      version.get<uint64_t>() < 1)
    throwInput(source, "schema_version " + version.dump() + " is not supported",
               "this cropcloud reads versions up to " + std::to_string(Project::kSchemaVersion));
  Project p;
  for (const auto& m : r.array(j, "maps")) {
    if (!m.is_string()) r.fail("'maps' holds something that is not a path");
    p.mapPaths.push_back(m.get<std::string>());
  }
  for (const auto& u : r.array(j, "map_units")) {
    if (!u.is_string()) r.fail("'map_units' holds something that is not text");
    const std::string name = u.get<std::string>();
    if (!name.empty() && std::find(declarableUnitNames().begin(), declarableUnitNames().end(), name) ==
                             declarableUnitNames().end())
      r.fail("'map_units' holds '" + name + "', not one of mm, cm, m, ft, us-ft");
    p.mapUnits.push_back(name);
  }
  if (p.mapUnits.size() > p.mapPaths.size())
    r.fail("'map_units' has " + std::to_string(p.mapUnits.size()) + " units for " + std::to_string(p.mapPaths.size()) +
           " maps");
  if (!p.mapUnits.empty()) p.mapUnits.resize(p.mapPaths.size());
  if (j.contains("offset")) p.offset = r.vec<3>(j["offset"], "offset");
  if (j.contains("zref")) p.zref = readZRef(r, j["zref"]);
  for (const auto& t : r.array(j, "trees")) {
    TreeMark m;
    const double furrow = r.num(r.at(t, "furrow"), "trees.furrow");
    if (furrow < 1 || furrow != std::floor(furrow) || furrow > std::numeric_limits<int>::max())
      r.fail("a tree's furrow is not a positive whole number");
    m.furrow = static_cast<int>(furrow);
    m.centre = r.vec<2>(r.at(t, "centre"), "trees.centre");
    m.radiusM = r.num(r.at(t, "radius_m"), "trees.radius_m");
    if (m.radiusM <= 0) r.fail("a tree's radius_m is not positive");
    m.note = r.str(t, "note");
    m.flagged = r.flag(t, "flagged");
    p.trees.push_back(m);
  }
  if (j.contains("active_furrow")) {
    const double f = r.num(j["active_furrow"], "active_furrow");
    if (f < 1 || f != std::floor(f) || f > std::numeric_limits<int>::max())
      r.fail("'active_furrow' is not a positive whole number");
    p.activeFurrow = static_cast<int>(f);
  }
  if (j.contains("plot_grid") && !j["plot_grid"].is_null()) p.plotGridJson = j["plot_grid"].dump();
  for (const auto& s : r.array(j, "selections")) {
    p.selections.push_back({r.str(s, "name"), r.vec2s(r.at(s, "polygon"), "selections.polygon"), {}});
    // Files written before selections carried a routine have none: the default (nothing run) applies.
    if (s.contains("routine")) p.selections.back().routine = selectionRoutineFromJson(s["routine"].dump(), source);
  }
  for (const auto& a : r.array(j, "annotations")) {
    Annotation an;
    an.kind = r.str(a, "kind", "marker");
    an.label = r.str(a, "label");
    an.note = r.str(a, "note");
    an.vertices = r.vec2s(r.at(a, "vertices"), "annotations.vertices");
    if (an.kind != "marker" && an.kind != "polygon") r.fail("unknown annotation kind '" + an.kind + "'");
    if (an.kind == "marker" ? an.vertices.size() != 1 : an.vertices.size() < 3)
      r.fail("an annotation " + an.kind + " has " + std::to_string(an.vertices.size()) + " vertices");
    p.annotations.push_back(an);
  }
  if (j.contains("plot_notes")) {
    if (!j["plot_notes"].is_object()) r.fail("'plot_notes' is not an object");
    for (const auto& [id, n] : j["plot_notes"].items()) {
      ItemNote note{r.str(n, "note"), r.flag(n, "flagged")};
      if (!note.empty()) p.plotNotes[id] = note;
    }
  }
  if (j.contains("field_ground")) {
    const std::vector<std::string> names = groundMethodNames();
    if (!j["field_ground"].is_string() ||
        std::find(names.begin(), names.end(), j["field_ground"].get<std::string>()) == names.end())
      r.fail("'field_ground' is not a ground method name");
    p.fieldGround = j["field_ground"].get<std::string>();
  }
  if (j.contains("parameters")) {
    if (!j["parameters"].is_object()) r.fail("'parameters' is not an object");
    for (const auto& [k, v] : j["parameters"].items()) p.parameters[k] = r.num(v, "parameters." + k);
  }
  readGrowth(r, j, p);
  return p;
}

void saveProject(const Project& project, const std::string& path) {
  const std::string text = projectToJson(project);
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throwProcessing(path, "could not write the project file");
  });
}

Project loadProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the project file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return projectFromJson(ss.str(), path);
}

std::vector<int> treeNumbers(const std::vector<TreeMark>& trees) {
  std::map<int, int> count;
  std::vector<int> out;
  out.reserve(trees.size());
  for (const auto& t : trees) out.push_back(++count[t.furrow]);
  return out;
}

}  // namespace cc
