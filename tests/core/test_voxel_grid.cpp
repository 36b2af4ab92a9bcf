// The voxel grid's sort paths against an independent grouping (stable std::sort on (z, y, x) cells, sums in
// selection order): increasing selections (packed with the map index), shuffled ones (packed with the position),
// keys too wide to pack, clouds large enough for several parallel pieces; the same bits on 1, 2 and 3 threads; and
// the first problem of a selection reported as a serial scan would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <tuple>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/threads.h"
#include "filters/voxel_grid.h"

namespace cc {
namespace {

// Plots of canopy over a sloped ground, negative coordinates, exact duplicates and a few far points.
Map fieldCloud(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Map m;
  while (m.points.size() < n) {
    const float t = u(rng), x = -3.f + 12.f * u(rng), y = -2.f + 8.f * u(rng);
    if (t < 0.6f) m.points.emplace_back(x, y, 0.02f * x + 0.6f * u(rng));
    else if (t < 0.95f) m.points.emplace_back(x, y, 0.02f * x + 0.01f * u(rng));
    else if (t < 0.99f && !m.points.empty()) m.points.push_back(m.points[size_t(u(rng) * float(m.points.size() - 1))]);
    else m.points.emplace_back(-30.f + 60.f * u(rng), -30.f + 60.f * u(rng), -8.f + 16.f * u(rng));
  }
  m.intensity.resize(m.size());
  m.gpsTime.resize(m.size());
  for (size_t i = 0; i < m.size(); ++i) m.intensity[i] = uint16_t(i * 7), m.gpsTime[i] = double(i);
  return m;
}

// wholeMap: idx is every point and the index-free whole-map call is checked instead.
void expectMatchesGrouping(const Map& m, const Indices& idx, double leaf, const std::string& what,
                           bool wholeMap = false, const detail::VoxelGridPaths& paths = {}) {
  std::vector<std::tuple<long, long, long>> cell(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const Eigen::Vector3d c = (m.points[idx[k]].cast<double>() / leaf).array().floor();
    cell[k] = {long(c.z()), long(c.y()), long(c.x())};
  }
  std::vector<size_t> order(idx.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cell[a] < cell[b]; });
  const Map out = wholeMap ? detail::voxelGridWith(m, VoxelGridParams{leaf}, paths)
                           : detail::voxelGridWith(m, idx, {leaf}, paths);
  size_t v = 0;
  for (size_t a = 0; a < order.size(); ++v) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t b = a;
    for (; b < order.size() && cell[order[b]] == cell[order[a]]; ++b) sum += m.points[idx[order[b]]].cast<double>();
    ASSERT_LT(v, out.size()) << what;
    const Eigen::Vector3f c = (sum / double(b - a)).cast<float>();
    ASSERT_EQ(out.points[v], c) << what << " voxel " << v;
    ASSERT_EQ(out.intensity[v], m.intensity[idx[order[a]]]) << what << " voxel " << v;
    ASSERT_EQ(out.gpsTime[v], m.gpsTime[idx[order[a]]]) << what << " voxel " << v;
    a = b;
  }
  EXPECT_EQ(out.size(), v) << what;
}

struct Selections {
  Indices all, increasing, shuffled;
};

Selections selectionsOf(const Map& m, uint32_t seed) {
  Selections s;
  s.all = allIndices(m);
  std::mt19937 rng(seed);
  for (uint32_t i = 0; i < m.size(); ++i)
    if (rng() % 3 != 0) s.increasing.push_back(i);
  s.shuffled = s.increasing;
  std::shuffle(s.shuffled.begin(), s.shuffled.end(), rng);
  return s;
}

TEST(VoxelGridEquivalence, EverySelectionKindAndKeyWidthMatchesAStableGrouping) {
  const Map m = fieldCloud(4000, 3);
  const Selections s = selectionsOf(m, 4);
  // 1e-4 m over about 60 x 60 x 16 m needs keys of some 56 bits: with a 12-bit payload they no longer pack into
  // 64 bits and take the pair sort.
  for (double leaf : {0.02, 0.3, 1e-4}) {
    expectMatchesGrouping(m, s.all, leaf, "all, leaf " + std::to_string(leaf));
    expectMatchesGrouping(m, s.increasing, leaf, "increasing, leaf " + std::to_string(leaf));
    expectMatchesGrouping(m, s.shuffled, leaf, "shuffled, leaf " + std::to_string(leaf));
  }
}

TEST(VoxelGridEquivalence, TheWholeMapCallMatchesAStableGrouping) {
  const Map small = fieldCloud(4000, 3);
  for (double leaf : {0.02, 0.3, 1e-4})
    expectMatchesGrouping(small, allIndices(small), leaf, "whole map, leaf " + std::to_string(leaf), true);
  const Map large = fieldCloud(400000, 5);
  expectMatchesGrouping(large, allIndices(large), 0.05, "whole map of several pieces", true);
}

// Large selections sort in two rounds of bucket ranges; lowered thresholds run them here, including a round
// boundary inside the first bucket range and rounds of very unequal sizes (a few far points).
TEST(VoxelGridEquivalence, EightByteWordsMatchAStableGrouping) {
  detail::VoxelGridPaths eight;
  eight.splitWordBits = 0;
  const Map m = fieldCloud(4000, 3);
  const Selections s = selectionsOf(m, 4);
  for (double leaf : {0.02, 0.3}) {
    expectMatchesGrouping(m, s.all, leaf, "8-byte all, leaf " + std::to_string(leaf), false, eight);
    expectMatchesGrouping(m, s.all, leaf, "8-byte whole map, leaf " + std::to_string(leaf), true, eight);
    expectMatchesGrouping(m, s.shuffled, leaf, "8-byte shuffled, leaf " + std::to_string(leaf), false, eight);
  }
}

TEST(VoxelGridEquivalence, SelectionsSortedInTwoRoundsMatchAStableGrouping) {
  const Map m = fieldCloud(400000, 11);
  const Selections s = selectionsOf(m, 12);
  for (size_t oneRound : {size_t(1000), size_t(300000)}) {
    detail::VoxelGridPaths rounds;
    rounds.splitWordBits = 0;  // rounds are for 8-byte words
    rounds.oneRoundPoints = oneRound;
    const std::string r = " (one round up to " + std::to_string(oneRound) + ")";
    expectMatchesGrouping(m, s.all, 0.05, "all" + r, false, rounds);
    expectMatchesGrouping(m, s.all, 0.05, "whole map" + r, true, rounds);
    expectMatchesGrouping(m, s.increasing, 0.02, "increasing" + r, false, rounds);
    expectMatchesGrouping(m, s.shuffled, 0.02, "shuffled" + r, false, rounds);
    const Map tiny = fieldCloud(3000, 13);
    expectMatchesGrouping(tiny, allIndices(tiny), 0.3, "tiny" + r, true, rounds);
  }
}

TEST(VoxelGridEquivalence, CloudsOfSeveralParallelPiecesMatchAStableGrouping) {
  const Map m = fieldCloud(400000, 5);
  const Selections s = selectionsOf(m, 6);
  expectMatchesGrouping(m, s.all, 0.05, "all");
  expectMatchesGrouping(m, s.shuffled, 0.02, "shuffled");
}

bool sameBits(const Map& a, const Map& b) {
  return a.size() == b.size() && !std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(a.points[0])) &&
         a.intensity == b.intensity && a.gpsTime == b.gpsTime;
}

TEST(VoxelGridThreads, SameBitsOnOneTwoAndThreeThreads) {
  const Map m = fieldCloud(400000, 7);
  const Selections s = selectionsOf(m, 8);
  for (const Indices* idx : {&s.all, &s.shuffled})
    for (double leaf : {0.01, 0.05}) {
      setMaxThreads(1);
      const Map one = voxelGrid(m, *idx, {leaf});
      setMaxThreads(2);
      const Map two = voxelGrid(m, *idx, {leaf});
      setMaxThreads(3);
      const Map three = voxelGrid(m, *idx, {leaf});
      detail::VoxelGridPaths twoRounds;
      twoRounds.oneRoundPoints = 1000;
      twoRounds.splitWordBits = 0;
      const Map rounds = detail::voxelGridWith(m, *idx, {leaf}, twoRounds);
      setMaxThreads(1);
      const Map roundsOne = detail::voxelGridWith(m, *idx, {leaf}, twoRounds);
      setMaxThreads(0);
      EXPECT_TRUE(sameBits(one, rounds)) << "leaf " << leaf << ", two rounds";
      EXPECT_TRUE(sameBits(one, roundsOne)) << "leaf " << leaf << ", two rounds on one thread";
      EXPECT_GT(one.size(), 100000u);
      EXPECT_TRUE(sameBits(one, two)) << "leaf " << leaf;
      EXPECT_TRUE(sameBits(one, three)) << "leaf " << leaf;
    }
}

ErrorKind kindOf(const Map& m, const Indices& idx) {
  try {
    voxelGrid(m, idx, {0.05});
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::Cancelled;  // no error at all
}

TEST(VoxelGrid, TheFirstProblemInSelectionOrderIsReported) {
  // 300,000 points: the selection spans two of the parallel scan's pieces, the problems sit in different ones.
  Map m = fieldCloud(300000, 9);
  Indices idx = allIndices(m);
  m.points[5].y() = NAN;
  idx[290000] = uint32_t(m.size()) + 3;
  EXPECT_EQ(kindOf(m, idx), ErrorKind::Input);
  m.points[5] = m.points[6];
  m.points[290001].z() = INFINITY;
  idx[290000] = 290000;
  idx[7] = uint32_t(m.size());
  EXPECT_EQ(kindOf(m, idx), ErrorKind::Usage);
}

}  // namespace
}  // namespace cc
