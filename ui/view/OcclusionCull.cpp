#include "view/OcclusionCull.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "cropcloud/parallel.h"

namespace cc::ui {
namespace {

// Points are handled in fixed chunks, so the result (chunks concatenated in order) never depends on thread count.
constexpr size_t kChunk = size_t(1) << 18;
// How far the GPU's idea of a point's centre may stray from ours: float instead of double arithmetic and
// llvmpipe's 1/256 pixel snapping. Coverage within this distance of a pixel centre counts as uncertain.
constexpr double kEdgePx = 0.02;
constexpr float kEmpty = std::numeric_limits<float>::infinity();

// ceil for values known to be small: std::ceil is a library call on baseline x86-64, twice per point per pass.
inline int ceilInt(double v) {
  const int i = static_cast<int>(v);
  return i + (static_cast<double>(i) < v);
}

struct Projected {
  double xPx, yPx, depthM;
};

class Projector {
 public:
  explicit Projector(const CullView& v) : v_(v), m_(v.worldToClip) {
    halfW_ = 0.5 * v.widthPx;
    halfH_ = 0.5 * v.heightPx;
    halfSize_ = 0.5 * v.pointSizePx;
    // Two depths are the same to a 24-bit depth buffer within one step of window depth; allow four steps.
    const double step = 4.0 / double(1 << 24);
    const double range = std::max(v.farM - v.nearM, 1e-9);
    tolScale_ = v.parallel ? step * range : step * range / std::max(v.farM * v.nearM, 1e-12);
  }

  bool project(const float* p, Projected& out) const {
    const double x = p[0], y = p[1], z = p[2];
    const double w = m_(3, 0) * x + m_(3, 1) * y + m_(3, 2) * z + m_(3, 3);
    if (!(w > 0)) return false;
    const double iw = 1.0 / w;
    out.xPx = ((m_(0, 0) * x + m_(0, 1) * y + m_(0, 2) * z + m_(0, 3)) * iw + 1) * halfW_;
    out.yPx = ((m_(1, 0) * x + m_(1, 1) * y + m_(1, 2) * z + m_(1, 3)) * iw + 1) * halfH_;
    out.depthM = v_.eyeDepth.x() * x + v_.eyeDepth.y() * y + v_.eyeDepth.z() * z + v_.eyeDepth.w();
    return std::isfinite(out.xPx) && std::isfinite(out.yPx);
  }

  double tolerance(double depth) const {
    return (v_.parallel ? tolScale_ : tolScale_ * depth * depth) + 1e-6 * std::abs(depth);
  }

  // Pixels [lo, hi] whose centres the point's square covers; shrink > 0 keeps only certain ones, < 0 adds
  // uncertain ones. False when none lies in the viewport.
  bool span(double c, int n, double shrink, int& lo, int& hi) const {
    if (c < -halfSize_ - 2 || c > n + halfSize_ + 2) return false;
    lo = std::max(0, ceilInt(c - halfSize_ - 0.5 + shrink));
    hi = std::min(n - 1, ceilInt(c + halfSize_ - 0.5 - shrink) - 1);
    return lo <= hi;
  }

  const CullView& view() const { return v_; }

 private:
  const CullView& v_;
  Eigen::Matrix4d m_;
  double halfW_, halfH_, halfSize_, tolScale_;
};

}  // namespace

std::vector<uint32_t> frontPoints(const float* xyz, size_t count, const std::vector<uint8_t>& visible,
                                  const CullView& view) {
  const int w = std::max(1, view.widthPx), h = std::max(1, view.heightPx);
  const Projector proj(view);
  auto drawn = [&](size_t i) { return visible.empty() || visible[i]; };

  // Pass 1: nearest depth per pixel over the pixels each point certainly paints (centre inside the view volume,
  // where the GPU is sure to draw it). One buffer per worker, merged by min: the order of points does not matter.
  std::vector<std::vector<float>> depth(chunkWorkers(count, kChunk));
  parallelChunks(count, kChunk, {}, [&](unsigned worker, size_t begin, size_t end, const std::atomic<bool>&) {
    std::vector<float>& buf = depth[worker];
    if (buf.empty()) buf.assign(size_t(w) * h, kEmpty);
    Projected p;
    int x0, x1, y0, y1;
    for (size_t i = begin; i < end; ++i) {
      if (!drawn(i) || !proj.project(xyz + 3 * i, p)) continue;
      if (p.xPx < 0 || p.xPx > w || p.yPx < 0 || p.yPx > h) continue;
      const double tol = proj.tolerance(p.depthM);
      if (p.depthM < view.nearM + tol || p.depthM > view.farM - tol) continue;
      if (!proj.span(p.xPx, w, kEdgePx, x0, x1) || !proj.span(p.yPx, h, kEdgePx, y0, y1)) continue;
      const float d = static_cast<float>(p.depthM);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          float& b = buf[size_t(y) * w + x];
          b = std::min(b, d);
        }
    }
  });
  std::vector<float> nearest = std::move(depth[0]);
  if (nearest.empty()) nearest.assign(size_t(w) * h, kEmpty);
  for (size_t t = 1; t < depth.size(); ++t)
    if (!depth[t].empty())
      for (size_t k = 0; k < nearest.size(); ++k) nearest[k] = std::min(nearest[k], depth[t][k]);

  // Pass 2: keep a point when, in some pixel it may touch, nothing certainly nearer covers that pixel.
  std::vector<std::vector<uint32_t>> kept(chunkCount(count, kChunk));
  parallelChunks(count, kChunk, [&](size_t begin, size_t end, const std::atomic<bool>&) {
    std::vector<uint32_t>& out = kept[begin / kChunk];
    Projected p;
    int x0, x1, y0, y1;
    for (size_t i = begin; i < end; ++i) {
      if (!drawn(i) || !proj.project(xyz + 3 * i, p)) continue;
      const double tol = proj.tolerance(p.depthM);
      if (p.depthM < view.nearM - tol || p.depthM > view.farM + tol) continue;
      if (!proj.span(p.xPx, w, -kEdgePx, x0, x1) || !proj.span(p.yPx, h, -kEdgePx, y0, y1)) continue;
      const float limit = static_cast<float>(p.depthM - tol);
      bool front = false;
      for (int y = y0; y <= y1 && !front; ++y)
        for (int x = x0; x <= x1; ++x)
          if (nearest[size_t(y) * w + x] >= limit) {
            front = true;
            break;
          }
      if (front) out.push_back(static_cast<uint32_t>(i));
    }
  });
  size_t total = 0;
  for (const auto& k : kept) total += k.size();
  std::vector<uint32_t> ids;
  ids.reserve(total);
  for (const auto& k : kept) ids.insert(ids.end(), k.begin(), k.end());
  return ids;
}

}  // namespace cc::ui
