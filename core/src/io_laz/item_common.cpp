#include "io_laz/item_models.h"

namespace cc::laz {

void Median5::add(int32_t x) {
  // Keeps the five values sorted and alternates which end is dropped, so the middle tracks recent values.
  if (high_) {
    if (x < v_[2]) {
      v_[4] = v_[3];
      v_[3] = v_[2];
      if (x < v_[0]) {
        v_[2] = v_[1];
        v_[1] = v_[0];
        v_[0] = x;
      } else if (x < v_[1]) {
        v_[2] = v_[1];
        v_[1] = x;
      } else {
        v_[2] = x;
      }
    } else {
      if (x < v_[3]) {
        v_[4] = v_[3];
        v_[3] = x;
      } else {
        v_[4] = x;
      }
      high_ = false;
    }
  } else {
    if (v_[2] < x) {
      v_[0] = v_[1];
      v_[1] = v_[2];
      if (v_[4] < x) {
        v_[2] = v_[3];
        v_[3] = v_[4];
        v_[4] = x;
      } else if (v_[3] < x) {
        v_[2] = v_[3];
        v_[3] = x;
      } else {
        v_[2] = x;
      }
    } else {
      if (v_[1] < x) {
        v_[0] = v_[1];
        v_[1] = x;
      } else {
        v_[0] = x;
      }
      high_ = true;
    }
  }
}

// The format's context tables (LASzip): they also give distinct contexts to r/n combinations that
// badly-written files use (numbering from 0, r > n).
const uint8_t kReturnMap10[8][8] = {
    {15, 14, 13, 12, 11, 10, 9, 8}, {14, 0, 1, 3, 6, 10, 10, 9},   {13, 1, 2, 4, 7, 11, 11, 10},
    {12, 3, 4, 5, 8, 12, 12, 11},   {11, 6, 7, 8, 9, 13, 13, 12},  {10, 10, 11, 12, 13, 14, 14, 13},
    {9, 10, 11, 12, 13, 14, 15, 14}, {8, 9, 10, 11, 12, 13, 14, 15}};
const uint8_t kReturnLevel10[8][8] = {
    {0, 1, 2, 3, 4, 5, 6, 7}, {1, 0, 1, 2, 3, 4, 5, 6}, {2, 1, 0, 1, 2, 3, 4, 5}, {3, 2, 1, 0, 1, 2, 3, 4},
    {4, 3, 2, 1, 0, 1, 2, 3}, {5, 4, 3, 2, 1, 0, 1, 2}, {6, 5, 4, 3, 2, 1, 0, 1}, {7, 6, 5, 4, 3, 2, 1, 0}};
const uint8_t kReturnMap14[16][16] = {
    {0, 1, 2, 3, 4, 5, 3, 4, 4, 5, 5, 5, 5, 5, 5, 5}, {1, 0, 1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3},
    {2, 1, 2, 4, 4, 4, 4, 4, 4, 4, 4, 3, 3, 3, 3, 3}, {3, 3, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {4, 3, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4}, {5, 3, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {3, 3, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4}, {4, 3, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4},
    {4, 3, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4}, {5, 3, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4},
    {5, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4}, {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 4, 4, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4, 4}, {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5}, {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5}};

// The point14 level table is the distance |n - r| capped at 7.
const uint8_t kReturnLevel14[16][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7},
    {1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7, 7, 7, 7, 7},
    {2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7, 7, 7, 7},
    {3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7, 7, 7},
    {4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7, 7},
    {5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7},
    {6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7},
    {7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7, 7},
    {7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6, 7},
    {7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6},
    {7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5},
    {7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4},
    {7, 7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3},
    {7, 7, 7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2},
    {7, 7, 7, 7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0, 1},
    {7, 7, 7, 7, 7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0}};

namespace {
inline uint32_t clampByte(int32_t v) { return v <= 0 ? 0u : v >= 255 ? 255u : uint32_t(v); }
}  // namespace

void decodeRgb(ArithDecoder& dec, RgbModels<ArithDecoder>& m, const uint16_t last[3], uint16_t out[3]) {
  // Bits of `used` say which of the six colour bytes differ from the last point; bit 6 says the colour is
  // not grey. Green and blue are predicted from red's change.
  const uint32_t used = dec.decodeSymbol(m.used);
  uint32_t lo0 = last[0] & 0xFF, hi0 = last[0] >> 8;
  if (used & 1) lo0 = (dec.decodeSymbol(m.diff[0]) + lo0) & 0xFF;
  if (used & 2) hi0 = (dec.decodeSymbol(m.diff[1]) + hi0) & 0xFF;
  out[0] = uint16_t(lo0 | (hi0 << 8));
  if (!(used & 64)) {
    out[1] = out[2] = out[0];
    return;
  }
  int32_t d = int32_t(lo0) - int32_t(last[0] & 0xFF);
  uint32_t lo1 = last[1] & 0xFF, lo2 = last[2] & 0xFF;
  if (used & 4) lo1 = (dec.decodeSymbol(m.diff[2]) + clampByte(d + int32_t(last[1] & 0xFF))) & 0xFF;
  if (used & 16) {
    d = (d + int32_t(lo1) - int32_t(last[1] & 0xFF)) / 2;
    lo2 = (dec.decodeSymbol(m.diff[4]) + clampByte(d + int32_t(last[2] & 0xFF))) & 0xFF;
  }
  d = int32_t(hi0) - int32_t(last[0] >> 8);
  uint32_t hi1 = last[1] >> 8, hi2 = last[2] >> 8;
  if (used & 8) hi1 = (dec.decodeSymbol(m.diff[3]) + clampByte(d + int32_t(last[1] >> 8))) & 0xFF;
  if (used & 32) {
    d = (d + int32_t(hi1) - int32_t(last[1] >> 8)) / 2;
    hi2 = (dec.decodeSymbol(m.diff[5]) + clampByte(d + int32_t(last[2] >> 8))) & 0xFF;
  }
  out[1] = uint16_t(lo1 | (hi1 << 8));
  out[2] = uint16_t(lo2 | (hi2 << 8));
}

uint64_t decodeGpsTime(ArithDecoder& dec, GpsTimeModels<ArithDecoder>& m) {
  // Symbol layout: v2 reserves 0 (zero-diff model) and 511 (multi model) for "unchanged"; v3 knows from the
  // point layer that the time changed, so its codes sit one lower.
  const int32_t shift = m.layered ? 1 : 0;
  const int32_t fullCode = kGpsMultiMax - kGpsMultiMin + 2 - shift;  // 512 (v2) or 511 (v3)
  // A full time opens the next sequence: its high half predicted from the current time's, its low half raw.
  const auto restart = [&](uint64_t current) {
    m.next = (m.next + 1) & 3;
    const uint32_t high = uint32_t(m.ic.decode(dec, int32_t(uint32_t(current >> 32)), 8));
    m.time[m.next] = (uint64_t(high) << 32) | dec.readInt();
    m.last = m.next;
    m.diff[m.last] = 0;
    m.extremes[m.last] = 0;
    return m.time[m.last];
  };
  for (int hops = 0; hops < 8; ++hops) {
    uint64_t& t = m.time[m.last];
    if (m.diff[m.last] == 0) {
      const int32_t sym = int32_t(dec.decodeSymbol(m.zeroDiff)) + shift;
      if (sym == 0) return t;
      if (sym == 1) {
        m.diff[m.last] = m.ic.decode(dec, 0, 0);
        t += uint64_t(int64_t(m.diff[m.last]));
        m.extremes[m.last] = 0;
        return t;
      }
      if (sym == 2) return restart(t);
      m.last = (m.last + unsigned(sym - 2)) & 3;
      continue;
    }
    int32_t multi = int32_t(dec.decodeSymbol(m.multi));
    if (multi == 1) {
      t += uint64_t(int64_t(m.ic.decode(dec, m.diff[m.last], 1)));
      m.extremes[m.last] = 0;
      return t;
    }
    if (multi < fullCode - 1 + shift) {
      int32_t d;
      if (multi == 0) {
        d = m.ic.decode(dec, 0, 7);
        if (++m.extremes[m.last] > 3) {
          m.diff[m.last] = d;
          m.extremes[m.last] = 0;
        }
      } else if (multi < kGpsMultiMax) {
        d = m.ic.decode(dec, int32_t(uint32_t(multi) * uint32_t(m.diff[m.last])), multi < 10 ? 2 : 3);
      } else if (multi == kGpsMultiMax) {
        d = m.ic.decode(dec, int32_t(uint32_t(kGpsMultiMax) * uint32_t(m.diff[m.last])), 4);
        if (++m.extremes[m.last] > 3) {
          m.diff[m.last] = d;
          m.extremes[m.last] = 0;
        }
      } else {
        multi = kGpsMultiMax - multi;
        if (multi > kGpsMultiMin) {
          d = m.ic.decode(dec, int32_t(uint32_t(multi) * uint32_t(m.diff[m.last])), 5);
        } else {
          d = m.ic.decode(dec, int32_t(uint32_t(kGpsMultiMin) * uint32_t(m.diff[m.last])), 6);
          if (++m.extremes[m.last] > 3) {
            m.diff[m.last] = d;
            m.extremes[m.last] = 0;
          }
        }
      }
      t += uint64_t(int64_t(d));
      return t;
    }
    if (!m.layered && multi == fullCode - 1) return t;  // v2 "unchanged"
    if (multi == fullCode) return restart(t);
    m.last = (m.last + unsigned(multi - fullCode)) & 3;
  }
  throw CorruptStream("GPS time stream switches sequences without end");
}

}  // namespace cc::laz
