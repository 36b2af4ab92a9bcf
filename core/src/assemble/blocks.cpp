// Seed 001's block stitching: a coarse shift by the known spacing, then ICP on the overlap with what is stitched.
#include <algorithm>
#include <cmath>

#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"

namespace cc {
namespace {

// Positions of the map's points along the unit axis, original frame.
std::vector<double> along(const Map& m, const Eigen::Matrix4d& t, const Eigen::Vector3d& axis) {
  std::vector<double> a(m.size());
  for (size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d x = m.toOriginal(m.points[i]);
    a[i] = axis.dot(t.topLeftCorner<3, 3>() * x + t.topRightCorner<3, 1>());
  }
  return a;
}

void append(Map& merged, const Map& block, const Eigen::Matrix4d& t, double blockNo) {
  const Map moved = transformMap(block, t);
  for (size_t i = 0; i < moved.size(); ++i) {
    merged.points.push_back((moved.toOriginal(moved.points[i]) - merged.offset).cast<float>());
    merged.extra[0].values.push_back(blockNo);
  }
}

}  // namespace

BlockStitchResult stitchBlocks(const std::vector<Map>& blocks, const BlockStitchParams& p, Progress& progress) {
  if (blocks.size() < 2) throwUsage("--blocks", "stitching needs at least two blocks");
  if (!p.axis.allFinite() || p.axis.norm() < 1e-9) throwUsage("--block-axis", "the block axis must be a direction");
  if (!std::isfinite(p.spacingM) || p.spacingM <= 0) throwUsage("--block-spacing", "the spacing must be positive metres");
  if (!(p.overlapFraction >= 0 && p.overlapFraction < 1)) throwUsage("--block-overlap", "the overlap must be in [0, 1)");
  if (!std::isfinite(p.voxelM) || p.voxelM < 0) throwUsage("--voxel", "the voxel size must be 0 or positive metres");
  for (const auto& b : blocks)
    if (b.empty()) throwInput(b.sourcePath, "the block holds no points");
  const Eigen::Vector3d axis = p.axis.normalized();
  BlockStitchResult res;
  res.map.offset = blocks[0].offset;
  res.map.format = "assembled";
  res.map.extra.push_back({"block", {}});
  res.transforms.push_back(Eigen::Matrix4d::Identity());
  append(res.map, blocks[0], res.transforms[0], 0);
  std::vector<double> prevAlong = along(blocks[0], res.transforms[0], axis);
  const double margin = p.icp.maxCorrespondenceM;
  for (size_t k = 1; k < blocks.size(); ++k) {
    progress.check(double(k - 1) / double(blocks.size() - 1), "stitching blocks");
    Eigen::Matrix4d coarse = Eigen::Matrix4d::Identity();
    coarse.topRightCorner<3, 1>() = axis * (p.spacingM * double(k));
    const std::vector<double> a = along(blocks[k], coarse, axis);
    const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
    const auto [plo, phi] = std::minmax_element(prevAlong.begin(), prevAlong.end());
    const double overlap = std::max(0.0, std::min(*hi, *phi) - std::max(*lo, *plo));
    const double fraction = overlap / std::max(*hi - *lo, 1e-9);
    res.overlapFractions.push_back(fraction);
    if (p.overlapFraction > 0 && std::abs(fraction - p.overlapFraction) > 0.15)
      throwInput(blocks[k].sourcePath,
                 "after the coarse shift of " + std::to_string(p.spacingM * double(k)) + " m the block overlaps the "
                     "previous one by " + std::to_string(int(std::lround(fraction * 100))) + " % of its length, not " +
                     std::to_string(int(std::lround(p.overlapFraction * 100))) + " %",
                 "check --block-spacing, --block-axis and the block order");
    // ICP on the overlap: the stitched points reaching into this block, this block's points reaching back.
    const double zoneLo = std::max(*lo, *plo) - margin, zoneHi = std::min(*hi, *phi) + margin;
    Indices movSel, refSel;
    for (uint32_t i = 0; i < a.size(); ++i)
      if (a[i] >= zoneLo && a[i] <= zoneHi) movSel.push_back(i);
    for (uint32_t i = 0; i < res.map.size(); ++i) {
      const double v = axis.dot(res.map.toOriginal(res.map.points[i]));
      if (v >= zoneLo && v <= zoneHi) refSel.push_back(i);
    }
    if (refSel.empty() || movSel.size() < 6)
      throwInput(blocks[k].sourcePath, "the block does not overlap the stitched blocks after the coarse shift",
                 "check --block-spacing and --block-axis");
    IcpParams ip = p.icp;
    ip.initial = coarse;
    const IcpResult r = alignIcp(res.map, refSel, blocks[k], movSel, ip, progress);
    res.icp.push_back(r);
    res.transforms.push_back(r.transform);
    append(res.map, blocks[k], r.transform, double(k));
    prevAlong = along(blocks[k], r.transform, axis);
  }
  if (p.voxelM > 0) res.map = voxelGrid(res.map, VoxelGridParams{p.voxelM}, progress);
  return res;
}

}  // namespace cc
