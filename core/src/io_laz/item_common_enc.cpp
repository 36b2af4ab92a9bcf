#include <cmath>

#include "io_laz/arith_encoder.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {
inline int32_t clampByte(int32_t v) { return v <= 0 ? 0 : v >= 255 ? 255 : v; }
inline uint32_t fold(int32_t v) { return uint32_t(v) & 0xFF; }
}  // namespace

void encodeRgb(ArithEncoder& enc, RgbModels<ArithEncoder>& m, const uint16_t last[3], const uint16_t c[3]) {
  const int32_t lo[3] = {c[0] & 0xFF, c[1] & 0xFF, c[2] & 0xFF}, hi[3] = {c[0] >> 8, c[1] >> 8, c[2] >> 8};
  const int32_t llo[3] = {last[0] & 0xFF, last[1] & 0xFF, last[2] & 0xFF};
  const int32_t lhi[3] = {last[0] >> 8, last[1] >> 8, last[2] >> 8};
  const bool colour = lo[0] != lo[1] || lo[0] != lo[2] || hi[0] != hi[1] || hi[0] != hi[2];
  uint32_t used = 0;
  if (lo[0] != llo[0]) used |= 1;
  if (hi[0] != lhi[0]) used |= 2;
  if (lo[1] != llo[1]) used |= 4;
  if (hi[1] != lhi[1]) used |= 8;
  if (lo[2] != llo[2]) used |= 16;
  if (hi[2] != lhi[2]) used |= 32;
  if (colour) used |= 64;
  enc.encodeSymbol(m.used, used);
  int32_t dl = 0, dh = 0;
  if (used & 1) {
    dl = lo[0] - llo[0];
    enc.encodeSymbol(m.diff[0], fold(dl));
  }
  if (used & 2) {
    dh = hi[0] - lhi[0];
    enc.encodeSymbol(m.diff[1], fold(dh));
  }
  if (!colour) return;
  if (used & 4) enc.encodeSymbol(m.diff[2], fold(lo[1] - clampByte(dl + llo[1])));
  if (used & 16) {
    dl = (dl + lo[1] - llo[1]) / 2;
    enc.encodeSymbol(m.diff[4], fold(lo[2] - clampByte(dl + llo[2])));
  }
  if (used & 8) enc.encodeSymbol(m.diff[3], fold(hi[1] - clampByte(dh + lhi[1])));
  if (used & 32) {
    dh = (dh + hi[1] - lhi[1]) / 2;
    enc.encodeSymbol(m.diff[5], fold(hi[2] - clampByte(dh + lhi[2])));
  }
}

void encodeGpsTime(ArithEncoder& enc, GpsTimeModels<ArithEncoder>& m, uint64_t bits) {
  // Only the codes needed for any sequence are used: small difference, multiple of the last difference,
  // and a full restart; switching between interleaved sequences (a compression gain only) is not.
  const uint32_t shift = m.layered ? 1 : 0;
  const uint32_t fullCode = uint32_t(kGpsMultiMax - kGpsMultiMin + 2) - shift;
  uint64_t& t = m.time[m.last];
  const int64_t d64 = int64_t(bits - t);
  const bool fits = d64 == int64_t(int32_t(d64));
  const int32_t d = int32_t(d64);
  const auto restart = [&](SymbolModel& model, uint32_t code) {
    enc.encodeSymbol(model, code);
    m.ic.encode(enc, int32_t(uint32_t(t >> 32)), int32_t(uint32_t(bits >> 32)), 8);
    enc.writeInt(uint32_t(bits));
    m.next = (m.next + 1) & 3;
    m.last = m.next;
    m.time[m.last] = bits;
    m.diff[m.last] = 0;
    m.extremes[m.last] = 0;
  };
  if (m.diff[m.last] == 0) {
    if (bits == t) {
      enc.encodeSymbol(m.zeroDiff, 0);  // v2 only: v3 never calls with an unchanged time
      return;
    }
    if (!fits) return restart(m.zeroDiff, 2 - shift);
    enc.encodeSymbol(m.zeroDiff, 1 - shift);
    m.ic.encode(enc, 0, d, 0);
    m.diff[m.last] = d;
    m.extremes[m.last] = 0;
    t = bits;
    return;
  }
  if (bits == t) {
    enc.encodeSymbol(m.multi, fullCode - 1);  // v2 "unchanged"
    return;
  }
  if (!fits) return restart(m.multi, fullCode);
  const int32_t lastDiff = m.diff[m.last];
  const float ratio = float(d) / float(lastDiff);
  const int32_t multi = std::isfinite(ratio) && ratio > 0 && ratio < kGpsMultiMax ? int32_t(std::lround(ratio)) : 0;
  if (multi == 1) {
    enc.encodeSymbol(m.multi, 1);
    m.ic.encode(enc, lastDiff, d, 1);
    m.extremes[m.last] = 0;
  } else if (multi >= 2) {
    enc.encodeSymbol(m.multi, uint32_t(multi));
    m.ic.encode(enc, int32_t(uint32_t(multi) * uint32_t(lastDiff)), d, multi < 10 ? 2 : 3);
  } else {
    enc.encodeSymbol(m.multi, 0);
    m.ic.encode(enc, 0, d, 7);
    if (++m.extremes[m.last] > 3) {
      m.diff[m.last] = d;
      m.extremes[m.last] = 0;
    }
  }
  t = bits;
}

}  // namespace cc::laz
