#include "ground/inverse_distance_sums.h"

#include <algorithm>
#include <cmath>

#include "common/simd.h"
#include "cropcloud/error.h"
#include "cropcloud/parallel.h"
#include "filters/radix_sort.h"

namespace cc::detail {
namespace {

constexpr int kLevels = 21;     // Morton bits per axis
constexpr uint32_t kLeaf = 16;  // points summed one by one at most

uint64_t spread(uint64_t v) {  // 21 bits to every third bit
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

struct Node {
  double c[3] = {0, 0, 0}, w = 0;    // as a source: weight centroid (box centre when w == 0) and total weight
  double rho = 0;                    //   distance from the centroid to the box's farthest corner
  double qc[3] = {0, 0, 0}, qr = 0;  // as a query: box centre (where its field is expanded) and half diagonal
  float lo[3], hi[3];                // box of the node's points
  uint32_t begin = 0, end = 0;       // sorted points
  uint32_t child = 0, children = 0;  // first child (contiguous); child == 0: a leaf (the root is no child)
};

class Octree {
 public:
  Octree(const Map& map, const Indices& idx, const std::vector<float>& weight, double minSide, double maxLeafSide) {
    const size_t n = idx.size();
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i : idx) {
      if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
      const Eigen::Vector3f& p = map.points[i];
      if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a]));
    }
    const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-9});
    const double scale = double(1 << kLevels) / side;
    std::vector<uint64_t> keys(n);
    std::vector<uint32_t> order(n);
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector3f& p = map.points[idx[k]];
      uint64_t c[3];
      for (int a = 0; a < 3; ++a)
        c[a] = uint64_t(std::min(std::max((double(p[a]) - lo[a]) * scale, 0.0), double((1 << kLevels) - 1)));
      keys[k] = spread(c[0]) | spread(c[1]) << 1 | spread(c[2]) << 2;
      order[k] = uint32_t(k);
    }
    radixSortPairs(keys, order, 3 * kLevels);
    pts.resize(n);
    // Three spare entries let the four-wide leaf scan load past the last point (their weight is 0).
    w.assign(n + 3, 0.0f), xs.assign(n + 3, 0.0f), ys.assign(n + 3, 0.0f), zs.assign(n + 3, 0.0f);
    for (size_t s = 0; s < n; ++s) {
      pts[s] = map.points[idx[order[s]]], w[s] = weight[order[s]];
      xs[s] = pts[s].x(), ys[s] = pts[s].y(), zs[s] = pts[s].z();
    }
    pos = std::move(order);
    keys_ = std::move(keys);
    side_ = side;
    minSide_ = minSide, maxLeafSide_ = maxLeafSide;
    nodes.emplace_back();
    build(0, 0, uint32_t(n), 0);
    keys_ = {};
  }

  std::vector<Node> nodes;
  std::vector<Eigen::Vector3f> pts;  // Morton order
  std::vector<float> w, xs, ys, zs;  // the same, by coordinate (padded)
  std::vector<uint32_t> pos;         // selection position of each sorted point

 private:
  void build(uint32_t self, uint32_t begin, uint32_t end, int level) {
    nodes[self].begin = begin, nodes[self].end = end;
    // Sparse points (scattered outliers) get leaves of their own rather than one wide leaf that every dense
    // neighbour within a few of its widths would have to meet point by point.
    const double cube = side_ / double(1u << level);
    const bool leaf =
        (end - begin <= kLeaf && (end - begin <= 1 || cube <= maxLeafSide_)) || level == kLevels || cube <= minSide_;
    if (leaf) {
      summarise(self);
      return;
    }
    const int shift = 3 * (kLevels - 1 - level);
    uint32_t cut[9];
    cut[0] = begin, cut[8] = end;
    for (uint64_t o = 1; o < 8; ++o) {
      const uint64_t prefix = (keys_[begin] >> (shift + 3) << 3 | o) << shift;
      cut[o] = uint32_t(std::lower_bound(keys_.begin() + cut[o - 1], keys_.begin() + end, prefix) - keys_.begin());
    }
    uint32_t count = 0;
    for (int o = 0; o < 8; ++o) count += cut[o + 1] > cut[o];
    const uint32_t first = uint32_t(nodes.size());
    nodes.resize(nodes.size() + count);
    nodes[self].child = first, nodes[self].children = count;
    uint32_t c = first;
    for (int o = 0; o < 8; ++o)
      if (cut[o + 1] > cut[o]) build(c++, cut[o], cut[o + 1], level + 1);
    Node& nd = nodes[self];
    double sx = 0, sy = 0, sz = 0;
    for (int a = 0; a < 3; ++a) nd.lo[a] = INFINITY, nd.hi[a] = -INFINITY;
    for (uint32_t k = first; k < first + count; ++k) {
      const Node& ch = nodes[k];
      nd.w += ch.w, sx += ch.w * ch.c[0], sy += ch.w * ch.c[1], sz += ch.w * ch.c[2];
      for (int a = 0; a < 3; ++a) nd.lo[a] = std::min(nd.lo[a], ch.lo[a]), nd.hi[a] = std::max(nd.hi[a], ch.hi[a]);
    }
    finish(nd, sx, sy, sz);
  }

  void summarise(uint32_t self) {
    Node& nd = nodes[self];
    double sx = 0, sy = 0, sz = 0;
    for (int a = 0; a < 3; ++a) nd.lo[a] = INFINITY, nd.hi[a] = -INFINITY;
    for (uint32_t s = nd.begin; s < nd.end; ++s) {
      const Eigen::Vector3f& p = pts[s];
      nd.w += w[s], sx += w[s] * double(p.x()), sy += w[s] * double(p.y()), sz += w[s] * double(p.z());
      for (int a = 0; a < 3; ++a) nd.lo[a] = std::min(nd.lo[a], p[a]), nd.hi[a] = std::max(nd.hi[a], p[a]);
    }
    finish(nd, sx, sy, sz);
  }

  static void finish(Node& nd, double sx, double sy, double sz) {
    const double sum[3] = {sx, sy, sz};
    double rho2 = 0, qr2 = 0;
    for (int a = 0; a < 3; ++a) {
      nd.qc[a] = 0.5 * (double(nd.lo[a]) + nd.hi[a]);
      // Rounding can put the centroid a hair outside the box; clamping keeps "q inside the box => D <= rho".
      nd.c[a] = nd.w > 0 ? std::clamp(sum[a] / nd.w, double(nd.lo[a]), double(nd.hi[a])) : nd.qc[a];
      const double f = std::max(nd.c[a] - nd.lo[a], nd.hi[a] - nd.c[a]), h = 0.5 * (double(nd.hi[a]) - nd.lo[a]);
      rho2 += f * f, qr2 += h * h;
    }
    nd.rho = std::sqrt(rho2), nd.qr = std::sqrt(qr2);
  }

  std::vector<uint64_t> keys_;
  double side_ = 1, minSide_ = 0, maxLeafSide_ = 0;
};

struct Limits {
  double r2, pruneR2, insideR2, floor, floorInside2, theta2, cutSize;
  float r2f;
};

// Squared smallest and largest distances between the points of two boxes (or a point, lo == hi).
inline void boxDistances(const float* alo, const float* ahi, const float* blo, const float* bhi, double& dmin2,
                         double& dmax2) {
  dmin2 = 0, dmax2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double out = std::max({double(blo[a]) - ahi[a], double(alo[a]) - bhi[a], 0.0});
    const double far = std::max(double(bhi[a]) - alo[a], double(ahi[a]) - blo[a]);
    dmin2 += out * out, dmax2 += far * far;
  }
}

// The dual-tree walk: query node Q receives the sums of source node S, as an expansion a + g.(q - qc) of the
// field at Q's centre (well separated pairs), a per-point term (pairs the sphere cuts, pairs within dMin, leaves),
// or by splitting the larger node. A walk starts at (a query subtree, the root): pairs are then disjoint, equal, or
// S an ancestor of Q (never well separated), and it writes only inside its query subtree.
class Walk {
 public:
  Walk(const Octree& t, const Limits& L, std::vector<double>& a, std::vector<double>& g, std::vector<double>& J)
      : t_(t), L_(L), a_(a), g_(g), J_(J) {}

  void interact(uint32_t qi, uint32_t si) {
    const Node& Q = t_.nodes[qi];
    const Node& S = t_.nodes[si];
    if (S.w == 0) return;
    double dmin2, dmax2;
    boxDistances(Q.lo, Q.hi, S.lo, S.hi, dmin2, dmax2);
    if (dmin2 > L_.pruneR2) return;
    if (dmax2 <= L_.floorInside2) {              // every pair within dMin: W / dMin, less a point's own term
      if (Q.begin >= S.begin && Q.end <= S.end)  // S holds Q: the walk starts at (Q's subtree, root)
        for (uint32_t q = Q.begin; q < Q.end; ++q) J_[q] += std::max(S.w - t_.w[q], 0.0) / L_.floor;
      else
        a_[qi] += S.w / L_.floor;
      return;
    }
    if (qi != si) {
      const double dx = S.c[0] - Q.qc[0], dy = S.c[1] - Q.qc[1], dz = S.c[2] - Q.qc[2];
      const double d2 = dx * dx + dy * dy + dz * dz, size = Q.qr + S.rho;
      if (size * size < L_.theta2 * d2) {
        if (dmax2 <= L_.insideR2) {
          expandAt(qi, S, dx, dy, dz, d2);
          return;
        }
        if (size <= L_.cutSize) {  // cut by the sphere: S whole or not for all of Q, by the centres
          if (d2 <= L_.r2) expandAt(qi, S, dx, dy, dz, d2);
          return;
        }
      }
    }
    const bool qLeaf = Q.child == 0, sLeaf = S.child == 0;
    if (qLeaf && (sLeaf || Q.qr >= S.rho)) {
      // Q cannot be split further: its points walk S one by one (a sparse leaf of scattered points would otherwise
      // meet every leaf of its shell).
      for (uint32_t q = Q.begin; q < Q.end; ++q) J_[q] += pointWalk(q, si);
    } else if (qi == si) {
      for (uint32_t x = Q.child; x < Q.child + Q.children; ++x)
        for (uint32_t y = S.child; y < S.child + S.children; ++y) interact(x, y);
    } else if (!qLeaf && (sLeaf || Q.qr >= S.rho)) {
      for (uint32_t x = Q.child; x < Q.child + Q.children; ++x) interact(x, si);
    } else {
      for (uint32_t y = S.child; y < S.child + S.children; ++y) interact(qi, y);
    }
  }

  // Adds source S (one mass at offset d from Q's centre) to Q's expansion: W / |q - c| to first order.
  void expandAt(uint32_t qi, const Node& S, double dx, double dy, double dz, double d2) {
    const double d = std::sqrt(d2);
    if (d > L_.floor) {
      const double k = S.w / (d2 * d);
      a_[qi] += S.w / d, g_[3 * qi] += k * dx, g_[3 * qi + 1] += k * dy, g_[3 * qi + 2] += k * dz;
    } else {
      a_[qi] += S.w / L_.floor;
    }
  }

  // Pushes the expansions down the subtree of node i, then adds them to its points.
  void expand(uint32_t i) {
    const Node& nd = t_.nodes[i];
    if (nd.child == 0) {
      for (uint32_t q = nd.begin; q < nd.end; ++q) {
        const Eigen::Vector3f& p = t_.pts[q];
        J_[q] += a_[i] + g_[3 * i] * (p.x() - nd.qc[0]) + g_[3 * i + 1] * (p.y() - nd.qc[1]) +
                 g_[3 * i + 2] * (p.z() - nd.qc[2]);
      }
      return;
    }
    for (uint32_t c = nd.child; c < nd.child + nd.children; ++c) {
      const Node& ch = t_.nodes[c];
      a_[c] += a_[i] + g_[3 * i] * (ch.qc[0] - nd.qc[0]) + g_[3 * i + 1] * (ch.qc[1] - nd.qc[1]) +
               g_[3 * i + 2] * (ch.qc[2] - nd.qc[2]);
      for (int k = 0; k < 3; ++k) g_[3 * c + k] += g_[3 * i + k];
      expand(c);
    }
  }

 private:
  // The sum at point slot s from the subtree of node root, by the rules above with the query a point: a node is
  // one mass when rho < theta D (which always settles the leaves too small to split that hold many points: see
  // the header); other leaves are summed point by point.
  double pointWalk(uint32_t s, uint32_t root) const {
    const Eigen::Vector3f& qf = t_.pts[s];
    const float q[3] = {qf.x(), qf.y(), qf.z()};
    uint32_t stack[8 * (kLevels + 2)];
    int top = 0;
    stack[top++] = root;
    double sum = 0;
    while (top > 0) {
      const Node& S = t_.nodes[stack[--top]];
      if (S.w == 0) continue;
      double dmin2, dmax2;
      boxDistances(q, q, S.lo, S.hi, dmin2, dmax2);
      if (dmin2 > L_.pruneR2) continue;
      const bool own = s >= S.begin && s < S.end;
      if (dmax2 <= L_.floorInside2) {
        sum += std::max(S.w - (own ? t_.w[s] : 0.0), 0.0) / L_.floor;
        continue;
      }
      // q inside S's box is never a mass (D <= rho), so a point's own term is only in the two rules above/below.
      const double dx = S.c[0] - q[0], dy = S.c[1] - q[1], dz = S.c[2] - q[2], d2 = dx * dx + dy * dy + dz * dz;
      if (S.rho * S.rho < L_.theta2 * d2 && (dmax2 <= L_.insideR2 || S.rho <= L_.cutSize)) {
        if (dmax2 <= L_.insideR2 || d2 <= L_.r2) sum += S.w / std::max(std::sqrt(d2), L_.floor);
        continue;
      }
      if (S.child == 0) {
        sum += exactLeaf(s, S);
        continue;
      }
      for (uint32_t c = S.child + S.children; c-- > S.child;) stack[top++] = c;
    }
    return sum;
  }

  // The all-pairs sum over the points of S in its float arithmetic (squared norm, root, floor, quotient), four
  // points at a time; lanes are added in a fixed order. Without SSE2 the same lanes are summed one point at a time.
  double exactLeaf(uint32_t s, const Node& S) const {
#if !CC_SSE2
    float part[4] = {0, 0, 0, 0};
    const float qx = t_.xs[s], qy = t_.ys[s], qz = t_.zs[s], r2 = L_.r2f, fl = float(L_.floor);
    for (uint32_t i = S.begin; i < S.end; ++i) {
      if (i == s) continue;
      const float dx = t_.xs[i] - qx, dy = t_.ys[i] - qy, dz = t_.zs[i] - qz;
      const float d2 = dx * dx + (dy * dy + dz * dz);
      if (d2 <= r2) part[(i - S.begin) & 3] += t_.w[i] / std::max(std::sqrt(d2), fl);
    }
#else
    const __m128 qx = _mm_set1_ps(t_.xs[s]), qy = _mm_set1_ps(t_.ys[s]), qz = _mm_set1_ps(t_.zs[s]);
    const __m128 r2 = _mm_set1_ps(L_.r2f), fl = _mm_set1_ps(float(L_.floor));
    const __m128i self = _mm_set1_epi32(int(s)), step = _mm_set1_epi32(4);
    __m128i lane = _mm_add_epi32(_mm_set1_epi32(int(S.begin)), _mm_set_epi32(3, 2, 1, 0));
    const __m128i end = _mm_set1_epi32(int(S.end));
    __m128 sum = _mm_setzero_ps();
    for (uint32_t i = S.begin; i < S.end; i += 4, lane = _mm_add_epi32(lane, step)) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&t_.xs[i]), qx), dy = _mm_sub_ps(_mm_loadu_ps(&t_.ys[i]), qy);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(&t_.zs[i]), qz);
      const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
      const __m128 v = _mm_div_ps(_mm_loadu_ps(&t_.w[i]), _mm_max_ps(_mm_sqrt_ps(d2), fl));
      const __m128i keepI = _mm_andnot_si128(_mm_cmpeq_epi32(lane, self), _mm_cmplt_epi32(lane, end));
      const __m128 keep = _mm_and_ps(_mm_cmple_ps(d2, r2), _mm_castsi128_ps(keepI));
      sum = _mm_add_ps(sum, _mm_and_ps(v, keep));
    }
    alignas(16) float part[4];
    _mm_store_ps(part, sum);
#endif
    return (double(part[0]) + part[1]) + (double(part[2]) + part[3]);
  }

  const Octree& t_;
  const Limits& L_;
  std::vector<double>&a_, &g_, &J_;
};

// Query subtrees of at most `most` points (or leaves), in tree order: the units of parallel work.
void frontier(const Octree& t, uint32_t i, uint32_t most, std::vector<uint32_t>& out) {
  const Node& nd = t.nodes[i];
  if (nd.child == 0 || nd.end - nd.begin <= most) {
    out.push_back(i);
    return;
  }
  for (uint32_t c = nd.child; c < nd.child + nd.children; ++c) frontier(t, c, most, out);
}

}  // namespace

std::vector<double> inverseDistanceSums(const Map& map, const Indices& idx, const std::vector<float>& weight,
                                        const InverseDistanceSumParams& p, Progress& progress, const char* stage,
                                        double from, double to) {
  if (weight.size() != idx.size()) throwUsage("weights", "one weight per point is needed");
  if (!(p.radiusM > 0 && p.floorM > 0 && p.floorM < p.radiusM && p.theta > 0 && p.theta < 1))
    throwUsage("radius", "need 0 < floor < radius and 0 < theta < 1");
  if (idx.empty()) return {};
  // Leaves smaller than this are always settled as wholes (see the header), whatever they hold.
  const double minSide = 0.99 * p.floorM * p.theta / (1 + p.theta) / std::sqrt(3.0);
  const Octree t(map, idx, weight, minSide, p.radiusM / 16);
  progress.check(from + 0.1 * (to - from), stage);
  Limits L;
  L.r2 = p.radiusM * p.radiusM;
  L.r2f = float(p.radiusM) * float(p.radiusM);
  // Margins cover float rounding of the exact leaf test, which is the all-pairs float test.
  L.pruneR2 = L.r2 * (1 + 1e-5);
  L.insideR2 = L.r2 * (1 - 1e-5);
  L.floor = p.floorM;
  L.floorInside2 = p.floorM * p.floorM * (1 - 1e-5);
  L.theta2 = p.theta * p.theta;
  L.cutSize = p.radiusM / 32;
  const size_t n = t.pts.size(), batches = 16;
  std::vector<double> sortedJ(n, 0.0), a(t.nodes.size(), 0.0), g(3 * t.nodes.size(), 0.0);
  std::vector<uint32_t> units;
  frontier(t, 0, 2048, units);
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = units.size() * b / batches, hi = units.size() * (b + 1) / batches;
    parallelChunks(
        hi - lo, 1,
        [&](size_t u0, size_t u1, const std::atomic<bool>&) {
          Walk walk(t, L, a, g, sortedJ);
          for (size_t u = lo + u0; u < lo + u1; ++u) {
            walk.interact(units[u], 0);
            walk.expand(units[u]);
          }
        });
    progress.check(from + (0.1 + 0.9 * double(b + 1) / batches) * (to - from), stage);
  }
  std::vector<double> J(n);
  for (size_t s = 0; s < n; ++s) J[t.pos[s]] = sortedJ[s];
  return J;
}

}  // namespace cc::detail
