// The single-plant pipeline's outlier step swept over its rule and parameters (issue 14): on generated potted
// plants with and without scattered outliers, generated maize rows, and the real lettuce and maize scans when
// ../shared/data/real is there. Prints, per scene and rule, the share of floor / plant points kept, the stray
// points removed, the plants found and the height error; the figures cited by defaultPlantOutliers().
// Usage: bench_plant_outliers [all|real|clean|noisy|maize] [REAL_DATA_DIR]. The rules are applied here to the
// core's mean kNN distances ("sor": mean + sd x sigma; "spacing": factor x median), as statisticalOutlierRemoval
// applies them. A figure-printing sweep, not a speed benchmark: minutes on 2 cores.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/noisy_pot.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plants.h"
#include "cropcloud/synth.h"
#include "filters/knn_grid.h"

using namespace cc;

namespace {

struct Rule {
  std::string name;
  int k;
  double sd;      // SOR multiplier; < 0: unused
  double factor;  // spacing factor: keep mean distance <= factor * median; <= 0: unused
};

std::vector<uint8_t> keepMask(const std::vector<double>& m, const Rule& r) {
  double sum = 0, sum2 = 0;
  for (double v : m) sum += v;
  const double mean = sum / double(m.size());
  for (double v : m) sum2 += (v - mean) * (v - mean);
  const double sd = std::sqrt(sum2 / double(m.size() - 1));
  std::vector<double> s = m;
  std::nth_element(s.begin(), s.begin() + long(s.size() / 2), s.end());
  const double med = s[s.size() / 2];
  double limit = INFINITY;
  if (r.sd >= 0) limit = mean + r.sd * sd;
  if (r.factor > 0) limit = r.sd >= 0 ? std::max(limit, r.factor * med) : r.factor * med;
  std::vector<uint8_t> keep(m.size());
  for (size_t i = 0; i < m.size(); ++i) keep[i] = m[i] <= limit;
  return keep;
}

std::vector<Rule> rules() {
  std::vector<Rule> out{{"none", 0, -1, 0}, {"sor", 6, 1.5, 0}, {"sor", 20, 2, 0}, {"sor", 30, 3, 0}};
  for (int k : {3, 6, 10})
    for (double f : {3.0, 4.0, 5.0, 6.0}) out.push_back({"spacing", k, -1, f});
  return out;
}

std::vector<double> meanDistances(const Map& m, int k) {
  return detail::meanKnnDistances(m, allIndices(m), k, noProgress(), "sweep");
}

Indices keptIndices(const std::vector<uint8_t>& keep) {
  Indices out;
  for (size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) out.push_back(uint32_t(i));
  return out;
}

void pots(bool strays) {
  std::printf("# %s potted plants: scene rule k sd factor floorKept plantKept straysRemoved plants heightErr_mm "
              "widthErr_mm\n", strays ? "noisy" : "clean");
  for (double jitter : {0.004, 0.001, -1.0})
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      const test::NoisyPot pot = test::noisyPot(seed, jitter, strays ? 1 : 0);
      std::vector<std::vector<double>> dist(31);
      for (const Rule& r : rules()) {
        std::vector<uint8_t> keep(pot.map.size(), 1);
        if (r.k > 0) {
          if (dist[size_t(r.k)].empty()) dist[size_t(r.k)] = meanDistances(pot.map, r.k);
          keep = keepMask(dist[size_t(r.k)], r);
        }
        size_t n[3] = {0, 0, 0}, kept[3] = {0, 0, 0};
        for (size_t i = 0; i < keep.size(); ++i) ++n[pot.kind[i]], kept[pot.kind[i]] += keep[i];
        const Indices idx = keptIndices(keep);
        size_t plants = 0;
        double herr = NAN, werr = NAN;
        try {
          const GroundModel g = fitGroundByName(pot.map, idx, "auto");
          const PlantDetection d = detectPlants(pot.map, idx, g, PlantDetectionParams{});
          plants = d.traits.size();
          size_t big = 0;
          for (size_t q = 1; q < d.traits.size(); ++q)
            if (d.traits[q].points > d.traits[big].points) big = q;
          if (plants) herr = 1000 * (d.traits[big].heightM - pot.pointsHeightM),
                      werr = 1000 * (d.traits[big].crownWidthM - pot.crownWidthM);
        } catch (const std::exception& e) {
          std::printf("#   error %s\n", e.what());
        }
        std::printf("pot%c s%llu j%.4f %s %d %.1f %.1f %.4f %.4f %.4f %zu %.1f %.1f\n", strays ? 'N' : 'C',
                    (unsigned long long)seed, pot.jitterM, r.name.c_str(), r.k, r.sd, r.factor,
                    double(kept[0]) / double(n[0]), double(kept[1]) / double(n[1]),
                    n[2] ? 1 - double(kept[2]) / double(n[2]) : 0.0, plants, herr, werr);
        std::fflush(stdout);
      }
    }
}

void maize() {
  std::printf("# maize rows: scene rule k sd factor groundKept plantKept found/truth\n");
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    MaizeRowsParams p;
    p.common.seed = seed;
    const MaizeRowsScene s = makeMaizeRows(p);
    std::vector<std::vector<double>> dist(31);
    for (const Rule& r : rules()) {
      std::vector<uint8_t> keep(s.map.size(), 1);
      if (r.k > 0) {
        if (dist[size_t(r.k)].empty()) dist[size_t(r.k)] = meanDistances(s.map, r.k);
        keep = keepMask(dist[size_t(r.k)], r);
      }
      size_t n[2] = {0, 0}, kept[2] = {0, 0};
      for (size_t i = 0; i < keep.size(); ++i) ++n[s.isGround[i] ? 0 : 1], kept[s.isGround[i] ? 0 : 1] += keep[i];
      const Indices idx = keptIndices(keep);
      size_t found = 0;
      try {
        const GroundModel g = fitGroundByName(s.map, idx, "auto");
        PlantDetectionParams pp;
        pp.clustering = PlantClustering::StemPeaks;
        pp.plantingDistanceM = p.plantSpacingM;
        const PlantDetection d = detectPlants(s.map, idx, g, pp);
        for (const Eigen::Vector3d& t : s.plants) {
          bool hit = false;
          for (const Eigen::Vector3d& e : d.stems) hit |= (e - t).head<2>().norm() < 0.05;
          found += hit;
        }
      } catch (const std::exception& e) {
        std::printf("#   error %s\n", e.what());
      }
      std::printf("maize s%llu %s %d %.1f %.1f %.4f %.4f %.3f\n", (unsigned long long)seed, r.name.c_str(), r.k, r.sd,
                  r.factor, double(kept[0]) / double(n[0]), double(kept[1]) / double(n[1]),
                  double(found) / double(s.plants.size()));
      std::fflush(stdout);
    }
  }
}

// A real file: share kept, and the height of the kept points above the file's lowest point against that of all.
void real(const std::string& path) {
  if (!std::filesystem::exists(path)) return;
  const Map m = readMap(path);
  float zlo = INFINITY, zhi = -INFINITY;
  for (const auto& q : m.points) zlo = std::min(zlo, q.z()), zhi = std::max(zhi, q.z());
  std::printf("# %s: %zu points, z %.4f..%.4f: rule k sd factor kept height_mm (all %.1f) median_m_mm\n",
              path.c_str(), m.size(), zlo, zhi, 1000.0 * (zhi - zlo));
  std::vector<std::vector<double>> dist(31);
  for (const Rule& r : rules()) {
    if (r.k == 0) continue;
    if (dist[size_t(r.k)].empty()) dist[size_t(r.k)] = meanDistances(m, r.k);
    const std::vector<uint8_t> keep = keepMask(dist[size_t(r.k)], r);
    size_t kept = 0;
    float top = -INFINITY;
    for (size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) ++kept, top = std::max(top, m.points[i].z());
    std::vector<double> s = dist[size_t(r.k)];
    std::nth_element(s.begin(), s.begin() + long(s.size() / 2), s.end());
    std::printf("real %s %s %d %.1f %.1f %.4f %.1f %.2f\n", std::filesystem::path(path).filename().c_str(),
                r.name.c_str(), r.k, r.sd, r.factor, double(kept) / double(m.size()), 1000.0 * (top - zlo),
                1000 * s[s.size() / 2]);
  }
  // The 10 highest points and their mean distance to 6 and 20 neighbours against the medians.
  std::vector<size_t> order(m.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::partial_sort(order.begin(), order.begin() + 10, order.end(),
                    [&](size_t a, size_t b) { return m.points[a].z() > m.points[b].z(); });
  for (int q = 0; q < 10; ++q)
    std::printf("#   top %d z %.4f m3 %.2f mm m6 %.2f mm\n", q, m.points[order[size_t(q)]].z(),
                1000 * dist[3][order[size_t(q)]], 1000 * dist[6][order[size_t(q)]]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  const std::string data = argc > 2 ? argv[2] : "/work/shared/data/real";
  if (what == "all" || what == "real") {
    real(data + "/lettuce-cos/pc-plant.pcd");
    real(data + "/maize-potted-polycam/15.2.23_20.ply");
    real(data + "/maize-potted-polycam/15.2.23_19.ply");
    real(data + "/maize-potted-polycam/28.2.23_3_edited.txt");
    real(data + "/maize-field-tls/pointcnn_test.txt");
  }
  if (what == "all" || what == "clean") pots(false);
  if (what == "all" || what == "noisy") pots(true);
  if (what == "all" || what == "maize") maize();
  return 0;
}
