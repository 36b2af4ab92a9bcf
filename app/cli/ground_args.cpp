#include "cli/ground_args.h"

#include <iostream>

#include "cropcloud/error.h"
#include "cropcloud/eval.h"
#include "cropcloud/ground_quality.h"

namespace cc::cli {

void addGroundArgs(CLI::App& cmd, GroundArgs& a, const std::string& groundHelp) {
  std::string names;
  for (const auto& n : groundMethodNames()) names += (names.empty() ? "" : ", ") + n;
  a.methodOption = cmd.add_option("--ground", a.method, groundHelp + ": " + names)->capture_default_str();
  a.zrefOption = cmd.add_option("--zref", a.zref,
                                "The soil is the level z = Z (original frame, map units): for scans without soil, "
                                "e.g. a segmented plant standing at z = 0");
  a.zrefPointsOption = cmd.add_option("--zref-points", a.zrefPoints,
                                      "CSV with x,y,z of picked soil points (original frame): least-squares plane "
                                      "through 3 or more, level through the mean of 1 or 2 (seed 002's z_ref)");
  a.zrefOption->excludes(a.zrefPointsOption)->excludes(a.methodOption);
  a.zrefPointsOption->excludes(a.methodOption);
}

ZRef zrefOf(const GroundArgs& a) {
  ZRef z;
  if (a.level()) {
    if (!std::isfinite(a.zref)) throwUsage("--zref", "the level must be a finite number");
    z.mode = ZRef::Mode::Level;
    z.levelZ = a.zref;
    return z;
  }
  if (a.picks()) {
    const CsvTable t = readCsvTable(a.zrefPoints);
    const size_t cx = t.column("x"), cy = t.column("y"), cz = t.column("z");
    for (size_t r = 0; r < t.rows.size(); ++r) {
      Eigen::Vector3d p;
      const size_t cols[3] = {cx, cy, cz};
      for (int k = 0; k < 3; ++k)
        if (!parseNumber(t.rows[r][cols[k]], p[k]))
          throwInput(a.zrefPoints, "row " + std::to_string(r + 2) + ": " + t.header[cols[k]] + " '" +
                                       t.rows[r][cols[k]] + "' is not a number");
      z.points.push_back(p);
    }
    if (z.points.empty()) throwInput(a.zrefPoints, "no z-ref points", "give one x,y,z row per picked soil point");
    z.mode = ZRef::Mode::Points;
    return z;
  }
  z.mode = ZRef::Mode::Ground;
  z.groundMethod = a.method;
  return z;
}

GroundModel groundForHeights(const Map& m, const GroundArgs& a, const std::string& context, Progress& progress,
                             const Indices& idx) {
  std::vector<std::string> notes;
  const ZRef z = zrefOf(a);
  GroundModel g;
  try {
    g = cc::groundForHeights(m, idx.empty() ? allIndices(m) : idx, z, a.method, context, &notes, progress);
  } catch (const Error& e) {
    // Collinear or otherwise unusable picks: the file is the input at fault.
    if (z.mode == ZRef::Mode::Points && e.kind() == ErrorKind::Processing)
      throwInput(a.zrefPoints, e.problem(), "pick soil points around the plants, not on one line");
    throw;
  }
  for (const auto& n : notes) std::cerr << "note: " << n << "\n";
  return g;
}

}  // namespace cc::cli
