// Point-to-plane ICP (Chen & Medioni): each moving sample is paired with its nearest reference point within the
// correspondence distance, and the rigid motion minimising the squared distances to the reference points' tangent
// planes is solved linearised (small angles) and applied as an exact rotation, until the steps become tiny.
#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/register.h"
#include "cropcloud/parallel.h"
#include "register/kd_tree.h"

namespace cc {
namespace {

constexpr size_t kChunk = 8192;
constexpr double kDeg = M_PI / 180.0;
// Directions whose eigenvalue is below this share of the largest are left alone: on a flat field the noise in the
// normals leaves x, y and the heading with ~1e-4 of the constraint, enough to drift centimetres per iteration.
constexpr double kFreeDirection = 1e-3;

void checkParams(const IcpParams& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(p.maxCorrespondenceM))
    throwUsage("--max-distance", "the maximum correspondence distance must be a positive number of metres",
               "e.g. 0.5");
  if (p.maxIterations < 1) throwUsage("--iterations", "at least one ICP iteration is needed");
  if (!positive(p.translationToleranceM) || !positive(p.rotationToleranceDeg))
    throwUsage("icp", "convergence tolerances must be positive");
  if (p.normalNeighbours < 3) throwUsage("icp", "normals need at least 3 neighbours");
  if (!std::isfinite(p.maxSurfaceVariation) || p.maxSurfaceVariation <= 0)
    throwUsage("--max-surface-variation", "must be in (0, 1/3]", "1/3 keeps every point");
  if (!positive(p.rejectMads) || !std::isfinite(p.minRejectM) || p.minRejectM < 0)
    throwUsage("icp", "rejection thresholds must be positive");
  if (!std::isfinite(p.sampleSpacingM) || p.sampleSpacingM < 0)
    throwUsage("--sample-spacing", "the sample spacing must be 0 (every point) or a positive number of metres");
  if (!p.initial.allFinite()) throwUsage("--initial", "the initial transform has a NaN or infinite entry");
}

// Points of sel relative to origin, in float (they are within the field, so floats hold 0.1 mm).
std::vector<Eigen::Vector3f> relativePoints(const Map& m, const Indices& sel, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d shift = m.offset - origin;
  std::vector<Eigen::Vector3f> out;
  out.reserve(sel.size());
  for (uint32_t i : sel) {
    if (i >= m.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    if (!m.points[i].allFinite()) throwInput(m.sourcePath, "a point has a NaN or infinite coordinate");
    out.push_back((m.points[i].cast<double>() + shift).cast<float>());
  }
  return out;
}

Eigen::Matrix4d toLocalFrame(const Eigen::Matrix4d& t, const Eigen::Vector3d& o) {
  Eigen::Matrix4d l = t;
  l.topRightCorner<3, 1>() = t.topLeftCorner<3, 3>() * o + t.topRightCorner<3, 1>() - o;
  return l;
}

Eigen::Matrix4d toOriginalFrame(const Eigen::Matrix4d& l, const Eigen::Vector3d& o) {
  Eigen::Matrix4d t = l;
  t.topRightCorner<3, 1>() = l.topRightCorner<3, 1>() + o - l.topLeftCorner<3, 3>() * o;
  return t;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Normals of reference points, computed on first use (only matched points ever need one).
struct Normals {
  std::vector<Eigen::Vector3f> n;
  std::vector<float> variation;  // PCA surface variation; 1 when the neighbourhood is degenerate
  std::vector<uint8_t> done;
};

void ensureNormals(const detail::KdTree& tree, int k, const std::vector<uint32_t>& slots, Normals& cache) {
  parallelChunks(slots.size(), 16384, [&](size_t b, size_t e, const std::atomic<bool>&) {
    std::vector<std::pair<float, uint32_t>> nb;
    for (size_t i = b; i < e; ++i) {
      const uint32_t s = slots[i];
      tree.knn(tree.point(s), k, nb);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& [d2, t] : nb) mean += tree.point(t).cast<double>();
      mean /= double(nb.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const auto& [d2, t] : nb) {
        const Eigen::Vector3d d = tree.point(t).cast<double>() - mean;
        cov += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
      const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);
      const double sum = ev.sum();
      cache.n[s] = es.eigenvectors().col(0).cast<float>();
      cache.variation[s] = (nb.size() >= 3 && sum > 0 && ev[1] > 1e-12 * sum) ? float(ev[0] / sum) : 1.0f;
    }
  });
  for (uint32_t s : slots) cache.done[s] = 1;
}

// One evaluation of the pairs at the current transform.
struct Pairs {
  std::vector<int64_t> slot;      // per sample: matched reference slot or -1
  std::vector<double> residual;   // signed point-to-plane distance (NaN: no usable pair)
  std::vector<Eigen::Vector3d> moved;
  double threshold = 0;           // robust rejection bound this round
  size_t usable = 0, inliers = 0;
  double rmsAll = 0, rmsInliers = 0;
};

Pairs evaluate(const std::vector<Eigen::Vector3d>& samples, const Eigen::Matrix3d& r, const Eigen::Vector3d& t,
               const detail::KdTree& tree, Normals& normals, const IcpParams& p) {
  Pairs pr;
  const size_t n = samples.size();
  pr.slot.assign(n, -1);
  pr.residual.assign(n, NAN);
  pr.moved.resize(n);
  const float maxD2 = float(p.maxCorrespondenceM * p.maxCorrespondenceM);
  parallelChunks(n, kChunk, [&](size_t b, size_t e, const std::atomic<bool>&) {
    for (size_t i = b; i < e; ++i) {
      pr.moved[i] = r * samples[i] + t;
      float d2;
      pr.slot[i] = tree.nearest(pr.moved[i].cast<float>(), maxD2, d2);
    }
  });
  std::vector<uint32_t> missing;
  for (int64_t s : pr.slot)
    if (s >= 0 && !normals.done[size_t(s)]) missing.push_back(uint32_t(s)), normals.done[size_t(s)] = 2;
  ensureNormals(tree, p.normalNeighbours, missing, normals);
  std::vector<double> absRes;
  double sumAll = 0;
  for (size_t i = 0; i < n; ++i) {
    const int64_t s = pr.slot[i];
    if (s < 0 || normals.variation[size_t(s)] > p.maxSurfaceVariation) continue;
    const Eigen::Vector3d q = tree.point(uint32_t(s)).cast<double>();
    pr.residual[i] = normals.n[size_t(s)].cast<double>().dot(pr.moved[i] - q);
    absRes.push_back(std::abs(pr.residual[i]));
    sumAll += pr.residual[i] * pr.residual[i];
  }
  pr.usable = absRes.size();
  if (pr.usable == 0) return pr;
  pr.rmsAll = std::sqrt(sumAll / double(pr.usable));
  pr.threshold = std::max(p.rejectMads * 1.4826 * percentile(absRes, 0.5), p.minRejectM);
  double sumIn = 0;
  for (double v : pr.residual)
    if (std::abs(v) <= pr.threshold) ++pr.inliers, sumIn += v * v;
  pr.rmsInliers = pr.inliers ? std::sqrt(sumIn / double(pr.inliers)) : 0;
  return pr;
}

struct Step {
  Eigen::Matrix4d delta = Eigen::Matrix4d::Identity();
  double moveM = 0, turnRad = 0, constraint = 0;
};

// Solves the linearised point-to-plane problem about the inliers' centroid, rotations scaled by their RMS radius.
Step solveStep(const Pairs& pr, const detail::KdTree& tree, const Normals& normals) {
  const size_t n = pr.moved.size();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i)
    if (std::abs(pr.residual[i]) <= pr.threshold) c += pr.moved[i];
  c /= double(pr.inliers);
  double r2 = 0;
  for (size_t i = 0; i < n; ++i)
    if (std::abs(pr.residual[i]) <= pr.threshold) r2 += (pr.moved[i] - c).squaredNorm();
  const double scale = std::max(std::sqrt(r2 / double(pr.inliers)), 1e-3);
  const size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Eigen::Matrix<double, 6, 6>> as(chunks, Eigen::Matrix<double, 6, 6>::Zero());
  std::vector<Eigen::Matrix<double, 6, 1>> bs(chunks, Eigen::Matrix<double, 6, 1>::Zero());
  parallelChunks(n, kChunk, [&](size_t b, size_t e, const std::atomic<bool>&) {
    auto& a = as[b / kChunk];
    auto& bb = bs[b / kChunk];
    for (size_t i = b; i < e; ++i) {
      if (!(std::abs(pr.residual[i]) <= pr.threshold)) continue;
      const Eigen::Vector3d nn = normals.n[size_t(pr.slot[i])].cast<double>();
      Eigen::Matrix<double, 6, 1> j;
      j.head<3>() = (pr.moved[i] - c).cross(nn) / scale;
      j.tail<3>() = nn;
      a.selfadjointView<Eigen::Lower>().rankUpdate(j);
      bb += j * pr.residual[i];
    }
  });
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (size_t k = 0; k < chunks; ++k) a += as[k], b += bs[k];
  a = a.selfadjointView<Eigen::Lower>();
  (void)tree;
  Step st;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(a);
  const double top = es.eigenvalues().maxCoeff();
  st.constraint = top > 0 ? std::max(0.0, es.eigenvalues().minCoeff()) / top : 0;
  // A direction the data does not constrain gets no motion (truncated eigen-solve) instead of noise-driven drift.
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < 6; ++k) {
    const double lam = es.eigenvalues()[k];
    if (lam > kFreeDirection * top) x -= es.eigenvectors().col(k) * (es.eigenvectors().col(k).dot(b) / lam);
  }
  const Eigen::Vector3d omega = x.head<3>() / scale, dt = x.tail<3>();
  st.turnRad = omega.norm();
  const Eigen::Matrix3d rd =
      st.turnRad > 0 ? Eigen::AngleAxisd(st.turnRad, omega / st.turnRad).toRotationMatrix() : Eigen::Matrix3d::Identity();
  st.delta.topLeftCorner<3, 3>() = rd;
  st.delta.topRightCorner<3, 1>() = c - rd * c + dt;
  st.moveM = dt.norm();
  return st;
}

}  // namespace

IcpResult alignIcp(const Map& reference, const Indices& referenceSel, const Map& moving, const Indices& movingSel,
                   const IcpParams& params, Progress& progress) {
  checkParams(params);
  if (referenceSel.size() < size_t(params.normalNeighbours))
    throwInput(reference.sourcePath, "the reference selection holds " + std::to_string(referenceSel.size()) +
                                         " points, too few to align to");
  if (movingSel.size() < 6)
    throwInput(moving.sourcePath, "the map to align holds " + std::to_string(movingSel.size()) + " points");
  progress.check(0, "aligning: reference tree");
  // Shared origin: the reference's offset plus its selection's centroid, whole metres.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (uint32_t i : referenceSel) {
    if (i >= reference.size()) throwUsage("selection", "index past the reference map's end");
    centroid += reference.points[i].cast<double>();
  }
  const Eigen::Vector3d origin = (reference.offset + centroid / double(referenceSel.size())).array().floor();
  if (!origin.allFinite()) throwInput(reference.sourcePath, "a point has a NaN or infinite coordinate");
  const detail::KdTree tree(relativePoints(reference, referenceSel, origin));

  // Samples: voxel centroids of the moving selection, then a fixed stride down to maxSamples.
  Map thinned = params.sampleSpacingM > 0 ? voxelGrid(moving, movingSel, {params.sampleSpacingM}, progress)
                                          : moving.subset(movingSel);
  std::vector<Eigen::Vector3f> sf = relativePoints(thinned, allIndices(thinned), origin);
  const size_t stride = params.maxSamples > 0 ? (sf.size() + params.maxSamples - 1) / params.maxSamples : 1;
  std::vector<Eigen::Vector3d> samples;
  for (size_t i = 0; i < sf.size(); i += std::max<size_t>(stride, 1)) samples.push_back(sf[i].cast<double>());

  Eigen::Matrix4d local = toLocalFrame(params.initial, origin);
  if (params.coarse != CoarseAlignment::None) {
    std::vector<double> refZ, movZ;
    Eigen::Vector3d cRef = Eigen::Vector3d::Zero(), cMov = Eigen::Vector3d::Zero();
    for (size_t s = 0; s < tree.size(); ++s) cRef += tree.point(uint32_t(s)).cast<double>(), refZ.push_back(tree.point(uint32_t(s)).z());
    for (const auto& q : samples) {
      const Eigen::Vector3d m = local.topLeftCorner<3, 3>() * q + local.topRightCorner<3, 1>();
      cMov += m, movZ.push_back(m.z());
    }
    Eigen::Vector3d shift;
    if (params.coarse == CoarseAlignment::Centroid)
      shift = cRef / double(tree.size()) - cMov / double(samples.size());
    else
      shift = Eigen::Vector3d(0, 0, percentile(refZ, 0.05) - percentile(movZ, 0.05));
    local.topRightCorner<3, 1>() += shift;
  }

  Normals normals{std::vector<Eigen::Vector3f>(tree.size()), std::vector<float>(tree.size(), 1.0f),
                  std::vector<uint8_t>(tree.size(), 0)};
  IcpResult res;
  res.samples = samples.size();
  const double rotTol = params.rotationToleranceDeg * kDeg;
  for (int it = 0; it < params.maxIterations; ++it) {
    progress.check(double(it) / params.maxIterations, "aligning: ICP");
    const Pairs pr = evaluate(samples, local.topLeftCorner<3, 3>(), local.topRightCorner<3, 1>(), tree, normals, params);
    if (it == 0) res.initialRmsM = pr.rmsAll;
    if (pr.inliers < 6)
      throwProcessing("align", "only " + std::to_string(pr.inliers) + " points of the map lie within " +
                                   std::to_string(params.maxCorrespondenceM) + " m of a reference surface",
                      "the maps do not overlap at this starting position: raise --max-distance or give --initial-shift");
    const Step st = solveStep(pr, tree, normals);
    local = st.delta * local;
    res.iterations = it + 1;
    res.constraint = st.constraint;
    // Re-orthonormalise: thousands of tiny rotations must stay a rotation.
    const Eigen::Quaterniond q(Eigen::Matrix3d(local.topLeftCorner<3, 3>()));
    local.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
    if (st.moveM < params.translationToleranceM && st.turnRad < rotTol) {
      res.converged = true;
      break;
    }
  }
  const Pairs fin = evaluate(samples, local.topLeftCorner<3, 3>(), local.topRightCorner<3, 1>(), tree, normals, params);
  res.rmsM = fin.rmsInliers;
  res.inliers = fin.inliers;
  res.inlierFraction = samples.empty() ? 0 : double(fin.inliers) / double(samples.size());
  res.transform = toOriginalFrame(local, origin);
  progress.check(1, "aligning: ICP");
  return res;
}

}  // namespace cc
