// cropcloud-cli convert IN OUT [--recentre]: change format (by extension), keeping original coordinates.
#include <iostream>

#include "cli/common.h"
#include "cropcloud/io.h"

namespace cc::cli {

void addConvert(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("convert", "Convert between LAS, PCD, PLY and CSV/XYZ (format by extension)");
  struct Opts {
    std::string in, out;
    bool recentre = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("IN", o->in, "Input map")->required();
  cmd->add_option("OUT", o->out, "Output map (.las .pcd .ply .csv .xyz)")->required();
  cmd->add_flag("--recentre", o->recentre,
                "Write coordinates relative to the cloud's centre; the shift is printed so results map back");
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      Map m = readMap(o->in, progress);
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
