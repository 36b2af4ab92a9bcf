// cropcloud-cli filter IN OUT [--outliers K,SIGMA] [--radius-outliers R,N] [--voxel S]
//   [--crop XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX | --crop XMIN,YMIN,XMAX,YMAX] [--drop-classes C1,C2,...]
// The core's point filters on any readable map, written by extension (LAS, LAZ, PCD, PLY, CSV/XYZ): statistical
// outlier removal (seed 001), radius outlier removal (seed 004), voxel grid centroids (seed 000), an
// axis-aligned crop box in original coordinates (four numbers: XY only, all heights) and dropping LAS
// classification codes (--drop-classes 2: the soil out, for a soil-free scan as phenotyping platforms export
// them). Steps run in the order they are given, each may be repeated, and each prints how many points it
// removed. A step that would leave no point is refused (exit 3) and nothing is written.
#include <cmath>
#include <iostream>
#include <map>

#include "cli/common.h"
#include "cli/filter_options.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

CropBoxParams parseCrop(const std::string& text, const Map& m) {
  const std::vector<double> v = parseNumberList(text, "--crop");
  if (v.size() != 4 && v.size() != 6)
    throwUsage("--crop", "'" + text + "' is neither XMIN,YMIN,XMAX,YMAX nor XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX");
  const bool xy = v.size() == 4;
  const Eigen::Vector3d lo(v[0], v[1], xy ? 0 : v[2]), hi(v[xy ? 2 : 3], v[xy ? 3 : 4], xy ? 0 : v[5]);
  if ((hi - lo).minCoeff() < 0) throwUsage("--crop", "the box's maximum is below its minimum in '" + text + "'");
  return axisAlignedBox(lo - m.offset, hi - m.offset, xy);
}

// "2" or "2,7": LAS classification codes, each a whole number 0-255.
std::vector<bool> parseClasses(const std::string& text) {
  std::vector<bool> drop(256, false);
  for (double v : parseNumberList(text, "--drop-classes")) {
    if (!(v >= 0 && v <= 255 && v == std::floor(v)))
      throwUsage("--drop-classes", "'" + text + "' holds a value that is not a LAS class code (0-255)",
                 "give whole numbers, e.g. 2 (ground) or 2,7 (ground and low noise)");
    drop[size_t(v)] = true;
  }
  return drop;
}

Indices keepClasses(const Map& m, const std::vector<bool>& drop, const std::string& path) {
  if (!m.hasClassification())
    throwInput(path, "the map holds no classification, so --drop-classes has nothing to go by",
               "use a LAS/LAZ file with classes (cropcloud-cli info lists them), or --crop");
  Indices kept;
  for (uint32_t i = 0; i < m.size(); ++i)
    if (!drop[m.classification[i]]) kept.push_back(i);
  return kept;
}

double parseVoxel(const std::string& text) {
  const std::vector<double> v = parseNumberList(text, "--voxel");
  if (v.size() != 1 || !(v[0] > 0)) throwUsage("--voxel", "the voxel edge must be one number > 0 (map units)");
  return v[0];
}

}  // namespace

void addFilter(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "filter", "Remove outliers, voxel down-sample or crop a map, steps in the order given (format by extension)");
  struct Opts {
    std::string in, out, units;
    std::vector<std::string> outliers, radius, voxel, crop, classes;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("IN", o->in, "Input map")->required();
  cmd->add_option("OUT", o->out, "Output map (.las .laz .pcd .ply .csv .xyz)")->required();
  auto step = [&](const char* name, std::vector<std::string>& into, const char* help) {
    return cmd->add_option(name, into, help)->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  CLI::Option* sor = step("--outliers", o->outliers,
                          "Statistical outlier removal: mean distance to K neighbours above the mean + SIGMA sd "
                          "(seed 001), e.g. 20,2, or above M x its median (K,Mx: isolated strays only), e.g. 3,4x");
  CLI::Option* ror = step("--radius-outliers", o->radius,
                          "Radius outlier removal: fewer than N other points within R (seed 004), e.g. 0.04,15");
  CLI::Option* vox = step("--voxel", o->voxel, "Voxel grid: one centroid per S x S x S voxel (map units)");
  CLI::Option* crop = step("--crop", o->crop,
                           "Keep the points inside XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX (original coordinates; "
                           "XMIN,YMIN,XMAX,YMAX: all heights)");
  CLI::Option* cls = step("--drop-classes", o->classes,
                          "Drop the points of these LAS classification codes, e.g. 2 (ground: a soil-free scan) "
                          "or 2,7");
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o, cmd, sor, ror, vox, crop, cls] {
    // The steps in the order given: CLI11 records every option value in parse order.
    std::vector<std::pair<CLI::Option*, std::string>> steps;
    std::map<CLI::Option*, size_t> used;
    for (CLI::Option* opt : cmd->parse_order())
      if (opt == sor || opt == ror || opt == vox || opt == crop || opt == cls)
        steps.emplace_back(opt, opt->results().at(used[opt]++));
    run = [o, steps, sor, ror, vox, cls] {
      StderrProgress progress;
      if (steps.empty())
        throwUsage("filter", "no filter step given",
                   "give --outliers, --radius-outliers, --voxel, --crop or --drop-classes (or use convert to "
                   "change the format)");
      // Every option is parsed before the map is read, so a typo costs nothing.
      for (const auto& [opt, text] : steps) {
        if (opt == sor && parseOutlierOption(text, "--outliers").k == 0)
          throwUsage("--outliers", "'" + text + "' switches the step off", "give K,SIGMA or K,Mx, e.g. 20,2 or 3,4x");
        if (opt == ror) parseRadiusOutlierOption(text, "--radius-outliers");
        if (opt == vox) parseVoxel(text);
        if (opt == cls) parseClasses(text);
      }
      Map m = readMapIn(o->in, o->units, progress);
      if (m.empty()) throwInput(o->in, "the map holds no points");
      for (const auto& [opt, text] : steps) {
        const size_t before = m.size();
        std::string what;
        if (opt == sor) {
          const StatisticalOutlierParams p = parseOutlierOption(text, "--outliers");
          if (size_t(p.k) >= m.size())
            throwUsage(
                "--outliers",
                "K = " + std::to_string(p.k) + " neighbours but only " + std::to_string(m.size()) + " points are left",
                "give a smaller K");
          m = m.subset(statisticalOutlierRemoval(m, allIndices(m), p, progress));
          what = "statistical outliers " + text;
        } else if (opt == ror) {
          m = m.subset(
              radiusOutlierRemoval(m, allIndices(m), parseRadiusOutlierOption(text, "--radius-outliers"), progress));
          what = "radius outliers " + text;
        } else if (opt == vox) {
          m = voxelGrid(m, VoxelGridParams{parseVoxel(text)}, progress);
          what = "voxel " + text;
        } else if (opt == cls) {
          m = m.subset(keepClasses(m, parseClasses(text), o->in));
          what = "drop classes " + text;
        } else {
          m = m.subset(cropBox(m, allIndices(m), parseCrop(text, m)));
          what = "crop " + text;
        }
        std::cerr << what << ": removed " << before - m.size() << " of " << before << " points, " << m.size()
                  << " left\n";
        if (m.empty())
          throwProcessing("filter", "the step '" + what + "' left no point; nothing was written",
                          "check the step's values against the map (cropcloud-cli info)");
      }
      writeMapOut(m, o->out, progress);
      std::cerr << "wrote " << m.size() << " points to " << o->out << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
