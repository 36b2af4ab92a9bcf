// cropcloud-cli assemble: builds a map from frames and poses for the acquisition set-ups of the seeds (issue 6):
// frames + trajectory + mount (seed 000), push-broom at constant speed with an optional second sensor (seeds 001,
// 003), 2D range/angle scans through a chain of transforms (seed 002), blocks stitched by coarse shift + ICP
// (seed 001). Options are parsed here; the work is core assembleFrames / readScans2dCsv / stitchBlocks.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

const char* kSetups = R"(Set-ups (choose the input with --frames, --scans or --blocks):
  Frames + trajectory + mount (seed 000's UAV):
    assemble --frames FRAMES_DIR --trajectory traj.csv --frame-rate 10 --mount 0,0,0,0,90,90 --out map.las
    Each frame (or each point, when the frames carry a time column) is placed at the trajectory's pose at its
    time: position interpolated linearly, orientation by slerp. traj.csv has a header: time,x,y,z then
    qw,qx,qy,qz or roll,pitch,yaw (degrees; roll_rad,pitch_rad,yaw_rad for radians).
  Push-broom at constant speed (seed 001's slide rail, seed 003's tractor):
    assemble --frames FRAMES_DIR --frame-rate 15 --speed 0.0573 --axis y --out strip.las        (344 cm/min)
    assemble --frames lidar1/ --frame-rate 50 --speed 0.5556 --axis x --mount 0,0,1,180,0,0 \
             --second-frames lidar2/ --second-transform 0,0.4,0.05,0,30,0 --out strip.las      (2 km/h)
    Frame k is at --origin + speed * k / rate along --axis; the second sensor's points go through its fixed
    transform into the first sensor's frame, then through the same mount and motion.
  2D range/angle scans (seed 002):
    assemble --scans scans.csv --angle-start -120 --angle-increment 0.25 --trajectory ekf.csv \
             --mount 0,0,0.08,0,0,0 --mount 0,0,0,0,45,0 --mount 0,0,0.6,0,0,0 --out orchard.las
    One row per scan: time,r_0,...,r_N-1 (m). Beam i at H = start + i * increment gives (r sin H, r cos H, 0),
    then goes through the --mount chain (innermost first) and the platform pose at the scan's time.
  Blocks (seed 001, 190 cm apart with 30 % overlap):
    assemble --blocks b1.las b2.las b3.las --block-spacing 1.90 --block-overlap 0.30 --block-axis x --out strip.las
    Block k is shifted by (k-1) * spacing along the axis, then aligned by ICP to the blocks before it.
Transforms: TX,TY,TZ,ROLL,PITCH,YAW maps x to R x + t with R = Rz(yaw) Ry(pitch) Rx(roll), degrees.
The output keeps original (e.g. UTM) coordinates and is written atomically; --voxel S down-samples it to one
centroid per S-metre voxel. Bad trajectories (time not increasing, NaN poses) and frames outside the
trajectory's time span are refused with exit code 2 and a message naming the file.)";

RigidStep parseStep(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throwUsage(option, "'" + text + "' is not six numbers", "give TX,TY,TZ,ROLL,PITCH,YAW (m, degrees)");
    }
  }
  if (v.size() != 6) throwUsage(option, "'" + text + "' is not six numbers", "give TX,TY,TZ,ROLL,PITCH,YAW (m, degrees)");
  return {Eigen::Vector3d(v[0], v[1], v[2]), v[3], v[4], v[5]};
}

Eigen::Vector3d parseAxis(const std::string& text, const std::string& option) {
  if (text == "x") return Eigen::Vector3d::UnitX();
  if (text == "y") return Eigen::Vector3d::UnitY();
  if (text == "z") return Eigen::Vector3d::UnitZ();
  const RigidStep s = parseStep(text + ",0,0,0", option);
  if (s.translationM.norm() < 1e-12) throwUsage(option, "the axis must be x, y, z or a non-zero DX,DY,DZ");
  return s.translationM.normalized();
}

std::vector<double> readTimes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throwInput(path, "cannot open the frame times file");
  std::vector<double> t;
  std::string line;
  size_t no = 0;
  while (std::getline(in, line)) {
    ++no;
    const size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    try {
      t.push_back(std::stod(line.substr(a)));
    } catch (const std::exception&) {
      if (t.empty()) continue;  // a header row
      throwInput(path, "line " + std::to_string(no) + " is not a time");
    }
  }
  if (t.empty()) throwInput(path, "the frame times file holds no time");
  return t;
}

struct Opts {
  std::string out, frames, scans, trajectory, secondFrames, secondTransform, frameTimes, frameColumn = "frame";
  std::vector<std::string> blocks, mounts;
  double frameRate = 0, startTime = 0, speed = 0, voxel = 0;
  std::string axis = "x", origin = "0,0,0", heading = "0,0,0";
  bool ignorePointTimes = false, json = false;
  std::string units;  // of the --blocks maps
  Scan2dParams scan;
  BlockStitchParams block;
  std::string blockAxis = "x";
};

int runAssemble(const Opts& o) {
  StderrProgress progress;
  const int inputs = !o.frames.empty() + !o.scans.empty() + !o.blocks.empty();
  if (inputs != 1) throwUsage("--frames", "give exactly one of --frames, --scans or --blocks", "see assemble --help");
  nlohmann::json summary;
  Map map;
  if (!o.blocks.empty()) {
    std::vector<Map> blocks;
    for (const auto& b : o.blocks) blocks.push_back(readMapIn(b, o.units, progress));
    BlockStitchParams p = o.block;
    p.axis = parseAxis(o.blockAxis, "--block-axis");
    p.voxelM = o.voxel;
    BlockStitchResult r = stitchBlocks(blocks, p, progress);
    summary["blocks"] = nlohmann::json::array();
    for (size_t k = 0; k < r.icp.size(); ++k)
      summary["blocks"].push_back({{"block", k + 2}, {"overlap_fraction", r.overlapFractions[k]},
                                   {"rms_m", r.icp[k].rmsM}, {"inlier_fraction", r.icp[k].inlierFraction},
                                   {"iterations", r.icp[k].iterations}, {"converged", r.icp[k].converged}});
    map = std::move(r.map);
  } else {
    const bool pushBroom = o.speed != 0;
    if (pushBroom == !o.trajectory.empty())
      throwUsage("--trajectory", "give either --trajectory or --speed (push-broom) to move the frames");
    PlatformMotion motion;
    if (pushBroom) {
      motion.kind = PlatformMotion::Kind::ConstantVelocity;
      motion.velocityMps = parseAxis(o.axis, "--axis") * o.speed;
      motion.startM = parseStep(o.origin + ",0,0,0", "--origin").translationM;
      const RigidStep h = parseStep("0,0,0," + o.heading, "--heading");
      motion.headingRpyDeg = Eigen::Vector3d(h.rollDeg, h.pitchDeg, h.yawDeg);
      motion.startTimeS = o.startTime;
    } else {
      motion.kind = PlatformMotion::Kind::Trajectory;
      motion.trajectory = readTrajectoryCsv(o.trajectory);
    }
    FrameTiming timing;
    timing.frameRateHz = o.frameRate;
    timing.startTimeS = o.startTime;
    timing.frameColumn = o.frameColumn;
    timing.usePointTimes = !o.ignorePointTimes;
    if (!o.frameTimes.empty()) timing.frameTimesS = readTimes(o.frameTimes);
    std::vector<RigidStep> steps;
    for (const auto& m : o.mounts) steps.push_back(parseStep(m, "--mount"));
    std::vector<SensorFrames> sensors(1);
    sensors[0].sensorToPlatform = chainTransform(steps);
    sensors[0].frames = o.scans.empty() ? loadFrames(o.frames, timing, progress)
                                        : readScans2dCsv(o.scans, o.scan, timing, progress);
    if (!o.secondFrames.empty()) {
      if (o.secondTransform.empty())
        throwUsage("--second-transform", "a second sensor needs its fixed transform into the first sensor's frame");
      sensors.push_back({loadFrames(o.secondFrames, timing, progress),
                         sensors[0].sensorToPlatform * chainTransform({parseStep(o.secondTransform, "--second-transform")})});
    }
    summary["frames"] = sensors[0].frames.size();
    summary["sensors"] = sensors.size();
    map = assembleFrames(sensors, motion, {o.voxel}, progress);
  }
  writeMapOut(map, o.out, progress);
  const Bounds b = originalBounds(map);
  summary["points"] = map.size();
  summary["out"] = o.out;
  summary["min"] = {b.min.x(), b.min.y(), b.min.z()};
  summary["max"] = {b.max.x(), b.max.y(), b.max.z()};
  if (o.json) std::cout << std::setprecision(12) << summary.dump(2) << "\n";
  else std::cout << "assembled " << map.size() << " points into " << o.out << "\n";
  return kOk;
}

}  // namespace

void addAssemble(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("assemble", "Build a map from frames and poses, 2D scans or blocks (original frame)");
  cmd->footer(kSetups);
  auto o = std::make_shared<Opts>();
  cmd->add_option("--out", o->out, "Output map (.las .pcd .ply .csv)")->required();
  auto* in = cmd->add_option_group("Input");
  in->add_option("--frames", o->frames, "Folder of frames (.pcd .ply .las .csv, name order) or one file of frames");
  in->add_option("--scans", o->scans, "2D scans CSV: one row per scan, time then ranges (m)");
  in->add_option("--blocks", o->blocks, "Block maps in acquisition order, stitched by coarse shift + ICP");
  auto* tim = cmd->add_option_group("Timing");
  tim->add_option("--frame-rate", o->frameRate, "Frames (scans) per second: frame k at start + k / rate (VLP-16 15, LMS111 50)");
  tim->add_option("--start-time", o->startTime, "Time of frame 0 (s, the trajectory's clock; default 0)");
  tim->add_option("--frame-times", o->frameTimes, "File with one time per frame, in frame order, instead of a rate");
  tim->add_option("--frame-column", o->frameColumn, "With one file: the column holding each point's frame number (default frame)");
  tim->add_flag("--ignore-point-times", o->ignorePointTimes, "Place whole frames at their frame time even if points carry times");
  auto* mot = cmd->add_option_group("Motion");
  mot->add_option("--trajectory", o->trajectory, "Trajectory CSV: time,x,y,z + qw,qx,qy,qz or roll,pitch,yaw (deg)");
  mot->add_option("--speed", o->speed, "Push-broom: constant speed (m/s; 2 km/h = 0.5556, 344 cm/min = 0.0573)");
  mot->add_option("--axis", o->axis, "Push-broom direction: x, y, z or DX,DY,DZ (default x)");
  mot->add_option("--origin", o->origin, "Push-broom: platform position X,Y,Z at frame 0 (original frame)");
  mot->add_option("--heading", o->heading, "Push-broom: platform ROLL,PITCH,YAW (deg) while it moves");
  auto* sen = cmd->add_option_group("Sensor");
  sen->add_option("--mount", o->mounts,
                  "Sensor to platform TX,TY,TZ,ROLL,PITCH,YAW (m, deg); repeat for a chain, innermost first")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sen->add_option("--second-frames", o->secondFrames, "A second sensor's frames (same timing and motion)");
  sen->add_option("--second-transform", o->secondTransform, "Second sensor to first sensor TX,TY,TZ,ROLL,PITCH,YAW");
  auto* sc = cmd->add_option_group("2D scans");
  sc->add_option("--angle-start", o->scan.angleStartDeg, "Angle of beam 0 (deg; seed 002: -120)");
  sc->add_option("--angle-increment", o->scan.angleIncrementDeg, "Angle between beams (deg; seed 002: 0.25)");
  sc->add_option("--min-range", o->scan.minRangeM, "Drop returns nearer than this (m; default 0.1)");
  sc->add_option("--max-range", o->scan.maxRangeM, "Drop returns farther than this (m; default 30)");
  auto* bl = cmd->add_option_group("Blocks");
  bl->add_option("--block-spacing", o->block.spacingM, "Distance between consecutive blocks (m; seed 001: 1.90)");
  bl->add_option("--block-overlap", o->block.overlapFraction, "Expected overlap of consecutive blocks (seed 001: 0.30; 0 = no check)");
  bl->add_option("--block-axis", o->blockAxis, "Direction of the block spacing: x, y, z or DX,DY,DZ (default x)");
  bl->add_option("--max-distance", o->block.icp.maxCorrespondenceM, "ICP pairing distance after the coarse shift (m; default 0.10)");
  cmd->add_option("--voxel", o->voxel, "Voxel down-sampling of the result: one centroid per S x S x S voxel (m)");
  cmd->add_flag("--json", o->json, "Print a JSON summary (points, bounds, per-block ICP residuals)");
  addUnitsOption(*bl, o->units);
  cmd->callback([&run, o] { run = [o] { return runAssemble(*o); }; });
}

}  // namespace cc::cli
