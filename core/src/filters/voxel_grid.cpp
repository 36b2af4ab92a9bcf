// Voxel grid as a sort of packed words (cell key above, point below): one counting pass scatters the words into
// buckets by the key's top bits, each bucket is then radix-sorted in cache and averaged. Both run in fixed pieces
// on the core's threads; a sort has one answer and every voxel is summed by one thread in selection order, so the
// result is the same for any thread count. Keys too wide to pack with the point take the plain pair sort.
// Memory (issue 3: <= 32 bytes a point for the whole pipeline): a whole map needs no index array, and the words
// take 5 bytes a point where they fit in 40 bits below the bucket bits (8-byte words of a large selection are
// sorted in two rounds of bucket ranges instead, so they exist for only half of it at a time).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "common/huge_pages.h"
#include "common/simd.h"
#include "cropcloud/parallel.h"
#include "filters/radix_sort.h"
#include "filters/voxel_grid.h"

namespace cc {
namespace {

// Points per piece of the parallel passes: large enough that per-piece bucket counts stay small next to the data.
constexpr size_t kPiece = size_t(1) << 18;
// Buckets of the first pass: a field's buckets shrink to some thousands of words, which the second stage sorts in
// L1/L2, while the scatter keeps few enough lines open (10, 12 and 14 bits timed alike on bench_ground's field).
constexpr int kTopBits = 12;
// How many words ahead the averaging loop prefetches the points it will gather.
constexpr size_t kAhead = 16;

// Every point of the map in order: what the whole-map call sorts, without an index array.
struct AllPoints {
  size_t n;
  size_t size() const { return n; }
  bool empty() const { return n == 0; }
  uint32_t back() const { return uint32_t(n - 1); }
  uint32_t operator[](size_t k) const { return uint32_t(k); }
};

// floor(v * inv) as an integer, for |v * inv| < 2^62 (the caller bounds it by 1e9): truncation, then one down for
// negative non-integers. The same double product as std::floor would see, without a libm call per coordinate.
inline int64_t floorCell(float v, double inv) {
  const double d = double(v) * inv;
  const int64_t t = int64_t(d);
  return t - int64_t(double(t) > d);
}

// Key x fastest, then y, then z, relative to the selection's lowest cell.
struct CellKey {
  double inv;
  int64_t lo[3];
  uint64_t sx, sxy;
  uint64_t operator()(const Eigen::Vector3f& p) const {
    return uint64_t(floorCell(p.x(), inv) - lo[0]) + sx * uint64_t(floorCell(p.y(), inv) - lo[1]) +
           sxy * uint64_t(floorCell(p.z(), inv) - lo[2]);
  }
};

// What one piece of the selection looks like: bounds, the first problem met, and whether it is increasing.
struct PieceScan {
  Eigen::Array3f lo = Eigen::Array3f::Constant(INFINITY), hi = Eigen::Array3f::Constant(-INFINITY);
  enum { kFine, kPastEnd, kNotFinite } problem = kFine;
  bool increasing = true;
};

template <class Sel>
PieceScan scanPiece(const Map& map, const Sel& idx, size_t b, size_t e) {
  PieceScan s;
  uint32_t prev = b > 0 ? idx[b - 1] : 0;
  for (size_t k = b; k < e; ++k) {
    const uint32_t i = idx[k];
    if (i >= map.size()) {
      s.problem = PieceScan::kPastEnd;
      return s;
    }
    const Eigen::Array3f p = map.points[i].array();
    if (!p.allFinite()) {
      s.problem = PieceScan::kNotFinite;
      return s;
    }
    s.lo = s.lo.min(p);
    s.hi = s.hi.max(p);
    s.increasing &= k == 0 || i > prev;
    prev = i;
  }
  return s;
}

// Averages the runs of equal keys in sorted positions [a, e) into points[v...], first point of each run into
// first[v...] when first is given. indexAt(s) is the map index at sorted position s, keyAt(s) its key.
// Returns the voxel after the last one written.
template <class KeyAt, class IndexAt>
size_t averageRuns(const Map& map, size_t a, size_t e, size_t v, KeyAt keyAt, IndexAt indexAt,
                   Eigen::Vector3f* points, uint32_t* first) {
  while (a < e) {
    const uint64_t key = keyAt(a);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t b = a;
    for (; b < e && keyAt(b) == key; ++b) {
      if (b + kAhead < e) detail::prefetchRead(&map.points[indexAt(b + kAhead)]);
      const Eigen::Vector3f& p = map.points[indexAt(b)];
      sum += p.cast<double>();
    }
    points[v] = (sum / double(b - a)).cast<float>();
    if (first) first[v] = indexAt(a);
    ++v;
    a = b;
  }
  return v;
}

struct Voxels {
  std::vector<Eigen::Vector3f> points;
  std::unique_ptr<uint32_t[]> first;  // map index of each voxel's first point, when attributes are wanted
};

// Cuts buckets [0, buckets) into `rounds` consecutive ranges of about equal word counts (start: each bucket's
// first word, start[buckets] = n). Returns the range bounds, first 0 and last buckets.
std::vector<size_t> roundRanges(const std::vector<size_t>& start, size_t buckets, int rounds) {
  const size_t n = start[buckets];
  std::vector<size_t> bound{0};
  for (int r = 1; r < rounds; ++r) {
    const size_t want = n / size_t(rounds) * size_t(r);
    size_t b = size_t(std::upper_bound(start.begin(), start.begin() + long(buckets) + 1, want) - start.begin());
    if (b > 0 && want - start[b - 1] <= (b <= buckets ? start[b] : n) - want) --b;
    bound.push_back(std::clamp(b, bound.back(), buckets));
  }
  bound.push_back(buckets);
  return bound;
}

// Where the scatter leaves each bucket's words until they are sorted. Words hold the cell key without the bucket's
// top bits (shared by the bucket) above the payload. Most maps' words fit in 40 bits and are kept as a 4-byte low
// and a 1-byte high part, 5 bytes a point in one pass; wider ones take 8 bytes, in two rounds for large selections.
struct WideWords {
  std::unique_ptr<uint64_t[]> w;
  explicit WideWords(size_t n) : w(detail::freshArray<uint64_t>(n)) {}
  void put(size_t i, uint64_t x) { w[i] = x; }
  uint64_t get(size_t i) const { return w[i]; }
  // Words [a, e) as one array to sort or read: in place here.
  uint64_t* open(size_t a, size_t e, std::vector<uint64_t>& buffer) {
    (void)e, (void)buffer;
    return w.get() + a;
  }
  void close(size_t a, size_t e, const uint64_t* words) { (void)a, (void)e, (void)words; }
};
struct SplitWords {
  std::unique_ptr<uint8_t[]> bytes;  // 5 bytes a word, little-endian, and 3 spare at the end for 8-byte loads
  explicit SplitWords(size_t n) : bytes(detail::freshArray<uint8_t>(5 * n + 3)) {}
  void put(size_t i, uint64_t x) { std::memcpy(bytes.get() + 5 * i, &x, 5); }
  uint64_t get(size_t i) const {
    uint64_t x;
    std::memcpy(&x, bytes.get() + 5 * i, 8);
    return x & ((uint64_t(1) << 40) - 1);
  }
  uint64_t* open(size_t a, size_t e, std::vector<uint64_t>& buffer) {
    buffer.resize(e - a);
    for (size_t i = a; i < e; ++i) buffer[i - a] = get(i);
    return buffer.data();
  }
  void close(size_t a, size_t e, const uint64_t* words) {
    for (size_t i = a; i < e; ++i) put(i, words[i - a]);
  }
};

// Words are (key below the bucket bits) << payloadBits | payload, payload the map index (selection increasing) or
// the selection position: either way ascending payload within a key is selection order, every word is distinct.
// Selections up to oneRoundPoints sort in one round; larger ones in two, each over about half the words.
// The second round costs one more pass computing every point's key (a few per cent of the call).
template <class Store, class Sel>
Voxels voxelsPacked(const Map& map, const Sel& idx, const CellKey& keyOf, int bits, bool increasing,
                    int payloadBits, bool wantFirst, size_t oneRoundPoints, Progress& progress) {
  const size_t n = idx.size();
  const uint64_t payloadMask = (uint64_t(1) << payloadBits) - 1;
  const int top = std::min(bits, kTopBits), below = bits - top;
  const uint64_t belowMask = (uint64_t(1) << below) - 1;
  const size_t buckets = size_t(1) << top, pieces = (n + kPiece - 1) / kPiece;
  auto pieceEnd = [&](size_t c) { return std::min(n, (c + 1) * kPiece); };

  std::vector<uint32_t> count(pieces * buckets, 0);
  parallelChunks(
      pieces, 1,
      [&](size_t c0, size_t c1, const std::atomic<bool>&) {
        for (size_t c = c0; c < c1; ++c) {
          uint32_t* h = count.data() + c * buckets;
          for (size_t k = c * kPiece; k < pieceEnd(c); ++k) ++h[keyOf(map.points[idx[k]]) >> below];
        }
      });
  // Bucket-major offsets, pieces in order within a bucket: the scatter keeps selection order in every bucket.
  std::vector<size_t> start(buckets + 1);
  size_t sum = 0;
  for (size_t b = 0; b < buckets; ++b) {
    start[b] = sum;
    for (size_t c = 0; c < pieces; ++c) {
      const uint32_t t = count[c * buckets + b];
      count[c * buckets + b] = uint32_t(sum);
      sum += t;
    }
  }
  start[buckets] = n;
  progress.check(0.3, "voxel grid");

  const bool split = std::is_same_v<Store, SplitWords>;
  const std::vector<size_t> rounds = roundRanges(start, buckets, !split && n > oneRoundPoints ? 2 : 1);
  size_t cap = 0;
  for (size_t r = 0; r + 1 < rounds.size(); ++r) cap = std::max(cap, start[rounds[r + 1]] - start[rounds[r]]);
  Store store(cap);

  // Voxels are at most the points; the reservation is address space until the rounds write into it.
  Voxels out;
  detail::reserveHuge(out.points, rounds.size() > 2 ? n : 0);
  if (wantFirst) out.first = detail::freshArray<uint32_t>(n);
  for (size_t r = 0; r + 1 < rounds.size(); ++r) {
    const size_t b0 = rounds[r], b1 = rounds[r + 1], base = start[b0], m = start[b1] - base;
    if (m == 0) continue;
    parallelChunks(
        pieces, 1,
        [&](size_t c0, size_t c1, const std::atomic<bool>&) {
          for (size_t c = c0; c < c1; ++c) {
            uint32_t* h = count.data() + c * buckets;
            for (size_t k = c * kPiece; k < pieceEnd(c); ++k) {
              const uint64_t key = keyOf(map.points[idx[k]]);
              const size_t b = size_t(key >> below);
              // A branch, not a select: maps come in scan order, so runs of points fall in one round, and the
              // branch-free form (writing other rounds' words to a spare slot) timed a third slower.
              if (b - b0 < b1 - b0) store.put(h[b]++ - base, (key & belowMask) << payloadBits | (increasing ? idx[k] : k));
            }
          }
        });
    progress.check(0.3 + 0.6 * (double(r) + 0.3) / double(rounds.size() - 1), "voxel grid");

    // Tasks of whole buckets with enough words each to be worth a hand-off; runs of a key never cross buckets.
    std::vector<size_t> taskBucket{b0};
    const size_t target = std::max(kPiece / 4, m / 64);
    for (size_t b = b0, since = 0; b < b1; ++b) {
      since += start[b + 1] - start[b];
      if (since >= target || b + 1 == b1) taskBucket.push_back(b + 1), since = 0;
    }
    const size_t tasks = taskBucket.size() - 1;
    std::vector<size_t> voxelsIn(tasks);
    parallelChunks(
        tasks, 1,
        [&](size_t t0, size_t t1, const std::atomic<bool>&) {
          detail::RadixScratch scratch;
          std::vector<uint64_t> buffer;
          for (size_t t = t0; t < t1; ++t) {
            size_t v = 0;
            for (size_t b = taskBucket[t]; b < taskBucket[t + 1]; ++b) {
              const size_t a = start[b] - base, e = start[b + 1] - base;
              if (a == e) continue;
              uint64_t* w = store.open(a, e, buffer);
              detail::radixSortWords(w, e - a, payloadBits, scratch);
              for (size_t s = 0; s < e - a; ++s) v += s == 0 || (w[s] >> payloadBits) != (w[s - 1] >> payloadBits);
              store.close(a, e, w);
            }
            voxelsIn[t] = v;
          }
        });
    progress.check(0.3 + 0.6 * (double(r) + 0.7) / double(rounds.size() - 1), "voxel grid");

    std::vector<size_t> firstVoxel(tasks + 1, out.points.size());
    for (size_t t = 0; t < tasks; ++t) firstVoxel[t + 1] = firstVoxel[t] + voxelsIn[t];
    if (out.points.capacity() == 0) detail::reserveHuge(out.points, firstVoxel[tasks]);
    out.points.resize(firstVoxel[tasks]);
    parallelChunks(
        tasks, 1,
        [&](size_t t0, size_t t1, const std::atomic<bool>&) {
          for (size_t t = t0; t < t1; ++t) {
            size_t v = firstVoxel[t];
            for (size_t b = taskBucket[t]; b < taskBucket[t + 1]; ++b) {
              const size_t a = start[b] - base, e = start[b + 1] - base;
              auto keyAt = [&store, payloadBits](size_t s) { return store.get(s) >> payloadBits; };
              if (std::is_same_v<Sel, AllPoints> || increasing) {
                v = averageRuns(map, a, e, v, keyAt,
                                [&store, payloadMask](size_t s) { return uint32_t(store.get(s) & payloadMask); },
                                out.points.data(), out.first.get());
              } else {
                v = averageRuns(
                    map, a, e, v, keyAt,
                    [&](size_t s) {
                      if constexpr (!std::is_same_v<Sel, AllPoints>)
                        if (s + 2 * kAhead < e)
                          detail::prefetchRead(&idx[store.get(s + 2 * kAhead) & payloadMask]);
                      return idx[store.get(s) & payloadMask];
                    },
                    out.points.data(), out.first.get());
              }
            }
          }
        });
  }
  return out;
}

// Keys wider than 64 bits minus the payload: a stable sort of (key, selection position) pairs.
template <class Sel>
Voxels voxelsWide(const Map& map, const Sel& idx, const CellKey& keyOf, int bits, bool wantFirst,
                  Progress& progress) {
  std::vector<uint64_t> keys(idx.size());
  std::vector<uint32_t> order(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) keys[k] = keyOf(map.points[idx[k]]), order[k] = uint32_t(k);
  detail::radixSortPairs(keys, order, bits);
  progress.check(0.7, "voxel grid");
  size_t voxels = 0;
  for (size_t q = 0; q < keys.size(); ++q) voxels += q == 0 || keys[q] != keys[q - 1];
  Voxels out;
  out.points.resize(voxels);
  if (wantFirst) out.first = detail::freshArray<uint32_t>(voxels);
  averageRuns(map, 0, keys.size(), 0, [&](size_t s) { return keys[s]; }, [&](size_t s) { return idx[order[s]]; },
              out.points.data(), out.first.get());
  return out;
}

template <class T>
void pickFirst(const std::vector<T>& src, const uint32_t* first, size_t voxels, std::vector<T>& dst) {
  if (src.empty()) return;
  detail::reserveHuge(dst, voxels);
  dst.resize(voxels);
  parallelChunks(voxels, 16384, [&](size_t a, size_t e, const std::atomic<bool>&) {
    for (size_t v = a; v < e; ++v) {
      if (v + kAhead < e) detail::prefetchRead(&src[first[v + kAhead]]);
      dst[v] = src[first[v]];
    }
  });
}

template <class Sel>
Map voxelGridOf(const Map& map, const Sel& idx, const VoxelGridParams& params, const detail::VoxelGridPaths& paths,
                Progress& progress) {
  if (!(params.leafM > 0) || !std::isfinite(params.leafM))
    throwUsage("--voxel", "the voxel size must be a positive number of metres", "e.g. 0.05");
  if (idx.empty()) throwUsage("selection", "the selection is empty; nothing to down-sample");
  const size_t n = idx.size();
  std::vector<PieceScan> scans((n + kPiece - 1) / kPiece);
  parallelChunks(
      scans.size(), 1,
      [&](size_t c0, size_t c1, const std::atomic<bool>&) {
        for (size_t c = c0; c < c1; ++c) scans[c] = scanPiece(map, idx, c * kPiece, std::min(n, (c + 1) * kPiece));
      });
  // The first problem in selection order wins, as a serial scan would report it.
  Eigen::Array3f lo = Eigen::Array3f::Constant(INFINITY), hi = Eigen::Array3f::Constant(-INFINITY);
  bool increasing = true;
  for (const PieceScan& s : scans) {
    if (s.problem == PieceScan::kPastEnd) throwUsage("selection", "index past the map's end");
    if (s.problem == PieceScan::kNotFinite) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.min(s.lo);
    hi = hi.max(s.hi);
    increasing &= s.increasing;
  }
  // Cells are floor(p / leaf), monotone in p, so the cell range follows from the coordinate range.
  const double inv = 1.0 / params.leafM;
  auto cellOf = [inv](float v) { return std::floor(double(v) * inv); };
  Eigen::Array3d cLo, span;
  for (int d = 0; d < 3; ++d) {
    cLo[d] = cellOf(lo[d]);
    const double cHi = cellOf(hi[d]);
    if (std::abs(cLo[d]) > 1e9 || std::abs(cHi) > 1e9)
      throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
    span[d] = cHi - cLo[d] + 1;
  }
  if (span.prod() > 9.2e18)
    throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
  progress.check(0.2, "voxel grid");
  const uint64_t sx = uint64_t(span.x());
  const CellKey keyOf{inv, {int64_t(cLo.x()), int64_t(cLo.y()), int64_t(cLo.z())}, sx, sx * uint64_t(span.y())};
  const int bits = detail::bitsFor(uint64_t(span.prod()) - 1);
  bool wantFirst = !map.intensity.empty() || !map.classification.empty() || !map.returnNumber.empty() ||
                   !map.numberOfReturns.empty() || !map.rgb.empty() || !map.gpsTime.empty();
  for (const auto& f : map.extra) wantFirst |= !f.values.empty();
  const int payloadBits = detail::bitsFor(increasing ? idx.back() : n - 1);
  const int wordBits = bits - std::min(bits, kTopBits) + payloadBits;
  const size_t oneRound = paths.oneRoundPoints;
  Voxels vox =
      wordBits <= paths.splitWordBits
          ? voxelsPacked<SplitWords>(map, idx, keyOf, bits, increasing, payloadBits, wantFirst, oneRound, progress)
      : bits + payloadBits <= 64
          ? voxelsPacked<WideWords>(map, idx, keyOf, bits, increasing, payloadBits, wantFirst, oneRound, progress)
          : voxelsWide(map, idx, keyOf, bits, wantFirst, progress);
  progress.check(0.9, "voxel grid");

  Map out;
  out.offset = map.offset;
  out.sourcePath = map.sourcePath;
  out.format = map.format;
  out.lasVersionMajor = map.lasVersionMajor;
  out.lasVersionMinor = map.lasVersionMinor;
  out.lasPointFormat = map.lasPointFormat;
  out.crs = map.crs;
  out.points = std::move(vox.points);
  const size_t voxels = out.points.size();
  const uint32_t* first = vox.first.get();
  pickFirst(map.intensity, first, voxels, out.intensity);
  pickFirst(map.classification, first, voxels, out.classification);
  pickFirst(map.returnNumber, first, voxels, out.returnNumber);
  pickFirst(map.numberOfReturns, first, voxels, out.numberOfReturns);
  pickFirst(map.rgb, first, voxels, out.rgb);
  pickFirst(map.gpsTime, first, voxels, out.gpsTime);
  for (const auto& f : map.extra) {
    ScalarField g{f.name, {}};
    pickFirst(f.values, first, voxels, g.values);
    out.extra.push_back(std::move(g));
  }
  progress.check(1.0, "voxel grid");
  return out;
}

}  // namespace

Map detail::voxelGridWith(const Map& map, const Indices& idx, const VoxelGridParams& params,
                          const VoxelGridPaths& paths, Progress& progress) {
  return voxelGridOf(map, idx, params, paths, progress);
}

Map detail::voxelGridWith(const Map& map, const VoxelGridParams& params, const VoxelGridPaths& paths,
                          Progress& progress) {
  if (map.empty()) throwUsage("selection", "the map has no points; nothing to down-sample");
  if (map.size() > size_t(UINT32_MAX) + 1)
    throwUsage("selection", "the map has more points than a selection can index (2^32)");
  return voxelGridOf(map, AllPoints{map.size()}, params, paths, progress);
}

Map voxelGrid(const Map& map, const Indices& idx, const VoxelGridParams& params, Progress& progress) {
  return detail::voxelGridWith(map, idx, params, {}, progress);
}

Map voxelGrid(const Map& map, const VoxelGridParams& params, Progress& progress) {
  return detail::voxelGridWith(map, params, {}, progress);
}

}  // namespace cc
