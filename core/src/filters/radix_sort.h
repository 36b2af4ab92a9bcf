// Stable LSD radix sort of unsigned keys carrying a 32-bit payload, shared by the voxel grid, the kNN grid and
// Euclidean clustering: cell keys of a few tens of bits sort in 2-4 linear passes, where std::sort of millions of
// points costs several times more. Stability is what makes ties keep selection order (first point of a voxel).
// radixSortWords sorts one bucket of packed (key, payload) words after an MSD pass (the voxel grid).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace cc::detail {

// Turns one radix pass's digit counts into the start offset of each digit value. False when every key has the
// same digit: that pass would copy the arrays unchanged and is skipped.
inline bool countsToOffsets(uint32_t* c, size_t buckets, size_t n) {
  if (*std::max_element(c, c + buckets) == n) return false;
  uint32_t sum = 0;
  for (size_t b = 0; b < buckets; ++b) {
    const uint32_t t = c[b];
    c[b] = sum;
    sum += t;
  }
  return true;
}

// Sorts keys ascending (stable), permuting payload alongside. Only the low `bits` bits of the keys are looked at
// (they must be zero above). Digits of at most 11 bits, as few passes as the bits need.
template <class Key>
void radixSortPairs(std::vector<Key>& keys, std::vector<uint32_t>& payload, int bits) {
  const size_t n = keys.size();
  if (n < 2 || bits <= 0) return;
  const int passes = (bits + 10) / 11;
  const int digit = (bits + passes - 1) / passes;
  const size_t buckets = size_t(1) << digit;
  const Key mask = Key(buckets - 1);
  // One read of the keys fills every pass's histogram.
  std::vector<uint32_t> count(buckets * size_t(passes), 0);
  for (Key k : keys)
    for (int p = 0; p < passes; ++p) ++count[size_t(p) * buckets + size_t((k >> (p * digit)) & mask)];
  std::vector<Key> k2(n);
  std::vector<uint32_t> p2(n);
  for (int p = 0; p < passes; ++p) {
    uint32_t* c = count.data() + size_t(p) * buckets;
    if (!countsToOffsets(c, buckets, n)) continue;
    const int shift = p * digit;
    for (size_t i = 0; i < n; ++i) {
      const uint32_t pos = c[(keys[i] >> shift) & mask]++;
      k2[pos] = keys[i];
      p2[pos] = payload[i];
    }
    keys.swap(k2);
    payload.swap(p2);
  }
}

// Number of bits needed to hold values 0..maxValue.
inline int bitsFor(uint64_t maxValue) {
  int b = 0;
  while (b < 64 && (maxValue >> b) != 0) ++b;
  return b;
}

// Scratch for radixSortWords, kept by the caller across many small sorts.
struct RadixScratch {
  std::vector<uint64_t> words;
  std::vector<uint32_t> count;
};

// Sorts words[0, n) by (word >> shift), stable: a key in the high bits and a payload below. Made for one bucket of
// an MSD pass, where keys share their top bits: only the bits in which this range's keys differ are sorted, in
// digits sized to n (at most 11 bits), so a bucket of a few thousand words takes one or two passes in cache.
inline void radixSortWords(uint64_t* words, size_t n, int shift, RadixScratch& scratch) {
  if (n < 2) return;
  if (n <= 32) {
    for (size_t i = 1; i < n; ++i) {
      const uint64_t w = words[i], k = w >> shift;
      size_t j = i;
      for (; j > 0 && (words[j - 1] >> shift) > k; --j) words[j] = words[j - 1];
      words[j] = w;
    }
    return;
  }
  uint64_t lo = ~uint64_t(0), hi = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint64_t k = words[i] >> shift;
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  const int bits = bitsFor(hi - lo);
  if (bits == 0) return;
  const int widest = std::min(11, std::max(4, bitsFor(n)));
  const int passes = (bits + widest - 1) / widest;
  const int digit = (bits + passes - 1) / passes;
  const size_t buckets = size_t(1) << digit;
  const uint64_t mask = buckets - 1;
  scratch.count.assign(buckets * size_t(passes), 0);
  uint32_t* count = scratch.count.data();
  for (size_t i = 0; i < n; ++i) {
    const uint64_t k = (words[i] >> shift) - lo;
    for (int p = 0; p < passes; ++p) ++count[size_t(p) * buckets + size_t((k >> (p * digit)) & mask)];
  }
  if (scratch.words.size() < n) scratch.words.resize(n);
  uint64_t* src = words;
  uint64_t* dst = scratch.words.data();
  for (int p = 0; p < passes; ++p) {
    uint32_t* c = count + size_t(p) * buckets;
    if (!countsToOffsets(c, buckets, n)) continue;
    const int at = p * digit;
    for (size_t i = 0; i < n; ++i) {
      const uint64_t w = src[i];
      dst[c[(((w >> shift) - lo) >> at) & mask]++] = w;
    }
    std::swap(src, dst);
  }
  if (src != words) std::copy(src, src + n, words);
}

}  // namespace cc::detail
