#include <cmath>

#include "io_laz/item_codecs.h"
#include "io_laz/item_encoders.h"

namespace cc::laz {

namespace {
inline int32_t clampByte(int32_t v) { return v <= 0 ? 0 : v >= 255 ? 255 : v; }
inline uint32_t fold(int32_t v) { return uint32_t(v) & 0xFF; }
constexpr int32_t kMultiMax = 500;
constexpr int32_t kMultiMin = -10;
}  // namespace

void encodeRgb(ArithEncoder& enc, RgbEncModels& m, const uint16_t last[3], const uint16_t c[3]) {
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

GpsTimeEncoder::GpsTimeEncoder(bool layered)
    : layered_(layered),
      multi_(uint32_t(kMultiMax - kMultiMin + (layered ? 5 : 6)), false),
      zeroDiff_(layered ? 5 : 6, false),
      ic_(32, 9) {}

void GpsTimeEncoder::start(uint64_t firstTimeBits) {
  last_ = next_ = 0;
  for (int i = 0; i < 4; ++i) time_[i] = 0, diff_[i] = 0, extremes_[i] = 0;
  time_[0] = firstTimeBits;
}

void GpsTimeEncoder::next(ArithEncoder& enc, uint64_t bits) {
  // Only the codes needed for any sequence are used: small difference, multiple of the last difference,
  // and a full restart; switching between interleaved sequences (a compression gain only) is not.
  const uint32_t shift = layered_ ? 1 : 0;
  const uint32_t fullCode = uint32_t(kMultiMax - kMultiMin + 2) - shift;
  uint64_t& t = time_[last_];
  const int64_t d64 = int64_t(bits - t);
  const bool fits = d64 == int64_t(int32_t(d64));
  const int32_t d = int32_t(d64);
  const auto restart = [&](SymbolModel& model, uint32_t code) {
    enc.encodeSymbol(model, code);
    ic_.encode(enc, int32_t(uint32_t(t >> 32)), int32_t(uint32_t(bits >> 32)), 8);
    enc.writeInt(uint32_t(bits));
    next_ = (next_ + 1) & 3;
    last_ = next_;
    time_[last_] = bits;
    diff_[last_] = 0;
    extremes_[last_] = 0;
  };
  if (diff_[last_] == 0) {
    if (bits == t) {
      enc.encodeSymbol(zeroDiff_, 0);  // v2 only: v3 never calls with an unchanged time
      return;
    }
    if (!fits) return restart(zeroDiff_, 2 - shift);
    enc.encodeSymbol(zeroDiff_, 1 - shift);
    ic_.encode(enc, 0, d, 0);
    diff_[last_] = d;
    extremes_[last_] = 0;
    t = bits;
    return;
  }
  if (bits == t) {
    enc.encodeSymbol(multi_, fullCode - 1);  // v2 "unchanged"
    return;
  }
  if (!fits) return restart(multi_, fullCode);
  const int32_t last = diff_[last_];
  const float ratio = float(d) / float(last);
  const int32_t multi = std::isfinite(ratio) && ratio > 0 && ratio < kMultiMax ? int32_t(std::lround(ratio)) : 0;
  if (multi == 1) {
    enc.encodeSymbol(multi_, 1);
    ic_.encode(enc, last, d, 1);
    extremes_[last_] = 0;
  } else if (multi >= 2) {
    enc.encodeSymbol(multi_, uint32_t(multi));
    ic_.encode(enc, int32_t(uint32_t(multi) * uint32_t(last)), d, multi < 10 ? 2 : 3);
  } else {
    enc.encodeSymbol(multi_, 0);
    ic_.encode(enc, 0, d, 7);
    if (++extremes_[last_] > 3) {
      diff_[last_] = d;
      extremes_[last_] = 0;
    }
  }
  t = bits;
}

}  // namespace cc::laz
