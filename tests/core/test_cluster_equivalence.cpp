// Euclidean clusters against a brute-force union of every pair within the tolerance, on clouds that mix a dense
// blob (whole cells join at once), a sparse sheet, exact duplicates and points just inside / outside tol.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {
namespace {

// Clusters as the header promises them: ordered by first member in selection order, members in selection order.
std::vector<Indices> bruteForce(const Map& m, const Indices& idx, double tol, size_t minPoints) {
  const size_t n = idx.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto find = [&](size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      const Eigen::Vector3f &p = m.points[idx[a]], &q = m.points[idx[b]];
      const double dx = double(p.x()) - q.x(), dy = double(p.y()) - q.y(), dz = double(p.z()) - q.z();
      if (dx * dx + dy * dy + dz * dz <= tol * tol) parent[find(a)] = find(b);
    }
  std::vector<long> slot(n, -1);
  std::vector<Indices> all;
  for (size_t a = 0; a < n; ++a) {
    const size_t r = find(a);
    if (slot[r] < 0) slot[r] = long(all.size()), all.emplace_back();
    all[size_t(slot[r])].push_back(idx[a]);
  }
  std::vector<Indices> out;
  for (auto& c : all)
    if (c.size() >= minPoints) out.push_back(std::move(c));
  return out;
}

Map mixed(uint32_t seed, size_t n, double tol) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> blob(0.f, float(2 * tol));
  Map m;
  while (m.points.size() < n) {
    const float t = u(rng);
    if (t < 0.4f) {
      m.points.emplace_back(blob(rng), blob(rng), blob(rng));
    } else if (t < 0.8f) {
      m.points.emplace_back(2.f + 30.f * float(tol) * u(rng), 30.f * float(tol) * u(rng), 0.5f * float(tol) * u(rng));
    } else if (t < 0.9f && !m.points.empty()) {
      m.points.push_back(m.points[size_t(u(rng) * float(m.points.size() - 1))]);
    } else {
      // A pair at a distance a hair below or above tol, along a random direction.
      Eigen::Vector3f d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
      d.normalize();
      const Eigen::Vector3f o(-3.f + 6.f * u(rng), 5.f + 6.f * u(rng), 6.f * u(rng));
      m.points.push_back(o);
      m.points.push_back(o + d * float(tol) * (u(rng) < 0.5f ? 0.9999f : 1.0001f));
    }
  }
  return m;
}

TEST(EuclideanEquivalence, MatchesBruteForcePairUnion) {
  for (uint32_t seed : {1u, 2u, 3u})
    for (double tol : {0.01, 0.075}) {
      const Map m = mixed(seed, 2500, tol);
      Indices idx = allIndices(m);
      std::mt19937 rng(seed);
      std::shuffle(idx.begin(), idx.end(), rng);
      EuclideanClusterParams p;
      p.toleranceM = tol;
      p.minPoints = 2;
      const ClusterSet cs = euclideanClusters(m, idx, p);
      EXPECT_EQ(cs.clusters, bruteForce(m, idx, tol, 2)) << "seed " << seed << " tol " << tol;
    }
}

TEST(EuclideanEquivalence, DenseBlobIsOneCluster) {
  // 6,000 points in a 4 cm ball at 1 cm tolerance: every cell joins whole; one cluster, no stragglers.
  std::mt19937 rng(4);
  std::normal_distribution<float> g(0.f, 0.01f);
  Map m;
  for (int i = 0; i < 6000; ++i) m.points.emplace_back(g(rng), g(rng), g(rng));
  EuclideanClusterParams p;
  p.toleranceM = 0.01;
  p.minPoints = 1;
  const ClusterSet cs = euclideanClusters(m, allIndices(m), p);
  EXPECT_EQ(cs.clusters, bruteForce(m, allIndices(m), 0.01, 1));
}

// A sparse canopy-like layer (well under one point per tol / sqrt(3) cell, so the column layout runs), with exact
// duplicates, pairs a hair inside / outside tol across column edges, and z spread so windows matter.
Map sparseLayer(uint32_t seed, size_t n, double tol, double widthM) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Map m;
  while (m.points.size() < n) {
    const float t = u(rng);
    const Eigen::Vector3f o(float(widthM) * u(rng), float(widthM) * u(rng), float(8 * tol) * u(rng) * u(rng));
    if (t < 0.8f) {
      m.points.push_back(o);
    } else if (t < 0.85f && !m.points.empty()) {
      m.points.push_back(m.points[size_t(u(rng) * float(m.points.size() - 1))]);
    } else {
      Eigen::Vector3f d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
      d.normalize();
      m.points.push_back(o);
      m.points.push_back(o + d * float(tol) * (u(rng) < 0.5f ? 0.99999f : 1.00001f));
    }
  }
  return m;
}

TEST(EuclideanEquivalence, SparseColumnsMatchBruteForce) {
  for (uint32_t seed : {5u, 6u})
    for (double tol : {0.02, 0.075}) {
      const Map m = sparseLayer(seed, 3000, tol, 40 * tol);
      Indices idx = allIndices(m);
      std::mt19937 rng(seed);
      std::shuffle(idx.begin(), idx.end(), rng);
      EuclideanClusterParams p;
      p.toleranceM = tol;
      p.minPoints = 1;
      EXPECT_EQ(euclideanClusters(m, idx, p).clusters, bruteForce(m, idx, tol, 1)) << "seed " << seed << " tol " << tol;
    }
}

TEST(EuclideanEquivalence, WideSparseExtentMatchesBruteForce) {
  // Groups of points kilometres apart at a 1 cm tolerance: a table of every column would hold ~10^11 entries, so
  // the occupied columns come from the sort instead; same clusters either way.
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<Eigen::Vector3d> pts;
  for (int g = 0; g < 40; ++g) {
    const Eigen::Vector3d o(5000.0 * u(rng), 5000.0 * u(rng), 10.0 * u(rng));
    for (int i = 0; i < 30; ++i) pts.push_back(o + Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)));
  }
  const Map m = mapFromOriginal(pts);
  EuclideanClusterParams p;
  p.toleranceM = 0.01;
  p.minPoints = 1;
  EXPECT_EQ(euclideanClusters(m, allIndices(m), p).clusters, bruteForce(m, allIndices(m), 0.01, 1));
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

TEST(KMeansConvergence, AdjacentElongatedPlotsConvergeByTheRelativeRule) {
  // 6 x 4 plots of 4 x 1.5 m with 0.8 / 0.4 m alleys, k = 24: the 1 mm rule alone kept centres sliding for the
  // whole iteration budget (the SSE optimum splits long plots); the relative rule stops while they settle.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Eigen::Vector3d> pts;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 6; ++c)
      for (int i = 0; i < 500; ++i) pts.push_back({c * 4.8 + 4 * U(rng), r * 1.9 + 1.5 * U(rng), U(rng)});
  const Map m = mapFromOriginal(pts);
  KMeansParams p;
  p.k = 24;
  const KMeansResult r = kMeans(m, allIndices(m), p);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.iterations, p.maxIterations);
  // Converged means the centres hardly move any more: one more round from them changes little.
  KMeansParams strict = p;
  strict.relativeTolerance = 0;
  strict.toleranceM = 0;
  strict.maxIterations = 1000;
  const KMeansResult fixedPoint = kMeans(m, allIndices(m), strict);
  EXPECT_LT(r.inertia, fixedPoint.inertia * 1.05);
}

TEST(KMeansConvergence, NonFiniteCoordinateIsAnInputError) {
  Map m = mapFromOriginal({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  m.points[2].y() = std::numeric_limits<float>::quiet_NaN();
  KMeansParams p;
  p.k = 2;
  try {
    kMeans(m, allIndices(m), p);
    ADD_FAILURE() << "no error on a NaN coordinate";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
  }
}

TEST(KMeansConvergence, NegativeRelativeToleranceThrows) {
  const Map m = mapFromOriginal({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  KMeansParams p;
  p.k = 2;
  p.relativeTolerance = -1;
  EXPECT_THROW(kMeans(m, allIndices(m), p), Error);
}

}  // namespace
}  // namespace cc
