// Plant numbers along the rows (seeds 003 and 004): hand-built rows rotated and shuffled get the numbers their
// construction gives them, row by row along the row direction; the GUI/run path (analyseSelection) numbers the
// lettuce-pots scene's plants in the generator's strip-major planting order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"
#include "cropcloud/selection.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

struct Planted {
  std::vector<Eigen::Vector2d> positions;  // shuffled
  std::vector<size_t> expected;            // expected[k] = index in positions of plant number k + 1
};

// rows x perRow plants, spacing along and between rows, the rows along angleDeg; positions jittered by up to
// jitterM and shuffled. Rows count up across the row direction turned 90 degrees counter-clockwise.
Planted planted(int rows, int perRow, double alongM, double betweenM, double angleDeg, double jitterM, uint64_t seed) {
  const double a = angleDeg * M_PI / 180;
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-u.y(), u.x()), origin(500123.4, 5000456.7);
  std::mt19937_64 rng(seed);
  auto jitter = [&] { return jitterM * (2.0 * double(rng() >> 11) * 0x1.0p-53 - 1.0); };
  std::vector<Eigen::Vector2d> ordered;
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < perRow; ++i)
      ordered.push_back(origin + (i * alongM + jitter()) * u + (r * betweenM + jitter()) * v);
  std::vector<size_t> perm(ordered.size());
  for (size_t k = 0; k < perm.size(); ++k) perm[k] = k;
  std::shuffle(perm.begin(), perm.end(), rng);
  Planted p;
  p.positions.resize(ordered.size());
  p.expected.resize(ordered.size());
  for (size_t k = 0; k < perm.size(); ++k) p.positions[perm[k]] = ordered[k], p.expected[k] = perm[k];
  return p;
}

TEST(PlantOrder, ShuffledRowsAreNumberedRowByRowAlongTheRow) {
  // Maize-like (seed 004: 0.15 m in the row, 0.75 m between rows), cabbage-like (seed 003: 0.4 / 0.75 m) and pots
  // in strips (seed 001), at angles where the rows run towards +x (angle in (-90, 90)).
  struct Case {
    int rows, perRow;
    double along, between, angle, jitter;
  };
  for (const Case& c : {Case{2, 41, 0.15, 0.75, 0.0, 0.02}, Case{4, 30, 0.40, 0.75, 25.0, 0.03},
                        Case{3, 6, 0.30, 0.60, -40.0, 0.01}, Case{1, 12, 0.30, 1.0, 70.0, 0.02}}) {
    SCOPED_TRACE(std::to_string(c.rows) + " rows of " + std::to_string(c.perRow) + " at " + std::to_string(c.angle));
    const Planted p = planted(c.rows, c.perRow, c.along, c.between, c.angle, c.jitter, 7);
    const PlantOrder o = plantsAlongRows(p.positions);
    EXPECT_EQ(o.order, p.expected);
    ASSERT_EQ(o.row.size(), p.expected.size());
    for (size_t k = 0; k < o.row.size(); ++k) EXPECT_EQ(o.row[k], int(k) / c.perRow + 1) << "plant " << k + 1;
    EXPECT_NEAR(std::atan2(o.rowDirection.y(), o.rowDirection.x()) * 180 / M_PI, c.angle, 2.0);
  }
}

TEST(PlantOrder, GivenDirectionAndToleranceAreUsed) {
  const Planted p = planted(3, 8, 0.3, 0.6, 10.0, 0.01, 3);
  PlantOrderParams q;
  // The reverse direction numbers from the other end and counts rows from the other side.
  q.rowDirection = {-std::cos(10 * M_PI / 180), -std::sin(10 * M_PI / 180)};
  EXPECT_EQ(plantsAlongRows(p.positions, q).order, p.expected) << "a direction is an axis: canonical towards +x";
  // A tolerance wider than the rows puts every plant in one row, numbered along it.
  q = {};
  q.rowToleranceM = 2.0;
  const PlantOrder one = plantsAlongRows(p.positions, q);
  EXPECT_EQ(one.row.back(), 1);
  const Eigen::Vector2d u = one.rowDirection;
  for (size_t k = 1; k < one.order.size(); ++k)
    EXPECT_LE(u.dot(p.positions[one.order[k - 1]] - p.positions[0]), u.dot(p.positions[one.order[k]] - p.positions[0]));
}

TEST(PlantOrder, EdgeCasesAndBadInput) {
  EXPECT_TRUE(plantsAlongRows({}).order.empty());
  EXPECT_EQ(plantsAlongRows({{3, 4}}).order, std::vector<size_t>{0});
  // Coincident plants keep their input order.
  EXPECT_EQ(plantsAlongRows({{1, 1}, {1, 1}, {0, 1}}).order, (std::vector<size_t>{2, 0, 1}));
  PlantOrderParams bad;
  bad.rowToleranceM = -1;
  EXPECT_THROW(plantsAlongRows({{0, 0}, {1, 0}}, bad), Error);
  bad = {};
  bad.rowDirection = {std::nan(""), 0};
  EXPECT_THROW(plantsAlongRows({{0, 0}, {1, 0}}, bad), Error);
  EXPECT_THROW(plantsAlongRows({{0, 0}, {INFINITY, 0}}), Error);
}

// The path the GUI's Plants table and `cropcloud-cli run` take: every plant of the scene, numbered as the
// generator planted them (strip by strip along +x).
TEST(PlantOrder, LettucePotsSelectionFollowsThePlantingOrder) {
  LettucePotsParams lp;
  lp.common.seed = 4;
  const LettucePotsScene s = makeLettucePots(lp);
  SelectionRoutine routine;
  routine.groundMethod = "local";
  routine.clustering = SelectionClustering::KMeans;
  routine.kmeans.k = int(s.plants.size());
  routine.potHeightM = s.potHeightM;
  routine.computeVolume = false;
  const Bounds b = originalBounds(s.map);
  const std::vector<Eigen::Vector2d> all{{b.min.x() - 1, b.min.y() - 1}, {b.max.x() + 1, b.min.y() - 1},
                                         {b.max.x() + 1, b.max.y() + 1}, {b.min.x() - 1, b.max.y() + 1}};
  const SelectionResult r = analyseSelection(s.map, all, routine, nullptr);
  ASSERT_EQ(r.traits.size(), s.plants.size());
  for (size_t k = 0; k < r.traits.size(); ++k) {
    size_t best = 0;
    for (size_t t = 1; t < s.plants.size(); ++t)
      if ((s.plants[t].centre - r.traits[k].position.head<2>()).norm() <
          (s.plants[best].centre - r.traits[k].position.head<2>()).norm())
        best = t;
    EXPECT_EQ(s.plants[best].id, int(k) + 1) << "plant number " << k + 1;
    EXPECT_LT((s.plants[best].centre - r.traits[k].position.head<2>()).norm(), 0.05);
    // The members moved with their traits.
    EXPECT_EQ(r.plants[k].size(), r.traits[k].points);
  }
}

}  // namespace
}  // namespace cc
