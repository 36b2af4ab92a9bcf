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

// Local coordinates are floats, so bounds carry float noise below 0.1 mm at field extents; round it away so
// the figures read like the file header's.
double tidy(double v) { return std::round(v * 1e4) / 1e4; }

nlohmann::json describe(const Map& m) {
  nlohmann::json j;
  const Bounds b = originalBounds(m);
  j["file"] = m.sourcePath;
  j["points"] = static_cast<uint64_t>(m.size());
  j["dropped_invalid"] = m.droppedInvalid;
  if (b.valid)
    j["bounds"] = {{"min", {tidy(b.min.x()), tidy(b.min.y()), tidy(b.min.z())}},
                   {"max", {tidy(b.max.x()), tidy(b.max.y()), tidy(b.max.z())}}};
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
  j["attributes"] = m.attributeNames();
  nlohmann::json cls = nlohmann::json::object();
  if (m.hasClassification()) {
    std::map<int, uint64_t> counts;
    for (uint8_t c : m.classification) ++counts[c];
    for (const auto& [c, n] : counts) cls[std::to_string(c)] = n;
  }
  j["classification"] = cls;
  j["crs"] = m.crs.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.crs);
  return j;
}

void printText(const nlohmann::json& j) {
  std::cout << "file:            " << j["file"].get<std::string>() << "\n";
  std::cout << "format:          " << j["format"].get<std::string>();
  if (!j["version"].is_null())
    std::cout << " " << j["version"].get<std::string>() << ", point format " << j["point_format"].get<int>();
  std::cout << "\npoints:          " << j["points"].get<uint64_t>() << "\n";
  if (j["dropped_invalid"].get<uint64_t>() > 0)
    std::cout << "dropped (NaN/Inf): " << j["dropped_invalid"].get<uint64_t>() << "\n";
  if (!j["bounds"].is_null()) {
    const auto& mn = j["bounds"]["min"];
    const auto& mx = j["bounds"]["max"];
    char line[256];
    std::snprintf(line, sizeof line, "bounds min:      %.3f %.3f %.3f\nbounds max:      %.3f %.3f %.3f\n",
                  mn[0].get<double>(), mn[1].get<double>(), mn[2].get<double>(), mx[0].get<double>(),
                  mx[1].get<double>(), mx[2].get<double>());
    std::cout << line;
  }
  std::cout << "offset:          " << j["offset"][0] << " " << j["offset"][1] << " " << j["offset"][2] << "\n";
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
  cmd->add_option("MAP", *path, "Point-cloud file")->required();
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([&run, path, json] {
    run = [path, json] {
      StderrProgress progress;
      const Map m = readMap(*path, progress);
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
