// cropcloud-cli info MAP [--json]: what a map holds, in its original frame.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

// Local coordinates are floats: a bound is printed with the fewest decimals (3 to 9) that still read back to the
// float the map holds, as the CSV writer does, so float noise goes and a plant scan's 0.01 mm stay.
double tidy(float local, double offset) {
  const double v = double(local) + offset;
  for (int decimals = 3; decimals <= 9; ++decimals) {
    const double p = std::pow(10.0, decimals);
    const double r = std::round(v * p) / p;
    if (static_cast<float>(r - offset) == local) return r;
  }
  return v;
}

nlohmann::json describe(const Map& m) {
  nlohmann::json j;
  const Bounds b = localBounds(m);
  j["file"] = m.sourcePath;
  j["points"] = static_cast<uint64_t>(m.size());
  j["dropped_invalid"] = m.droppedInvalid;
  if (b.valid)
    j["bounds"] = {{"min", {tidy(float(b.min.x()), m.offset.x()), tidy(float(b.min.y()), m.offset.y()),
                            tidy(float(b.min.z()), m.offset.z())}},
                   {"max", {tidy(float(b.max.x()), m.offset.x()), tidy(float(b.max.y()), m.offset.y()),
                            tidy(float(b.max.z()), m.offset.z())}}};
  else
    j["bounds"] = nullptr;
  j["offset"] = {m.offset.x(), m.offset.y(), m.offset.z()};
  j["format"] = m.format;
  if (m.format == "las") {
    j["version"] = std::to_string(m.lasVersionMajor) + "." + std::to_string(m.lasVersionMinor);
    j["point_format"] = m.lasPointFormat;
  } else {
    j["version"] = nullptr;
    j["point_format"] = nullptr;
  }
  if (m.lazCompressor) {
    j["laz"] = {{"compressor", m.lazCompressor},
                {"chunk_size", m.lazChunkSize == 0xFFFFFFFFu ? nlohmann::json("variable") : nlohmann::json(m.lazChunkSize)},
                {"description", m.lasCompression}};
  } else {
    j["laz"] = nullptr;
  }
  j["attributes"] = m.attributeNames();
  nlohmann::json cls = nlohmann::json::object();
  if (m.hasClassification()) {
    std::map<int, uint64_t> counts;
    for (uint8_t c : m.classification) ++counts[c];
    for (const auto& [c, n] : counts) cls[std::to_string(c)] = n;
  }
  j["classification"] = cls;
  j["crs"] = m.crs.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.crs);
  // The file's unit, where it came from, and the unit bounds and offset are given in (metres once converted).
  const MapUnitInfo u = mapUnitInfo(m);
  j["unit"] = {{"file", u.fileUnit.symbol}, {"name", u.fileUnit.name}, {"metres", u.fileUnit.metres},
               {"source", u.source}, {"coordinates", u.heldSymbol}};
  if (m.lasScale.minCoeff() > 0) j["las_scale"] = {m.lasScale.x(), m.lasScale.y(), m.lasScale.z()};
  return j;
}

void printText(const nlohmann::json& j) {
  std::cout << "file:            " << j["file"].get<std::string>() << "\n";
  std::cout << "format:          " << j["format"].get<std::string>();
  if (!j["version"].is_null())
    std::cout << " " << j["version"].get<std::string>() << ", point format " << j["point_format"].get<int>();
  if (!j["laz"].is_null()) std::cout << " (" << j["laz"]["description"].get<std::string>() << ")";
  std::cout << "\npoints:          " << j["points"].get<uint64_t>() << "\n";
  if (j["dropped_invalid"].get<uint64_t>() > 0)
    std::cout << "dropped (NaN/Inf): " << j["dropped_invalid"].get<uint64_t>() << "\n";
  if (!j["bounds"].is_null()) {
    const auto& mn = j["bounds"]["min"];
    const auto& mx = j["bounds"]["max"];
    std::cout << "bounds min:      " << exact(mn[0]) << " " << exact(mn[1]) << " " << exact(mn[2]) << "\n"
              << "bounds max:      " << exact(mx[0]) << " " << exact(mx[1]) << " " << exact(mx[2]) << "\n";
  }
  std::cout << "offset:          " << j["offset"][0] << " " << j["offset"][1] << " " << j["offset"][2] << "\n";
  const auto& u = j["unit"];
  const std::string source = u["source"].get<std::string>();
  std::cout << "unit:            " << u["name"].get<std::string>() << " ("
            << (source == "crs" ? "from the CRS" : source == "declared" ? "declared with --units" : "assumed: nothing says")
            << ")";
  if (u["coordinates"] != u["file"]) std::cout << ", converted to " << u["coordinates"].get<std::string>();
  std::cout << "\n";
  std::cout << "attributes:      ";
  for (const auto& a : j["attributes"]) std::cout << a.get<std::string>() << " ";
  std::cout << "\n";
  if (!j["classification"].empty()) {
    std::cout << "classification: ";
    for (const auto& [c, n] : j["classification"].items()) std::cout << " " << c << ":" << n;
    std::cout << "\n";
  }
  std::cout << "crs:             " << (j["crs"].is_null() ? "unknown" : j["crs"].get<std::string>().substr(0, 120))
            << "\n";
}

}  // namespace

void addInfo(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("info", "Describe a map: point count, bounds, offset, attributes, CRS");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto units = std::make_shared<std::string>();
  cmd->add_option("MAP", *path, "Point-cloud file")->required();
  cmd->add_flag("--json", *json, "Print one JSON object");
  addUnitsOption(*cmd, *units);
  cmd->callback([&run, path, json, units] {
    run = [path, json, units] {
      StderrProgress progress;
      const Map m = readMapIn(*path, *units, progress);
      const nlohmann::json j = describe(m);
      if (*json)
        std::cout << j.dump(2) << "\n";
      else
        printText(j);
      return kOk;
    };
  });
}

}  // namespace cc::cli
