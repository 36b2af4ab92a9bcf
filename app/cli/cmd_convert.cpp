// cropcloud-cli convert IN OUT [--recentre] [--crop XMIN YMIN XMAX YMAX] [--voxel S] [--units U]: change format (by
// extension), optionally crop (original-frame XY box, all heights) and voxel down-sample, keeping original
// coordinates. LAS/LAZ to LAS/LAZ without --voxel is a record pass-through (copyLasRecords): --crop keeps whole
// records and --recentre moves the header's offsets, so every integer and attribute stays as the file had it.
// Through a map (other formats, --voxel, --units), LAS/LAZ outputs keep the source's LAS grid or get one fine enough
// for the points (lasQuantizationFor); the scale used is printed.
#include <cmath>
#include <iostream>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

// The recentre shift: the bounds' centre rounded to 1 mm (a short decimal that round-trips when printed).
Eigen::Vector3d centreOf(const Bounds& b) { return (0.5 * (b.min + b.max) * 1000.0).array().round() / 1000.0; }

void printShift(const Eigen::Vector3d& c) {
  std::cout << "recentred: subtracted " << exact(c.x()) << " " << exact(c.y()) << " " << exact(c.z())
            << " (add it back for original coordinates)\n";
}

std::string origin(const LasQuantization& q, const std::string& unit) {
  switch (q.origin) {
    case LasQuantization::Origin::Source: return "kept from the source LAS";
    case LasQuantization::Origin::Requested: return "requested";
    case LasQuantization::Origin::Chosen: break;
  }
  if (!std::isfinite(q.medianSpacing)) return "chosen: 1 mm (fewer than two distinct points)";
  return "chosen: at most 1 mm, error below 1 % of the median point spacing " + exact(q.medianSpacing) + " " + unit +
         (q.mergedPoints ? "" : ", no two distinct points merged");
}

}  // namespace

void addConvert(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("convert", "Convert between LAS, LAZ, PCD, PLY and CSV/XYZ (format by extension; LAS/LAZ to LAS/LAZ keeps the records)");
  struct Opts {
    std::string in, out, units;
    bool recentre = false;
    double voxel = 0;
    std::vector<double> crop;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("IN", o->in, "Input map")->required();
  cmd->add_option("OUT", o->out, "Output map (.las .laz .pcd .ply .csv .xyz)")->required();
  cmd->add_flag("--recentre", o->recentre,
                "Write coordinates relative to the cloud's centre (rounded to 1 mm); the shift is printed in full so "
                "results map back");
  cmd->add_option("--crop", o->crop, "Keep points inside this XY box (original coordinates, all heights)")
      ->expected(4);
  cmd->add_option("--voxel", o->voxel, "Voxel grid down-sampling: one centroid per S x S x S voxel (map units)");
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      if (!o->crop.empty() && (o->crop[2] < o->crop[0] || o->crop[3] < o->crop[1]))
        throwUsage("--crop", "the box's maximum is below its minimum", "give XMIN YMIN XMAX YMAX");
      // Without a voxel grid or a unit to convert, LAS/LAZ to LAS/LAZ works on the point records themselves, so
      // nothing a Map does not hold (user data, scan angle, point source, flags, exact integers, VLRs) is lost.
      const auto lasFamily = [](const std::string& p) { return fileExtension(p) == "las" || fileExtension(p) == "laz"; };
      if (o->voxel == 0 && o->units.empty() && lasFamily(o->in) && lasFamily(o->out)) {
        LasCopyOptions c;
        if (!o->crop.empty()) {
          c.crop = true;
          c.cropMin = {o->crop[0], o->crop[1]};
          c.cropMax = {o->crop[2], o->crop[3]};
        }
        if (o->recentre) {
          const Bounds b = lasRecordBounds(o->in, c, progress);
          if (b.valid) c.shift = centreOf(b);
          printShift(c.shift);
        }
        const uint64_t n = copyLasRecords(o->in, o->out, c, progress);
        std::cerr << "wrote " << n << " points to " << o->out << " (point records copied unchanged"
                  << (c.crop ? ", cropped" : "") << (o->recentre ? ", header offsets shifted" : "") << ")\n";
        return kOk;
      }
      Map m = readMapIn(o->in, o->units, progress);
      if (!o->crop.empty()) {
        const Eigen::Vector3d lo(o->crop[0] - m.offset.x(), o->crop[1] - m.offset.y(), 0);
        const Eigen::Vector3d hi(o->crop[2] - m.offset.x(), o->crop[3] - m.offset.y(), 0);
        m = m.subset(cropBox(m, allIndices(m), axisAlignedBox(lo, hi, true)));
        std::cerr << "cropped to " << m.size() << " points\n";
      }
      if (o->voxel != 0) {
        if (m.empty()) throwInput(o->in, "no points left to down-sample");
        Map v = voxelGrid(m, VoxelGridParams{o->voxel}, progress);
        // Centroids written on the source's LAS grid, in the unit the map was read in.
        v.lasScale = m.lasScale, v.lasOffset = m.lasOffset;
        v.unitSource = m.unitSource, v.declaredUnit = m.declaredUnit;
        m = std::move(v);
        std::cerr << "voxel grid: " << m.size() << " voxels\n";
      }
      if (o->recentre && !m.empty()) {
        const Eigen::Vector3d centre = centreOf(originalBounds(m));
        m.offset -= centre;
        m.lasOffset -= centre;  // the same integers on the shifted grid
        printShift(centre);
      }
      const WriteReport r = writeMapOut(m, o->out, progress);
      const std::string unit = mapUnitInfo(m).heldSymbol;
      if (r.las)
        std::cerr << "LAS scale " << describeLasScale(r.quantization, unit) << " (" << origin(r.quantization, unit)
                  << ")\n";
      std::cerr << "wrote " << m.size() << " points to " << o->out << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
