// cropcloud-cli align REF MAP --out ALIGNED.las: ICP (point-to-plane) of MAP onto REF from a coarse start, prints
// the original-frame transform and the residual (JSON with --json) and writes MAP moved by it (issue 6). An
// alignment that did not converge exits 3 and writes nothing unless --keep-unconverged (issue 14).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/register.h"

namespace cc::cli {
namespace {

nlohmann::json resultJson(const IcpResult& r, const Eigen::Vector3d& pivot) {
  nlohmann::json j;
  j["transform"] = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) j["transform"].push_back({r.transform(i, 0), r.transform(i, 1), r.transform(i, 2), r.transform(i, 3)});
  const Eigen::Vector3d rpy = rpyDegFromRotation(r.transform.topLeftCorner<3, 3>());
  const Eigen::Vector3d shift = r.transform.topLeftCorner<3, 3>() * pivot + r.transform.topRightCorner<3, 1>() - pivot;
  j["rotation_deg"] = {{"roll", rpy.x()}, {"pitch", rpy.y()}, {"yaw", rpy.z()}, {"angle", rotationAngleDeg(r.transform)}};
  j["pivot"] = {pivot.x(), pivot.y(), pivot.z()};
  j["shift_at_pivot_m"] = {shift.x(), shift.y(), shift.z()};
  j["rms_m"] = r.rmsM;
  j["initial_rms_m"] = r.initialRmsM;
  j["inlier_fraction"] = r.inlierFraction;
  j["samples"] = r.samples;
  j["inliers"] = r.inliers;
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["constraint"] = r.constraint;
  return j;
}

}  // namespace

void addAlign(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "align",
      "Align MAP to REF with point-to-plane ICP on ground and stable structures, write the aligned map\n"
      "(original coordinates) and print the transform (original frame, x' = R x + t) and the residual");
  struct Opts {
    std::string ref, map, out, units;
    double maxDistance = IcpParams{}.maxCorrespondenceM;
    bool json = false, keepUnconverged = false;
    std::vector<double> shift;
    std::string coarse = "none";
    std::vector<int> classes;
    std::string ground;
    double maxSurfaceVariation = IcpParams{}.maxSurfaceVariation;
    int iterations = IcpParams{}.maxIterations;
    double sampleSpacing = IcpParams{}.sampleSpacingM;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("REF", o->ref, "Reference map (stays where it is)")->required();
  cmd->add_option("MAP", o->map, "Map to move onto the reference")->required();
  cmd->add_option("--out", o->out, "Aligned map (.las .pcd .ply .csv), written atomically")->required();
  cmd->add_option("--max-distance", o->maxDistance,
                  "Largest distance (m) at which a point is paired with the reference (default 0.5)");
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->add_flag("--keep-unconverged", o->keepUnconverged,
                "Write the map even when ICP did not converge within --iterations (exit 0); by default such an "
                "alignment is printed, nothing is written and the exit code is 3");
  cmd->add_option("--initial-shift", o->shift, "Known shift DX DY DZ (m) applied before ICP")->expected(3);
  cmd->add_option("--coarse", o->coarse,
                  "Coarse start before ICP: none (maps already within --max-distance), centroid (move the map's "
                  "centroid onto the reference's), ground (match the ground level, z only)")
      ->check(CLI::IsMember({"none", "centroid", "ground"}));
  cmd->add_option("--classes", o->classes,
                  "Use only points of these classes in both maps, e.g. 2 (ground) 6 (buildings); default all")
      ->delimiter(',');
  cmd->add_option("--ground", o->ground,
                  "Use only the ground points of both maps as this model finds them (" +
                      [] {
                        std::string names;
                        for (const auto& n : groundMethodNames()) names += (names.empty() ? "" : ", ") + n;
                        return names;
                      }() +
                      "): the canopy of a growing crop differs between flights, its soil does not. For files "
                      "without ground classes (else --classes 2)")
      ->check(CLI::IsMember(groundMethodNames()));
  cmd->add_option("--max-surface-variation", o->maxSurfaceVariation,
                  "Skip reference points whose neighbourhood is rougher than this PCA surface variation "
                  "(0.33 keeps all; ~0.05 keeps ground and smooth structures, drops canopy)");
  cmd->add_option("--iterations", o->iterations, "Maximum ICP iterations (default 60)");
  addUnitsOption(*cmd, o->units);
  cmd->add_option("--sample-spacing", o->sampleSpacing,
                  "Thin the map to one point per voxel of this size (m) for ICP; 0 = every point (default 0.05)");
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      const Map ref = readMapIn(o->ref, o->units, progress);
      const Map mov = readMapIn(o->map, o->units, progress);
      if (ref.empty()) throwInput(o->ref, "the reference map holds no points");
      if (mov.empty()) throwInput(o->map, "the map to align holds no points");
      IcpParams p;
      p.maxCorrespondenceM = o->maxDistance;
      p.maxSurfaceVariation = o->maxSurfaceVariation;
      p.maxIterations = o->iterations;
      p.sampleSpacingM = o->sampleSpacing;
      p.coarse = o->coarse == "centroid" ? CoarseAlignment::Centroid
                 : o->coarse == "ground" ? CoarseAlignment::GroundLevel
                                         : CoarseAlignment::None;
      if (!o->shift.empty()) p.initial.topRightCorner<3, 1>() = Eigen::Vector3d(o->shift[0], o->shift[1], o->shift[2]);
      if (!o->ground.empty() && !o->classes.empty())
        throwUsage("--ground/--classes", "choose the points by --classes or by a --ground model, not both");
      const Indices refSel = o->ground.empty() ? pointsOfClasses(ref, o->classes, o->ref)
                                               : groundPointsOf(ref, o->ground, o->ref, progress);
      const Indices movSel = o->ground.empty() ? pointsOfClasses(mov, o->classes, o->map)
                                               : groundPointsOf(mov, o->ground, o->map, progress);
      const IcpResult r = alignIcp(ref, refSel, mov, movSel, p, progress);
      const Bounds b = originalBounds(ref);
      const Eigen::Vector3d pivot = 0.5 * (b.min + b.max);
      const bool write = r.converged || o->keepUnconverged;
      if (write) writeMapOut(transformMap(mov, r.transform), o->out, progress);
      const nlohmann::json j = resultJson(r, pivot);
      if (o->json) {
        std::cout << std::setprecision(12) << j.dump(2) << "\n";
      } else {
        // Every entry and shift in full: pasted back, they must move the map exactly as here.
        std::cout << "transform (original frame, x' = R x + t):\n";
        for (int i = 0; i < 4; ++i)
          std::cout << "  " << exact(r.transform(i, 0)) << " " << exact(r.transform(i, 1)) << " "
                    << exact(r.transform(i, 2)) << " " << exact(r.transform(i, 3)) << "\n";
        std::cout << std::fixed << std::setprecision(4) << "rotation: roll " << double(j["rotation_deg"]["roll"])
                  << " pitch " << double(j["rotation_deg"]["pitch"]) << " yaw " << double(j["rotation_deg"]["yaw"])
                  << " deg\n"
                  << "shift at the reference's centre (" << exact(pivot.x()) << " " << exact(pivot.y()) << " "
                  << exact(pivot.z()) << "): " << exact(j["shift_at_pivot_m"][0].get<double>()) << " "
                  << exact(j["shift_at_pivot_m"][1].get<double>()) << " " << exact(j["shift_at_pivot_m"][2].get<double>()) << " m\n"
                  << "residual RMS " << r.rmsM << " m (before " << r.initialRmsM << " m), inliers "
                  << r.inlierFraction * 100 << " % of " << r.samples << " samples, " << r.iterations
                  << " iterations" << (r.converged ? "" : " (not converged)") << "\n";
      }
      if (r.constraint < 1e-3)
        std::cerr << "warning: the data do not constrain every direction (constraint " << r.constraint
                  << "): a flat field cannot fix x, y or the heading, which were left as they started\n";
      if (!write) {
        std::cerr << "cropcloud-cli: the alignment did not converge in " << r.iterations
                  << " iterations: nothing written to " << o->out
                  << " (raise --iterations, give a closer --initial-shift or --coarse start, or --keep-unconverged "
                     "to write it anyway)\n";
        return kFailed;
      }
      std::cerr << "wrote " << mov.size() << " points to " << o->out << (r.converged ? "" : " (not converged)")
                << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
