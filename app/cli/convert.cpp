// cropcloud-cli convert IN OUT [--recentre] [--crop XMIN YMIN XMAX YMAX] [--voxel S]: change format (by extension),
// optionally crop (original-frame XY box, all heights) and voxel down-sample, keeping original coordinates.
// With no option, LAS/LAZ to LAS/LAZ is a record pass-through (copyLasRecords).
#include <iostream>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/io.h"

namespace cc::cli {

void addConvert(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("convert", "Convert between LAS, LAZ, PCD, PLY and CSV/XYZ (format by extension; LAS/LAZ to LAS/LAZ keeps the records)");
  struct Opts {
    std::string in, out;
    bool recentre = false;
    double voxel = 0;
    std::vector<double> crop;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("IN", o->in, "Input map")->required();
  cmd->add_option("OUT", o->out, "Output map (.las .laz .pcd .ply .csv .xyz)")->required();
  cmd->add_flag("--recentre", o->recentre,
                "Write coordinates relative to the cloud's centre; the shift is printed so results map back");
  cmd->add_option("--crop", o->crop, "Keep points inside this XY box (original coordinates, all heights)")
      ->expected(4);
  cmd->add_option("--voxel", o->voxel, "Voxel grid down-sampling: one centroid per S x S x S voxel (map units)");
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      // Without processing, LAS/LAZ to LAS/LAZ copies the point records themselves, so nothing a Map does not
      // hold (user data, scan angle, point source, flags, exact integers, VLRs) is lost.
      const auto lasFamily = [](const std::string& p) { return fileExtension(p) == "las" || fileExtension(p) == "laz"; };
      if (o->crop.empty() && o->voxel == 0 && !o->recentre && lasFamily(o->in) && lasFamily(o->out)) {
        const uint64_t n = copyLasRecords(o->in, o->out, progress);
        std::cerr << "wrote " << n << " points to " << o->out << " (point records copied unchanged)\n";
        return kOk;
      }
      Map m = readMap(o->in, progress);
      if (!o->crop.empty()) {
        if (o->crop[2] < o->crop[0] || o->crop[3] < o->crop[1])
          throwUsage("--crop", "the box's maximum is below its minimum", "give XMIN YMIN XMAX YMAX");
        const Eigen::Vector3d lo(o->crop[0] - m.offset.x(), o->crop[1] - m.offset.y(), 0);
        const Eigen::Vector3d hi(o->crop[2] - m.offset.x(), o->crop[3] - m.offset.y(), 0);
        m = m.subset(cropBox(m, allIndices(m), axisAlignedBox(lo, hi, true)));
        std::cerr << "cropped to " << m.size() << " points\n";
      }
      if (o->voxel != 0) {
        if (m.empty()) throwInput(o->in, "no points left to down-sample");
        m = voxelGrid(m, VoxelGridParams{o->voxel}, progress);
        std::cerr << "voxel grid: " << m.size() << " voxels\n";
      }
      if (o->recentre && !m.empty()) {
        const Bounds b = originalBounds(m);
        const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
        m.offset -= centre;
        std::cout << "recentred: subtracted " << centre.x() << " " << centre.y() << " " << centre.z()
                  << " (add it back for original coordinates)\n";
      }
      writeMap(m, o->out, {}, progress);
      std::cerr << "wrote " << m.size() << " points to " << o->out << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
