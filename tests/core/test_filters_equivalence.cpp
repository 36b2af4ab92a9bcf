// The fast filters against brute-force references on small random clouds: voxel centroids (same double sums in
// selection order, so equal to the last bit), statistical outlier removal (all-pairs k nearest distances) and
// radius outlier removal (all-pairs neighbour counts, the same float test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "cropcloud/filters.h"
#include "filters/knn_grid.h"
#include "filters/sort_network.h"

namespace cc {
namespace {

// A dense blob, a sparse sheet, duplicates and a few far points: every search path and tie rule gets exercised.
Map mixedCloud(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> blob(0.f, 0.02f);
  Map m;
  for (size_t i = 0; i < n; ++i) {
    const float t = u(rng);
    if (t < 0.5f) m.points.emplace_back(0.3f + blob(rng), 0.4f + blob(rng), 0.1f + blob(rng));
    else if (t < 0.9f) m.points.emplace_back(-1.f + 3.f * u(rng), -1.f + 2.f * u(rng), 0.02f * u(rng));
    else if (t < 0.97f && !m.points.empty()) m.points.push_back(m.points[size_t(u(rng) * float(m.points.size() - 1))]);
    else m.points.emplace_back(-20.f + 40.f * u(rng), -20.f + 40.f * u(rng), -5.f + 10.f * u(rng));
  }
  m.intensity.resize(m.size());
  for (size_t i = 0; i < m.size(); ++i) m.intensity[i] = uint16_t(i);
  return m;
}

Indices shuffledSubset(const Map& m, uint32_t seed) {
  Indices idx = allIndices(m);
  std::mt19937 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(idx.size() * 3 / 4);
  return idx;
}

TEST(VoxelGridEquivalence, CentroidsAndFirstPointsMatchABruteForceGrouping) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Map m = mixedCloud(3000, seed);
    const Indices idx = shuffledSubset(m, seed + 10);
    for (double leaf : {0.01, 0.05, 0.3}) {
      // Reference: group by floor(p / leaf) in a std::map (ordered z, then y, then x = x fastest), summing in
      // selection order.
      std::map<std::tuple<long, long, long>, std::pair<Eigen::Vector3d, std::vector<uint32_t>>> ref;
      for (uint32_t i : idx) {
        const Eigen::Vector3d c = (m.points[i].cast<double>() / leaf).array().floor();
        auto& v = ref[{long(c.z()), long(c.y()), long(c.x())}];
        if (v.second.empty()) v.first.setZero();
        v.first += m.points[i].cast<double>();
        v.second.push_back(i);
      }
      const Map out = voxelGrid(m, idx, {leaf});
      ASSERT_EQ(out.size(), ref.size()) << "seed " << seed << " leaf " << leaf;
      size_t v = 0;
      for (const auto& [key, val] : ref) {
        const Eigen::Vector3f c = (val.first / double(val.second.size())).cast<float>();
        EXPECT_EQ(out.points[v], c) << "voxel " << v;
        EXPECT_EQ(out.intensity[v], m.intensity[val.second.front()]) << "voxel " << v;
        ++v;
      }
    }
  }
}

TEST(VoxelGridEquivalence, KeysWiderThan32BitsKeepTheSameOrder) {
  // 1 mm voxels over 40 x 40 x 10 m: 4e4 * 4e4 * 1e4 cells need 64-bit keys.
  Map m = mixedCloud(500, 9);
  const Map out = voxelGrid(m, allIndices(m), {0.001});
  for (size_t v = 1; v < out.size(); ++v) {
    const Eigen::Vector3d a = (out.points[v - 1].cast<double>() / 0.001).array().floor();
    const Eigen::Vector3d b = (out.points[v].cast<double>() / 0.001).array().floor();
    EXPECT_TRUE(std::make_tuple(a.z(), a.y(), a.x()) < std::make_tuple(b.z(), b.y(), b.x())) << v;
  }
}

// Brute force: for each point the k smallest squared distances (float, as Eigen computes them) to all others.
Indices bruteForceSor(const Map& m, const Indices& idx, int k, double stdMul) {
  std::vector<double> mean(idx.size());
  std::vector<float> d2;
  for (size_t a = 0; a < idx.size(); ++a) {
    d2.clear();
    for (size_t b = 0; b < idx.size(); ++b)
      if (b != a) d2.push_back((m.points[idx[a]] - m.points[idx[b]]).squaredNorm());
    std::partial_sort(d2.begin(), d2.begin() + k, d2.end());
    double s = 0;
    for (int q = 0; q < k; ++q) s += std::sqrt(double(d2[q]));
    mean[a] = s / k;
  }
  double sum = 0, sum2 = 0;
  for (double v : mean) sum += v;
  const double mu = sum / double(mean.size());
  for (double v : mean) sum2 += (v - mu) * (v - mu);
  const double limit = mu + stdMul * std::sqrt(sum2 / double(mean.size() - 1));
  Indices kept;
  for (size_t a = 0; a < idx.size(); ++a)
    if (mean[a] <= limit) kept.push_back(idx[a]);
  return kept;
}

TEST(StatisticalOutlierEquivalence, KeptSetMatchesAllPairsKnn) {
  for (uint32_t seed : {4u, 5u}) {
    const Map m = mixedCloud(2500, seed);
    const Indices idx = shuffledSubset(m, seed + 20);
    for (int k : {1, 8, 20}) {
      const Indices ref = bruteForceSor(m, idx, k, 1.0);
      EXPECT_EQ(statisticalOutlierRemoval(m, idx, {k, 1.0}), ref) << "seed " << seed << " k " << k;
    }
  }
}

// forEachKnn's k distances of every query against all pairs, sorted.
void expectKnnMatchesAllPairs(const Map& m, const Indices& idx, int k,
                              detail::KnnScan scan = detail::KnnScan::Widest) {
  std::vector<std::vector<float>> got(idx.size());
  detail::forEachKnn(
      m, idx, k, noProgress(), "test", [&](size_t p, const float* d2) { got[p].assign(d2, d2 + k); }, scan);
  for (size_t a = 0; a < idx.size(); ++a) {
    std::vector<float> d2;
    for (size_t b = 0; b < idx.size(); ++b)
      if (b != a) d2.push_back((m.points[idx[a]] - m.points[idx[b]]).squaredNorm());
    std::partial_sort(d2.begin(), d2.begin() + k, d2.end());
    d2.resize(k);
    ASSERT_EQ(got[a], d2) << "k " << k << " point " << a;
  }
}

TEST(StatisticalOutlierEquivalence, EveryNeighbourDistanceMatchesAllPairs) {
  const Map m = mixedCloud(1500, 6);
  const Indices idx = shuffledSubset(m, 7);
  expectKnnMatchesAllPairs(m, idx, 12);
}

TEST(StatisticalOutlierEquivalence, FourAndEightWideScansGiveTheSameDistances) {
  // Machines without AVX2 take the four-wide scan: both must match all pairs, and the outlier statistic (every
  // bit of it) must be the same from each.
  const Map m = mixedCloud(1200, 11);
  const Indices idx = shuffledSubset(m, 12);
  expectKnnMatchesAllPairs(m, idx, 20, detail::KnnScan::Widest);
  expectKnnMatchesAllPairs(m, idx, 20, detail::KnnScan::FourWide);
  for (int k : {1, 7, 20, 40})
    EXPECT_EQ(detail::meanKnnDistances(m, idx, k, noProgress(), "test", detail::KnnScan::Widest),
              detail::meanKnnDistances(m, idx, k, noProgress(), "test", detail::KnnScan::FourWide))
        << "k " << k;
  if (!detail::knnEightWideScanAvailable())
    GTEST_SKIP() << "no eight-wide scan here (no AVX2, or a CROPCLOUD_NO_SIMD build): only the four-wide one was checked";
}

TEST(StatisticalOutlierEquivalence, SmallestSelectionAndAllDuplicates) {
  Map m;
  m.points = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {5, 5, 5}};
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {3, 0.5}), bruteForceSor(m, allIndices(m), 3, 0.5));
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 0.5}), (Indices{0, 1, 2}));
}

TEST(StatisticalOutlierEquivalence, LargeKMatchesAllPairs) {
  // k above the sorting networks' 32 lanes takes the general selection; every query is checked.
  const Map m = mixedCloud(700, 8);
  const Indices idx = shuffledSubset(m, 9);
  for (int k : {33, 70}) expectKnnMatchesAllPairs(m, idx, k);
}

Indices bruteForceRadius(const Map& m, const Indices& idx, double radius, int minNeighbours) {
  const float r = float(radius), r2 = r * r;
  Indices kept;
  for (size_t a = 0; a < idx.size(); ++a) {
    int count = 0;
    for (size_t b = 0; b < idx.size(); ++b)
      if (b != a && (m.points[idx[b]] - m.points[idx[a]]).squaredNorm() <= r2) ++count;
    if (count >= minNeighbours) kept.push_back(idx[a]);
  }
  return kept;
}

TEST(RadiusOutlierEquivalence, KeptSetMatchesAllPairsCounts) {
  // Radii from below the blob's spacing to wider than the sheet, counts from 0 to more than any cell holds.
  for (uint32_t seed : {4u, 5u}) {
    const Map m = mixedCloud(2500, seed);
    const Indices idx = shuffledSubset(m, seed + 30);
    for (double radius : {0.002, 0.01, 0.05, 0.3, 50.0})
      for (int minN : {0, 1, 5, 40, 3000})
        EXPECT_EQ(radiusOutlierRemoval(m, idx, {radius, minN}), bruteForceRadius(m, idx, radius, minN))
            << "seed " << seed << " radius " << radius << " n " << minN;
  }
}

TEST(RadiusOutlierEquivalence, PointsExactlyOneRadiusApartCount) {
  // A grid whose neighbours lie exactly at the radius (boundary included, as the float test has it), duplicates.
  Map m;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) m.points.emplace_back(0.25f * float(i), 0.25f * float(j), 0.f);
  m.points.push_back(m.points[5]);
  for (int minN : {1, 2, 3, 4, 5})
    EXPECT_EQ(radiusOutlierRemoval(m, allIndices(m), {0.25, minN}), bruteForceRadius(m, allIndices(m), 0.25, minN))
        << minN;
}

TEST(SortNetwork, SortsUpTo32AndKeepsTheSmallest32OfUpTo64) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> small(0, 5);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = trial % 65;
    std::vector<float> a(68);
    // Few distinct values (ties) in a third of the trials, infinities now and then.
    for (int i = 0; i < n; ++i) a[i] = trial % 3 == 0 ? float(small(rng)) : (u(rng) < 0.03f ? INFINITY : u(rng));
    std::vector<float> ref(a.begin(), a.begin() + n);
    std::sort(ref.begin(), ref.end());
    if (n <= 32) detail::sortnet::sortUpTo32(a.data(), n);
    else detail::sortnet::smallest32Of64(a.data(), n);
    ref.resize(std::min(n, 32));
    ASSERT_EQ(std::vector<float>(a.begin(), a.begin() + ref.size()), ref) << "trial " << trial << " n " << n;
  }
}

}  // namespace
}  // namespace cc
