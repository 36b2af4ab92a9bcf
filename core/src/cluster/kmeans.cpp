// k-means: k-means++ seeding on a deterministic sample, then Lloyd iterations with Hamerly's bounds. Each point
// keeps an upper bound on the distance to its centre and a lower bound on the distance to any other centre; when
// the upper bound is below max(lower bound, half the distance from its centre to the nearest other centre) the
// assignment cannot change and the point costs nothing. The result is that of plain Lloyd from the same seeds.
#include <algorithm>
#include <cmath>
#include <random>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {

namespace {

double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

template <int D>
struct Lloyd {
  const std::vector<float>& x;  // n * D: the map's floats; every use widens to double, as if stored as double
  size_t n;
  int k;
  std::vector<double> c;  // k * D

  double dist2(size_t i, int j) const {
    double s = 0;
    for (int d = 0; d < D; ++d) {
      const double t = double(x[i * D + d]) - c[size_t(j) * D + d];
      s += t * t;
    }
    return s;
  }
  double centreDist(int a, int b) const {
    double s = 0;
    for (int d = 0; d < D; ++d) {
      const double t = c[size_t(a) * D + d] - c[size_t(b) * D + d];
      s += t * t;
    }
    return std::sqrt(s);
  }
  // Nearest centre of point i, the runner-up j2 and a lower bound l3 on the distance to every other centre,
  // searching only the centres that can be nearer than its current centre c: by the triangle
  // inequality a centre q with |c - q| >= 2 |x - c| cannot be nearer. nbr[c] lists the other centres by ascending
  // distance from c. The nearest is decided by the same comparisons as with a single lower bound.
  void boundedSearch(size_t i, int& a, int& j2, double& l3, double slackM,
                     const std::vector<std::vector<std::pair<double, int>>>& nbr) const {
    const int c = a;
    const double dc = std::sqrt(dist2(i, c));
    double b1 = dc, b2 = HUGE_VAL, b3 = HUGE_VAL;
    int best = c, second = c;
    const auto& list = nbr[c];
    size_t q = 0;
    for (; q < list.size() && list[q].first < 2 * dc; ++q) {
      const double d = std::sqrt(dist2(i, list[q].second));
      if (d < b1) {
        b3 = b2, b2 = b1, second = best;
        b1 = d;
        best = list[q].second;
      } else if (d < b2) {
        b3 = b2, b2 = d, second = list[q].second;
      } else if (d < b3) {
        b3 = d;
      }
    }
    // Centres up to slackM farther only tighten the bounds (they cannot be nearer than c), so that l3 outlives a
    // few rounds of moves.
    for (; q < list.size() && list[q].first < 2 * dc + slackM; ++q) {
      const double d = std::sqrt(dist2(i, list[q].second));
      if (d < b2) {
        b3 = b2, b2 = d, second = list[q].second;
      } else if (d < b3) {
        b3 = d;
      }
    }
    // Centres not visited are at least |c - q| - |x - c| away.
    if (q < list.size()) b3 = std::min(b3, list[q].first - dc);
    a = best;
    j2 = second;
    l3 = b3;
  }
  // Nearest centre of every point without testing all k: over a coarse grid on the first two dimensions, a cell
  // keeps only the centres whose nearest possible distance to the cell is within the smallest farthest one; the
  // others cannot be nearest to any point of the cell. The lower bound l takes the pruned centres' nearest
  // possible distance into account, so the bounds stay valid; the nearest centre (ties to the lowest index) is the
  // one a full search finds.
  std::vector<double> lo, hi;
  double gx0 = 0, gy0 = 0, gcell = 1;
  int gnx = 1, gny = 1;
  std::vector<std::vector<int>> cand;
  std::vector<double> prunedMin;
  void pruneByGrid(Progress& progress) {
    if (lo.empty()) {
      lo.assign(D, HUGE_VAL);
      hi.assign(D, -HUGE_VAL);
      for (size_t i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d)
          lo[d] = std::min(lo[d], double(x[i * D + d])), hi[d] = std::max(hi[d], double(x[i * D + d]));
    }
    const double w = std::max(hi[0] - lo[0], 1e-9), h = std::max(hi[1] - lo[1], 1e-9);
    gcell = std::max(std::sqrt(w * h / (4.0 * k)), 1e-9);
    gnx = std::min(512, int(w / gcell) + 1), gny = std::min(512, int(h / gcell) + 1);
    gx0 = lo[0], gy0 = lo[1];
    cand.assign(size_t(gnx) * gny, {});
    prunedMin.assign(size_t(gnx) * gny, HUGE_VAL);
    std::vector<double> dmin(k), dmax(k);
    for (int cy = 0; cy < gny; ++cy) {
      progress.check(0.1 * double(cy) / gny, "k-means: assigning");
      for (int cx = 0; cx < gnx; ++cx) {
        double blo[D], bhi[D];
        for (int d = 0; d < D; ++d) blo[d] = lo[d], bhi[d] = hi[d];
        blo[0] = gx0 + cx * gcell, bhi[0] = cx == gnx - 1 ? hi[0] : gx0 + (cx + 1) * gcell;
        blo[1] = gy0 + cy * gcell, bhi[1] = cy == gny - 1 ? hi[1] : gy0 + (cy + 1) * gcell;
        double best = HUGE_VAL;
        for (int j = 0; j < k; ++j) {
          double mn = 0, mx = 0;
          for (int d = 0; d < D; ++d) {
            const double cj = c[size_t(j) * D + d];
            const double g = std::max({0.0, blo[d] - cj, cj - bhi[d]});
            const double f = std::max(std::abs(cj - blo[d]), std::abs(cj - bhi[d]));
            mn += g * g, mx += f * f;
          }
          dmin[j] = mn, dmax[j] = mx;
          best = std::min(best, mx);
        }
        const size_t cell = size_t(cy) * gnx + cx;
        // A little slack keeps centres on the boundary against rounding of the bounds.
        const double keep = best * (1 + 1e-9) + 1e-12;
        for (int j = 0; j < k; ++j)
          if (dmin[j] <= keep) cand[cell].push_back(j);
          else prunedMin[cell] = std::min(prunedMin[cell], dmin[j]);
      }
    }
  }
  void gridSearch(size_t i, int& best, int& j2, double& l3) const {
    const int cx = std::clamp(int((x[i * D] - gx0) / gcell), 0, gnx - 1);
    const int cy = std::clamp(int((x[i * D + 1] - gy0) / gcell), 0, gny - 1);
    const size_t cell = size_t(cy) * gnx + cx;
    double b1 = HUGE_VAL, b2 = HUGE_VAL, b3 = HUGE_VAL;
    int a = 0, second = 0;
    for (int j : cand[cell]) {
      const double d = dist2(i, j);
      if (d < b1) {
        b3 = b2, b2 = b1, second = a;
        b1 = d;
        a = j;
      } else if (d < b2) {
        b3 = b2, b2 = d, second = j;
      } else if (d < b3) {
        b3 = d;
      }
    }
    b3 = std::min(b3, prunedMin[cell]);
    if (!(b2 < HUGE_VAL)) second = a;
    best = a;
    j2 = second;
    l3 = std::sqrt(b3);
  }
};

template <int D>
KMeansResult run(const std::vector<float>& x, size_t n, const KMeansParams& p, Progress& progress) {
  const int k = p.k;
  Lloyd<D> L{x, n, k, std::vector<double>(size_t(k) * D)};

  // ---- k-means++ on a sample
  const size_t m = std::min(n, std::max(p.seedingSample, size_t(4) * size_t(k)));
  // The sample's coordinates copied together: D^2 sampling reads them (2 + ln k) times per centre, and strided
  // reads from the whole selection missed the cache every time.
  std::vector<double> sx(m * D);
  for (size_t s = 0; s < m; ++s) {
    const size_t i = size_t((unsigned __int128)s * n / m);
    for (int d = 0; d < D; ++d) sx[s * D + d] = x[i * D + d];
  }
  std::mt19937_64 rng(p.seed);
  // Greedy k-means++ (as scikit-learn): each step draws 2 + ln k candidates by D^2 sampling and keeps the one that
  // lowers the potential most. Better seeds mean far fewer Lloyd iterations on fields of similar plots.
  auto sampleDist2 = [&](size_t s, const double* c) {
    double t = 0;
    for (int d = 0; d < D; ++d) {
      const double e = sx[s * D + d] - c[d];
      t += e * e;
    }
    return t;
  };
  const int trials = 2 + int(std::log(double(k)));
  std::vector<double> d2(m), cand(m), bestCand(m);
  const size_t first = std::min(m - 1, size_t(uniform01(rng) * double(m)));
  for (int d = 0; d < D; ++d) L.c[d] = sx[first * D + d];
  double total = 0;
  for (size_t s = 0; s < m; ++s) total += (d2[s] = sampleDist2(s, &L.c[0]));
  for (int j = 1; j < k; ++j) {
    if (!(total > 0))
      throwUsage("k", "the selection has fewer than k = " + std::to_string(k) + " distinct points", "lower k");
    double bestPot = HUGE_VAL;
    size_t bestPick = 0;
    for (int t = 0; t < trials; ++t) {
      double r = uniform01(rng) * total;
      size_t pick = m - 1;
      for (size_t s = 0; s < m; ++s) {
        r -= d2[s];
        if (r < 0 && d2[s] > 0) {
          pick = s;
          break;
        }
      }
      while (d2[pick] == 0 && pick > 0) --pick;
      double c[3];
      for (int d = 0; d < D; ++d) c[d] = sx[pick * D + d];
      double pot = 0;
      for (size_t s = 0; s < m; ++s) pot += (cand[s] = std::min(d2[s], sampleDist2(s, c)));
      if (pot < bestPot) {
        bestPot = pot;
        bestPick = pick;
        bestCand.swap(cand);
      }
    }
    for (int d = 0; d < D; ++d) L.c[size_t(j) * D + d] = sx[bestPick * D + d];
    d2.swap(bestCand);
    total = bestPot;
    progress.check(0.1 * double(j) / double(k), "k-means: seeding");
  }

  // ---- Hamerly-accelerated Lloyd
  // Per point: centre a, the runner-up centre j2 and a lower bound l3 on the distance to every other centre. Each
  // round the distances to a and j2 are measured again (two distances, no branch) and only l3 drops, by the
  // largest centre move: on a field all centres keep sliding a little, and bounds on a and j2 that drift by
  // their moves made a third of the points fail every round, each failure a mispredicted branch.
  std::vector<int> a(n), j2(n);
  std::vector<double> l3(n);
  std::vector<double> s(k), s2(k), move(k), sum(size_t(k) * D);
  std::vector<size_t> cnt(k);
  std::vector<uint32_t> failed(n);
  auto accumulate = [&](size_t i) {
    ++cnt[a[i]];
    for (int d = 0; d < D; ++d) sum[size_t(a[i]) * D + d] += x[i * D + d];
  };
  auto assignAll = [&] {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0);
    L.pruneByGrid(progress);
    for (size_t i = 0; i < n; ++i) {
      L.gridSearch(i, a[i], j2[i], l3[i]);
      accumulate(i);
    }
  };
  assignAll();
  // scikit-learn's rule next to the absolute one: the summed squared centre shifts below relativeTolerance times
  // the mean per-dimension variance of the data. On adjacent elongated plots the SSE optimum is not one centre
  // per plot, so centres keep sliding by centimetres for hundreds of iterations while the partition barely moves.
  double meanVar = 0;
  {
    std::vector<double> mu(D, 0.0), m2(D, 0.0);
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) mu[d] += x[i * D + d];
    for (int d = 0; d < D; ++d) mu[d] /= double(n);
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) m2[d] += (x[i * D + d] - mu[d]) * (x[i * D + d] - mu[d]);
    for (int d = 0; d < D; ++d) meanVar += m2[d] / double(n) / D;
  }
  std::vector<std::vector<std::pair<double, int>>> nbr(k);
  KMeansResult res;
  for (int it = 1; it <= p.maxIterations; ++it) {
    res.iterations = it;
    // New centres from the current assignment (sums and counts come from the last assignment pass).
    bool reseeded = false;
    for (int j = 0; j < k; ++j) {
      if (cnt[j] > 0) continue;
      // An empty cluster takes the point farthest from its own centre.
      size_t far = 0;
      double fd = -1;
      for (size_t i = 0; i < n; ++i) {
        if (cnt[a[i]] <= 1) continue;
        const double d = L.dist2(i, a[i]);
        if (d > fd) {
          fd = d;
          far = i;
        }
      }
      if (fd <= 0) throwProcessing("k-means", "a cluster became empty and no point can re-seed it", "lower k");
      --cnt[a[far]];
      for (int d = 0; d < D; ++d) sum[size_t(a[far]) * D + d] -= x[far * D + d];
      a[far] = j;
      cnt[j] = 1;
      for (int d = 0; d < D; ++d) sum[size_t(j) * D + d] = x[far * D + d];
      reseeded = true;
    }
    double maxMove = 0, shift2 = 0;
    for (int j = 0; j < k; ++j) {
      double mv = 0;
      for (int d = 0; d < D; ++d) {
        const double nc = sum[size_t(j) * D + d] / double(cnt[j]);
        const double e = nc - L.c[size_t(j) * D + d];
        mv += e * e;
        L.c[size_t(j) * D + d] = nc;
      }
      move[j] = std::sqrt(mv);
      maxMove = std::max(maxMove, move[j]);
      shift2 += mv;
    }
    if (!reseeded && (maxMove <= p.toleranceM || shift2 <= p.relativeTolerance * meanVar)) {
      res.converged = true;
      break;
    }
    progress.check(0.1 + 0.9 * double(it) / double(p.maxIterations), "k-means: iterating");
    if (reseeded) {
      assignAll();
      continue;
    }
    for (int j = 0; j < k; ++j) {
      auto& list = nbr[j];
      list.clear();
      for (int q = 0; q < k; ++q)
        if (q != j) list.emplace_back(L.centreDist(j, q), q);
      std::sort(list.begin(), list.end());
      s[j] = list.empty() ? HUGE_VAL : 0.5 * list.front().first;
    }
    // Three passes: list the points whose centre may change, search again for those, then sum the new clusters
    // in selection order (the order fixes the rounding of the sums, hence the centres). A point keeps its centre
    // a when within s[a] of it (half the distance from a to the nearest other centre), or when j2 is no nearer
    // and l3 no nearer either. The squared comparisons shave 1e-12 off s and l3 so that rounding cannot let
    // through a point that the distances themselves would not.
    for (int j = 0; j < k; ++j) s2[j] = (s[j] * (1 - 1e-12)) * (s[j] * (1 - 1e-12));
    size_t nFail = 0;
    for (size_t i = 0; i < n; ++i) {
      const int ai = a[i];
      const double du = L.dist2(i, ai), dj = L.dist2(i, j2[i]), m3 = l3[i] - maxMove, t3 = m3 * (1 - 1e-12);
      l3[i] = m3;
      const bool keep = (du <= s2[ai]) | ((du <= dj) & (m3 > 0) & (du <= t3 * t3));
      failed[nFail] = uint32_t(i);
      nFail += !keep;
    }
    for (size_t f = 0; f < nFail; ++f) L.boundedSearch(failed[f], a[failed[f]], j2[failed[f]], l3[failed[f]], 4 * maxMove, nbr);
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0);
    for (size_t i = 0; i < n; ++i) accumulate(i);
  }

  res.labels = std::move(a);
  res.sizes.assign(k, 0);
  res.centres.assign(k, Eigen::Vector3d::Zero());
  for (size_t i = 0; i < n; ++i) {
    ++res.sizes[res.labels[i]];
    res.inertia += L.dist2(i, res.labels[i]);
  }
  for (int j = 0; j < k; ++j)
    for (int d = 0; d < D; ++d) res.centres[j][d] = L.c[size_t(j) * D + d];
  return res;
}

}  // namespace

KMeansResult kMeans(const Map& map, const Indices& idx, const KMeansParams& p, Progress& progress) {
  if (idx.empty()) throwUsage("selection", "no points for k-means", "the selection is empty");
  if (p.k <= 0) throwUsage("k", "k must be at least 1");
  if (size_t(p.k) > idx.size())
    throwUsage("k", "k = " + std::to_string(p.k) + " exceeds the " + std::to_string(idx.size()) + " points",
               "lower k or select more points");
  if (p.maxIterations < 1) throwUsage("max-iterations", "k-means needs at least one iteration");
  if (!(p.toleranceM >= 0)) throwUsage("tolerance", "the k-means tolerance must be >= 0");
  if (!(p.relativeTolerance >= 0)) throwUsage("tolerance", "the k-means relative tolerance must be >= 0");
  const int D = p.useZ ? 3 : 2;
  const size_t n = idx.size();
  if (n > size_t(UINT32_MAX)) throwUsage("selection", "too many points for one k-means run");
  std::vector<float> x(n * D);
  for (size_t i = 0; i < n; ++i) {
    if (idx[i] >= map.size()) throwUsage("selection", "index " + std::to_string(idx[i]) + " is past the map's end");
    for (int d = 0; d < D; ++d) x[i * D + d] = map.points[idx[i]][d];
  }
  KMeansResult r = D == 3 ? run<3>(x, n, p, progress) : run<2>(x, n, p, progress);
  if (!p.useZ) {
    std::vector<double> zs(p.k, 0.0);
    for (size_t i = 0; i < n; ++i) zs[r.labels[i]] += map.points[idx[i]].z();
    for (int j = 0; j < p.k; ++j) r.centres[j].z() = r.sizes[j] ? zs[j] / double(r.sizes[j]) : 0.0;
  }
  return r;
}

std::vector<Indices> splitWithKMeans(const Map& map, const Indices& cluster, int k, uint64_t seed) {
  KMeansParams p;
  p.k = k;
  p.seed = seed;
  const KMeansResult r = kMeans(map, cluster, p);
  std::vector<Indices> parts(k);
  for (size_t i = 0; i < cluster.size(); ++i) parts[r.labels[i]].push_back(cluster[i]);
  return parts;
}

}  // namespace cc
