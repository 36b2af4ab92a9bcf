// k-means: k-means++ seeding on a deterministic sample (kmeans_seed.cpp), then exact Lloyd iterations that skip
// the points whose centre cannot change. Per point: its centre a, the runner-up centre j2 and a lower bound l3 on
// the distance to every other centre. Each round the distances to a and j2 are measured again (two distances, no
// branch) and only l3 drops, by the largest centre move; a point keeps a when within half the distance from a to
// the nearest other centre, or when j2 is no nearer and l3 no nearer either. The others search again among the
// centres near a. The result is that of plain Lloyd from the same seeds (ties keep the current centre).
#include <algorithm>
#include <cmath>
#include <string>

#include "cluster/kmeans_detail.h"
#include "cropcloud/error.h"
#include "common/huge_pages.h"

namespace cc {

namespace {

using detail::dist2;

// Per-point arrays on huge pages where the kernel grants them: first touches of 4 KiB pages cost more than the
// k-means rounds themselves on a virtual machine.
template <class T>
std::vector<T> perPoint(size_t n) {
  std::vector<T> v;
  detail::reserveHuge(v, n);
  v.resize(n);
  return v;
}

template <int D>
struct Lloyd {
  Lloyd(const std::vector<float>& points, size_t count, int centres) : x(points), n(count), k(centres) {}
  const std::vector<float>& x;  // n * D: the map's floats
  size_t n;
  int k;
  std::vector<double> c;  // k * D

  double d2(size_t i, int j) const { return dist2<D>(&x[i * D], &c[size_t(j) * D]); }

  // ---- nearest centre after a change of the assignment rules: a grid over the first two dimensions
  // A coarse grid cell keeps only the centres whose nearest possible distance to the cell is within the smallest
  // farthest one (the others cannot be nearest to any point of it); each cell is then cut 4 x 4 and its pieces
  // prune the cell's list again. prunedMin bounds the distance to the pruned centres, so the bounds stay valid;
  // candidates are tried in index order, so the nearest (ties to the lowest index) is the one a full search finds.
  std::vector<double> lo, hi;
  double gx0 = 0, gy0 = 0, gcell = 1;
  int gnx = 1, gny = 1;
  std::vector<uint32_t> candStart;  // per fine cell + 1
  std::vector<int> cand;
  std::vector<double> prunedMin;

  // Centres of `from` kept for the box [blo, bhi]; the nearest possible distance of the others lowers `pruned`.
  void prune(const double* blo, const double* bhi, const int* from, size_t count, std::vector<int>& keep,
             double& pruned, std::vector<double>& dmin) const {
    double best = HUGE_VAL;
    for (size_t q = 0; q < count; ++q) {
      const double* cj = &c[size_t(from[q]) * D];
      double mn = 0, mx = 0;
      for (int d = 0; d < D; ++d) {
        const double g = std::max({0.0, blo[d] - cj[d], cj[d] - bhi[d]});
        const double f = std::max(std::abs(cj[d] - blo[d]), std::abs(cj[d] - bhi[d]));
        mn += g * g, mx += f * f;
      }
      dmin[q] = mn;
      best = std::min(best, mx);
    }
    // A little slack keeps centres on the boundary against rounding of the bounds.
    const double limit = best * (1 + 1e-9) + 1e-12;
    keep.clear();
    for (size_t q = 0; q < count; ++q)
      if (dmin[q] <= limit) keep.push_back(from[q]);
      else pruned = std::min(pruned, dmin[q]);
  }
  void pruneByGrid(Progress& progress) {
    if (lo.empty()) {
      lo.assign(D, HUGE_VAL);
      hi.assign(D, -HUGE_VAL);
      for (size_t i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d)
          lo[d] = std::min(lo[d], double(x[i * D + d])), hi[d] = std::max(hi[d], double(x[i * D + d]));
    }
    const double w = std::max(hi[0] - lo[0], 1e-9), h = std::max(hi[1] - lo[1], 1e-9);
    const double coarse = std::max(std::sqrt(w * h / (4.0 * k)), 1e-9);
    const int cnx = std::min(512, int(w / coarse) + 1), cny = std::min(512, int(h / coarse) + 1);
    const int f = 4;
    gcell = coarse / f;
    gnx = cnx * f, gny = cny * f;
    gx0 = lo[0], gy0 = lo[1];
    candStart.assign(1, 0);
    cand.clear();
    prunedMin.assign(size_t(gnx) * gny, HUGE_VAL);
    std::vector<int> all(k), coarseKeep, fineKeep;
    for (int j = 0; j < k; ++j) all[j] = j;
    std::vector<double> dmin(k);
    std::vector<std::vector<int>> rowKeep(cnx);
    std::vector<double> rowPruned(cnx);
    auto box = [&](int cx, int cy, int nx, int ny, double side, double* blo, double* bhi) {
      for (int d = 0; d < D; ++d) blo[d] = lo[d], bhi[d] = hi[d];
      blo[0] = gx0 + cx * side, bhi[0] = cx == nx - 1 ? hi[0] : gx0 + (cx + 1) * side;
      blo[1] = gy0 + cy * side, bhi[1] = cy == ny - 1 ? hi[1] : gy0 + (cy + 1) * side;
    };
    for (int gy = 0; gy < gny; ++gy) {
      progress.check(0.1 * double(gy) / gny, "k-means: assigning");
      double blo[D], bhi[D];
      if (gy % f == 0)
        for (int cx = 0; cx < cnx; ++cx) {
          rowPruned[cx] = HUGE_VAL;
          box(cx, gy / f, cnx, cny, coarse, blo, bhi);
          prune(blo, bhi, all.data(), all.size(), rowKeep[cx], rowPruned[cx], dmin);
        }
      for (int gx = 0; gx < gnx; ++gx) {
        const std::vector<int>& parent = rowKeep[gx / f];
        double& pruned = prunedMin[size_t(gy) * gnx + gx];
        pruned = rowPruned[gx / f];
        box(gx, gy, gnx, gny, gcell, blo, bhi);
        prune(blo, bhi, parent.data(), parent.size(), fineKeep, pruned, dmin);
        cand.insert(cand.end(), fineKeep.begin(), fineKeep.end());
        candStart.push_back(uint32_t(cand.size()));
      }
    }
  }
  // Diagonal of the points' bounding box: no distance that matters exceeds it by much.
  double extent() const {
    double t = 0;
    for (int d = 0; d < D; ++d) t += (hi[d] - lo[d]) * (hi[d] - lo[d]);
    return std::sqrt(t);
  }
  void gridSearch(size_t i, int& best, int& j2, double& l3) const {
    const int cx = std::clamp(int((x[i * D] - gx0) / gcell), 0, gnx - 1);
    const int cy = std::clamp(int((x[i * D + 1] - gy0) / gcell), 0, gny - 1);
    const size_t cell = size_t(cy) * gnx + cx;
    double b1 = HUGE_VAL, b2 = HUGE_VAL, b3 = HUGE_VAL;
    int a = 0, second = 0;
    for (uint32_t q = candStart[cell]; q < candStart[cell + 1]; ++q) {
      const int j = cand[q];
      const double d = d2(i, j);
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

  // ---- search around the current centre
  // nbr[c] lists other centres by ascending distance from c. A centre q with |c - q| >= 2 |x - c| cannot be
  // nearer than c (triangle inequality), so only the closer ones decide; those up to slackM farther only tighten
  // j2 and l3, so that l3 outlives a few rounds of moves. Centres not visited are at least |c - q| - |x - c| away.
  // A list holds only the centres that its cluster's searches can visit, then the nearest one left out.
  std::vector<std::vector<std::pair<double, int>>> nbr;
  std::vector<double> cc;  // k * k centre-to-centre distances
  // Nearest centre of point i (currently at c0, at distance dc) and the new j2, l3. A candidate replaces the best
  // when its distance, rounded as sqrt rounds it, is smaller (the comparison of plain Lloyd over rounded
  // distances); squares settle most candidates without the square root, since sqrt is monotonic.
  void boundedSearch(size_t i, double dc, int& a, int& j2, double& l3, double slackM) const {
    const int c0 = a;
    double b1 = dc, b1s = d2(i, c0), b2s = HUGE_VAL, b3s = HUGE_VAL;
    int best = c0, second = c0;
    const auto& list = nbr[c0];
    size_t q = 0;
    for (; q < list.size() && list[q].first < 2 * dc; ++q) {
      const int j = list[q].second;
      const double e = d2(i, j);
      if (e < b1s) {
        const double d = std::sqrt(e);
        if (d < b1) {
          b3s = b2s, b2s = b1s, second = best;
          b1 = d, b1s = e, best = j;
          continue;
        }
      }
      if (e < b2s) b3s = b2s, b2s = e, second = j;
      else b3s = std::min(b3s, e);
    }
    for (; q < list.size() && list[q].first < 2 * dc + slackM; ++q) {
      const int j = list[q].second;
      const double e = d2(i, j);
      if (e < b2s) b3s = b2s, b2s = e, second = j;
      else b3s = std::min(b3s, e);
    }
    l3 = std::sqrt(b3s);
    if (q < list.size()) l3 = std::min(l3, list[q].first - dc);
    a = best;
    j2 = second;
  }
  // Centre-to-centre distances and s[j] = half the distance from j to its nearest other centre.
  void centreDistances(std::vector<double>& s) {
    cc.assign(size_t(k) * k, 0.0);
    std::fill(s.begin(), s.end(), HUGE_VAL);
    for (int j = 0; j < k; ++j)
      for (int q = j + 1; q < k; ++q) {
        double t = 0;
        for (int d = 0; d < D; ++d) {
          const double e = c[size_t(j) * D + d] - c[size_t(q) * D + d];
          t += e * e;
        }
        const double dist = std::sqrt(t);
        cc[size_t(j) * k + q] = cc[size_t(q) * k + j] = dist;
        s[j] = std::min(s[j], 0.5 * dist), s[q] = std::min(s[q], 0.5 * dist);
      }
  }
  // nbr[j] for searches from j's members up to radiusM from it (negative: none this round).
  void neighbours(int j, double radiusM, double slackM) {
    nbr.resize(size_t(k));
    auto& list = nbr[j];
    list.clear();
    if (radiusM < 0) return;
    const double reach = 2 * radiusM + slackM;
    std::pair<double, int> next(HUGE_VAL, k);
    for (int q = 0; q < k; ++q) {
      if (q == j) continue;
      const std::pair<double, int> e(cc[size_t(j) * k + q], q);
      if (e.first < reach) list.push_back(e);
      else next = std::min(next, e);
    }
    std::sort(list.begin(), list.end());
    if (next.second < k) list.push_back(next);
  }
};

template <int D>
KMeansResult run(const std::vector<float>& x, size_t n, const KMeansParams& p, Progress& progress) {
  const int k = p.k;
  Lloyd<D> L(x, n, k);
  L.c = detail::kMeansPlusPlus<D>(x, n, p, progress);

  std::vector<int> a = perPoint<int>(n), j2 = perPoint<int>(n);
  std::vector<double> l3 = perPoint<double>(n);
  std::vector<uint32_t> failed = perPoint<uint32_t>(n);
  std::vector<double> s(k), s2(k), move(k), sum(size_t(k) * D);
  std::vector<size_t> cnt(k);
  std::vector<double> reach(k);
  double drop = 0;  // l3[i] - drop bounds the distance from point i to every centre but a[i] and j2[i]
  auto add = [&](size_t i) {
    ++cnt[a[i]];
    detail::addPoint<D>(&sum[size_t(a[i]) * D], &x[i * D]);
  };
  // Sums in selection order: the order fixes their rounding, hence the centres.
  auto assignAll = [&] {
    L.pruneByGrid(progress);
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0);
    for (size_t i = 0; i < n; ++i) {
      L.gridSearch(i, a[i], j2[i], l3[i]);
      l3[i] += drop;
      add(i);
    }
  };
  assignAll();
  const double extentM = L.extent();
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
        const double d = L.d2(i, a[i]);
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
    L.centreDistances(s);
    // List the points whose centre may change (no branch: which ones is close to random, and a branch per point
    // mispredicted). l3 is kept as l3 + drop, drop being the summed largest moves so far, so this pass only
    // reads; dropEps covers the rounding of that sum and of the stored values. The squared comparisons shave
    // 1e-12 off s and l3 so that rounding cannot let through a point that the distances themselves would not.
    drop += maxMove;
    const double dropEps = 1e-12 * (extentM + drop);
    for (int j = 0; j < k; ++j) s2[j] = (s[j] * (1 - 1e-12)) * (s[j] * (1 - 1e-12));
    size_t nFail = 0;
    for (size_t i = 0; i < n; ++i) {
      const int ai = a[i];
      const double du = L.d2(i, ai), dj = L.d2(i, j2[i]), m3 = (l3[i] - drop - dropEps) * (1 - 1e-12);
      const bool keep = (du <= s2[ai]) | ((du <= dj) & (m3 > 0) & (du <= m3 * m3));
      failed[nFail] = uint32_t(i);
      nFail += !keep;
    }
    // Neighbour lists as far as this round's searches reach: the farthest failing member of each cluster. Its
    // distance waits in l3, which the search replaces. Bounds are made to last about four rounds of the current
    // moves: fewer failures later for a little more search.
    const double slackM = 4 * maxMove;
    std::fill(reach.begin(), reach.end(), -1.0);
    for (size_t f = 0; f < nFail; ++f) {
      const uint32_t i = failed[f];
      l3[i] = std::sqrt(L.d2(i, a[i]));
      reach[a[i]] = std::max(reach[a[i]], l3[i]);
    }
    for (int j = 0; j < k; ++j) L.neighbours(j, reach[j], slackM);
    // Search and sum in one sweep (sums in selection order: it fixes their rounding, hence the centres).
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0);
    size_t i = 0;
    for (size_t f = 0; f <= nFail; ++f) {
      const size_t stop = f < nFail ? failed[f] : n;
      for (; i < stop; ++i) add(i);
      if (f == nFail) break;
      L.boundedSearch(i, l3[i], a[i], j2[i], l3[i], slackM);
      l3[i] += drop;
      add(i++);
    }
  }

  res.labels = std::move(a);
  res.sizes.assign(k, 0);
  res.centres.assign(k, Eigen::Vector3d::Zero());
  for (size_t i = 0; i < n; ++i) {
    ++res.sizes[res.labels[i]];
    res.inertia += L.d2(i, res.labels[i]);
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
  // One spare float: the SSE2 loads read two coordinates at a time.
  std::vector<float> x = perPoint<float>(n * D + 1);
  for (size_t i = 0; i < n; ++i) {
    if (idx[i] >= map.size()) throwUsage("selection", "index " + std::to_string(idx[i]) + " is past the map's end");
    const Eigen::Vector3f& q = map.points[idx[i]];
    if (!q.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    for (int d = 0; d < D; ++d) x[i * D + d] = q[d];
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
