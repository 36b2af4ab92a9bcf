#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

using namespace cc;

namespace {

// Blobs of points on a lattice of spacing 0.02 m (linked at tolerance 0.03) centred at given positions, far apart.
Map latticeBlobs(const std::vector<Eigen::Vector3d>& centres, int side, std::vector<int>& truth) {
  std::vector<Eigen::Vector3d> pts;
  truth.clear();
  for (size_t c = 0; c < centres.size(); ++c)
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < 3; ++k) {
          pts.push_back(centres[c] + Eigen::Vector3d(i, j, k) * 0.02);
          truth.push_back(int(c));
        }
  return mapFromOriginal(pts);
}

}  // namespace

TEST(Euclidean, SeparatedBlobsExactMembership) {
  std::vector<int> truth;
  // Gaps: blob 0 ends at x = 0.18, blob 1 starts at 0.25 (gap 0.07 > tolerance).
  Map m = latticeBlobs({{500000, 5000000, 50}, {500000.25, 5000000, 50}, {500000, 5000000.5, 50.3}}, 10, truth);
  // A lone noise point and a pair, both far from everything.
  const size_t base = m.size();
  m.points.push_back(m.points[0] + Eigen::Vector3f(5, 5, 0));
  m.points.push_back(m.points[0] + Eigen::Vector3f(-5, 5, 0));
  m.points.push_back(m.points[0] + Eigen::Vector3f(-5, 5.01f, 0));
  EuclideanClusterParams p;
  p.toleranceM = 0.03;
  p.minPoints = 3;
  const ClusterSet cs = euclideanClusters(m, allIndices(m), p);
  ASSERT_EQ(cs.clusters.size(), 3u);
  EXPECT_EQ(cs.droppedSmall, 2u);
  EXPECT_EQ(cs.droppedPoints, 3u);
  for (size_t c = 0; c < 3; ++c) {
    ASSERT_EQ(cs.clusters[c].size(), 300u);
    for (uint32_t i : cs.clusters[c]) {
      ASSERT_LT(i, base);
      EXPECT_EQ(truth[i], int(c));
    }
  }
  p.maxPoints = 100;
  const ClusterSet none = euclideanClusters(m, allIndices(m), p);
  EXPECT_TRUE(none.clusters.empty());
  EXPECT_EQ(none.droppedLarge, 3u);
}

TEST(Euclidean, ChainAcrossColumnsAndDiagonal) {
  // A diagonal chain with steps of 0.05 (tolerance 0.06) crosses many grid columns in x and y, and a vertical
  // chain above it links through z only.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 40; ++i) pts.push_back({i * 0.05 / std::sqrt(2.0), -i * 0.05 / std::sqrt(2.0), 0});
  for (int i = 1; i < 20; ++i) pts.push_back({0, 0, i * 0.055});
  pts.push_back({0.5, 0.5, 0});  // alone
  const Map m = mapFromOriginal(pts);
  EuclideanClusterParams p;
  p.toleranceM = 0.06;
  p.minPoints = 1;
  const ClusterSet cs = euclideanClusters(m, allIndices(m), p);
  ASSERT_EQ(cs.clusters.size(), 2u);
  EXPECT_EQ(cs.clusters[0].size(), 59u);
  EXPECT_EQ(cs.clusters[1].size(), 1u);
}

TEST(Euclidean, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Eigen::Vector3d> pts(600);
  for (auto& q : pts) q = {U(rng) * 2, U(rng) * 2, U(rng) * 0.3};
  const Map m = mapFromOriginal(pts);
  const double tol = 0.07;
  // Brute-force single linkage by flood fill.
  std::vector<int> lab(pts.size(), -1);
  int nl = 0;
  for (size_t s = 0; s < pts.size(); ++s) {
    if (lab[s] >= 0) continue;
    std::vector<size_t> st{s};
    lab[s] = nl;
    while (!st.empty()) {
      const size_t a = st.back();
      st.pop_back();
      for (size_t b = 0; b < pts.size(); ++b)
        if (lab[b] < 0 && (m.points[a] - m.points[b]).cast<double>().norm() <= tol) {
          lab[b] = nl;
          st.push_back(b);
        }
    }
    ++nl;
  }
  EuclideanClusterParams p;
  p.toleranceM = tol;
  p.minPoints = 1;
  const ClusterSet cs = euclideanClusters(m, allIndices(m), p);
  ASSERT_EQ(int(cs.clusters.size()), nl);
  for (const auto& c : cs.clusters)
    for (uint32_t i : c) EXPECT_EQ(lab[i], lab[c.front()]);
}

TEST(Euclidean, Validation) {
  const Map m = mapFromOriginal({{0, 0, 0}, {1, 0, 0}});
  EuclideanClusterParams p;
  p.toleranceM = 0;
  EXPECT_THROW(euclideanClusters(m, allIndices(m), p), Error);
  p.toleranceM = 0.1;
  EXPECT_THROW(euclideanClusters(m, {}, p), Error);
  p.minPoints = 10;
  p.maxPoints = 5;
  EXPECT_THROW(euclideanClusters(m, allIndices(m), p), Error);
}

namespace {
Map gaussianBlobs(const std::vector<Eigen::Vector2d>& c, int per, double sd, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0, sd);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& q : c)
    for (int i = 0; i < per; ++i) pts.push_back({q.x() + N(rng), q.y() + N(rng), N(rng)});
  return mapFromOriginal(pts);
}
}  // namespace

TEST(KMeans, WellSeparatedGaussianBlobs) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) c.push_back({500000 + i * 3.0, 5000000 + j * 2.0});
  const Map m = gaussianBlobs(c, 400, 0.15, 11);
  KMeansParams p;
  p.k = 12;
  const KMeansResult r = kMeans(m, allIndices(m), p);
  EXPECT_TRUE(r.converged);
  std::vector<bool> used(12, false);
  for (const auto& centre : r.centres) {
    const Eigen::Vector2d o = centre.head<2>() + m.offset.head<2>();
    double best = 1e9;
    size_t bi = 0;
    for (size_t t = 0; t < c.size(); ++t)
      if ((c[t] - o).norm() < best) best = (c[t] - o).norm(), bi = t;
    EXPECT_LT(best, 0.03);  // sd / sqrt(400) = 0.0075 per axis
    EXPECT_FALSE(used[bi]);
    used[bi] = true;
  }
  // Every member of a true blob shares one label.
  for (int b = 0; b < 12; ++b)
    for (int i = 1; i < 400; ++i) EXPECT_EQ(r.labels[b * 400 + i], r.labels[b * 400]);
}

TEST(KMeans, DeterministicForASeedAndSameAsPlainLloyd) {
  const Map m = gaussianBlobs({{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}}, 300, 0.3, 2);  // overlapping
  KMeansParams p;
  p.k = 5;
  p.seed = 7;
  p.toleranceM = 0;
  p.relativeTolerance = 0;  // run to the fixed point
  const KMeansResult a = kMeans(m, allIndices(m), p);
  const KMeansResult b = kMeans(m, allIndices(m), p);
  EXPECT_EQ(a.labels, b.labels);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(a.centres[j], b.centres[j]);
  // At convergence every point is at its nearest centre (the Lloyd fixed point) and centres are member means.
  for (size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector2d q = m.points[i].head<2>().cast<double>();
    const double own = (q - a.centres[a.labels[i]].head<2>()).norm();
    for (int j = 0; j < 5; ++j) EXPECT_LE(own, (q - a.centres[j].head<2>()).norm() + 1e-9);
  }
  std::vector<Eigen::Vector2d> mean(5, Eigen::Vector2d::Zero());
  for (size_t i = 0; i < m.size(); ++i) mean[a.labels[i]] += m.points[i].head<2>().cast<double>();
  for (int j = 0; j < 5; ++j) EXPECT_LT((mean[j] / double(a.sizes[j]) - a.centres[j].head<2>()).norm(), 1e-9);
}

TEST(KMeans, Validation) {
  const Map m = mapFromOriginal({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  KMeansParams p;
  p.k = 4;
  EXPECT_THROW(kMeans(m, allIndices(m), p), Error);  // k > points
  p.k = 0;
  EXPECT_THROW(kMeans(m, allIndices(m), p), Error);
  p.k = 1;
  EXPECT_THROW(kMeans(m, {}, p), Error);
  p.maxIterations = 0;
  EXPECT_THROW(kMeans(m, allIndices(m), p), Error);
  const Map dup = mapFromOriginal({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  p.maxIterations = 10;
  p.k = 2;
  EXPECT_THROW(kMeans(dup, allIndices(dup), p), Error);  // fewer distinct points than k
}

TEST(KMeans, SplitsTouchingPlants) {
  // Four touching discs of radius 0.15 spaced 0.28 apart (seed 001: K = 4).
  std::vector<Eigen::Vector3d> pts;
  for (int c = 0; c < 4; ++c)
    for (int i = -15; i <= 15; ++i)
      for (int j = -15; j <= 15; ++j)
        if (i * i + j * j <= 225) pts.push_back({c * 0.28 + i * 0.01, j * 0.01, 0.2});
  const Map m = mapFromOriginal(pts);
  const auto parts = splitWithKMeans(m, allIndices(m), 4);
  ASSERT_EQ(parts.size(), 4u);
  std::vector<double> cx;
  for (const auto& part : parts) {
    double s = 0;
    for (uint32_t i : part) s += m.points[i].x() + m.offset.x();
    cx.push_back(s / part.size());
  }
  std::sort(cx.begin(), cx.end());
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(cx[c], c * 0.28, 0.02);
}

TEST(PlantingSplit, CutsClustersSpanningPositions) {
  // Plants at nominal positions 0.4 k along a row at 30 degrees; plants 1 and 2 touch and form one cluster.
  const Eigen::Vector2d u(std::cos(M_PI / 6), std::sin(M_PI / 6));
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> truth;
  for (int k = 0; k < 4; ++k)
    for (int i = -12; i <= 12; ++i)
      for (int j = -5; j <= 5; ++j) {
        const Eigen::Vector2d q = (0.1 + 0.4 * k + i * 0.01) * u + j * 0.01 * Eigen::Vector2d(-u.y(), u.x());
        pts.push_back({q.x(), q.y(), 0});
        truth.push_back(k);
      }
  const Map m = mapFromOriginal(pts);
  std::vector<Indices> clusters(3);
  for (uint32_t i = 0; i < m.size(); ++i) clusters[truth[i] == 0 ? 0 : (truth[i] == 3 ? 2 : 1)].push_back(i);
  PlantingSplitParams p;
  p.rowDirection = u;
  p.plantingDistanceM = 0.4;
  const auto out = splitByPlantingDistance(m, clusters, p);
  ASSERT_EQ(out.size(), 4u);
  for (const auto& c : out)
    for (uint32_t i : c) EXPECT_EQ(truth[i], truth[c.front()]);
  EXPECT_NEAR(principalDirectionXY(m, allIndices(m)).dot(u), 1.0, 1e-6);
  p.plantingDistanceM = 0;
  EXPECT_THROW(splitByPlantingDistance(m, clusters, p), Error);
  p.plantingDistanceM = 0.4;
  p.rowDirection = Eigen::Vector2d::Zero();
  EXPECT_THROW(splitByPlantingDistance(m, clusters, p), Error);
}

TEST(Centroids, OriginalFrame) {
  const Map m = mapFromOriginal({{500000.1, 5000000.2, 100.3}, {500000.3, 5000000.4, 100.5}});
  const auto c = clusterCentroids(m, {{0, 1}});
  EXPECT_NEAR(c[0].x(), 500000.2, 1e-4);
  EXPECT_NEAR(c[0].y(), 5000000.3, 1e-4);
  EXPECT_NEAR(c[0].z(), 100.4, 1e-4);
  EXPECT_THROW(clusterCentroids(m, {{}}), Error);
}
