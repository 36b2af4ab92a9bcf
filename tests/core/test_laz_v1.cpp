// LASzip version 1 items without an oracle file (GPSTIME11, RGB12, BYTE; POINT10 v1 has pf0_pointwise_v1):
// streams are made by test-side encoders written from LASzip's version 1 *writer*
// (laswriteitemcompressed_v1.cpp: which symbol and which integer-compressor context each case uses), and
// must decode to the records they were made from through compressor 1.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "io_laz/arith_encoder.h"
#include "io_laz/byte_order.h"
#include "io_laz/int_codec.h"
#include "io_laz/laz_decoder.h"

namespace cc {
namespace {

class GpsV1Writer {
 public:
  void start(uint64_t t) { last_ = int64_t(t); }
  void write(laz::ArithEncoder& enc, uint64_t bits) {
    const int64_t t = int64_t(bits);
    const int64_t d64 = t - last_;
    const bool fits = d64 == int64_t(int32_t(d64));
    const int32_t d = int32_t(d64);
    if (lastDiff_ == 0) {
      if (t == last_) return enc.encodeSymbol(zero_, 0);
      if (fits) {
        enc.encodeSymbol(zero_, 1);
        ic_.encode(enc, 0, d, 0);
        lastDiff_ = d;
      } else {
        enc.encodeSymbol(zero_, 2);
        enc.writeInt64(bits);
      }
      last_ = t;
      return;
    }
    if (t == last_) return enc.encodeSymbol(multi_, 511);
    if (!fits) {
      enc.encodeSymbol(multi_, 510);
      enc.writeInt64(bits);
      last_ = t;
      return;
    }
    const float ratio = float(d) / float(lastDiff_) + 0.5f;
    const int32_t m = ratio >= 509.0f ? 509 : ratio <= 0.0f ? 0 : int32_t(ratio);
    enc.encodeSymbol(multi_, uint32_t(m));
    if (m == 1) {
      ic_.encode(enc, lastDiff_, d, 1);
      lastDiff_ = d;
      extremes_ = 0;
    } else if (m == 0) {
      ic_.encode(enc, lastDiff_ / 4, d, 2);
      extreme(d);
    } else {
      ic_.encode(enc, int32_t(uint32_t(m) * uint32_t(lastDiff_)), d, m < 10 ? 3 : m < 50 ? 4 : 5);
      if (m == 509) extreme(d);
    }
    last_ = t;
  }

 private:
  void extreme(int32_t d) {
    if (++extremes_ > 3) {
      lastDiff_ = d;
      extremes_ = 0;
    }
  }
  laz::SymbolModel multi_{512, false}, zero_{3, false};
  laz::IntEncoder ic_{32, 6};
  int64_t last_ = 0;
  int32_t lastDiff_ = 0;
  int extremes_ = 0;
};

constexpr size_t kExtra = 5, kRl = 8 + 6 + kExtra;

std::vector<uint8_t> records(size_t n) {
  std::mt19937 rng(11);
  std::vector<uint8_t> recs(n * kRl);
  uint64_t t = 0x41D0000000000000ull;
  uint64_t step = 1000;
  uint16_t rgb[3] = {100, 100, 100};
  uint8_t extra[kExtra] = {1, 2, 3, 4, 5};
  for (size_t i = 0; i < n; ++i) {
    uint8_t* r = &recs[i * kRl];
    switch (rng() % 12) {
      case 0: break;                                   // same time
      case 1: t += step * (2 + rng() % 8); break;      // multiples with contexts 3..5
      case 2: t += step * (10 + rng() % 600); break;
      case 3: t -= step / 2; break;                    // backwards
      case 4: t += uint64_t(1) << 40; break;           // beyond 32 bits
      case 5: step = 1 + rng() % 5000; t += step; break;
      default: t += step; break;
    }
    laz::storeU64(r, t);
    const unsigned c = rng() % 6;
    if (c == 0) rgb[0] = rgb[1] = rgb[2] = uint16_t(rng());
    if (c == 1) rgb[rng() % 3] ^= uint16_t(1u << (rng() % 16));
    for (int k = 0; k < 3; ++k) laz::storeU16(r + 8 + 2 * k, rgb[k]);
    if (rng() % 3 == 0) extra[rng() % kExtra] = uint8_t(rng());
    std::memcpy(r + 14, extra, kExtra);
  }
  return recs;
}

// The stream as LASzip 1.x lays it out for compressor 1: the first record raw, then one arithmetic stream.
std::vector<uint8_t> encode(const std::vector<uint8_t>& recs) {
  const size_t n = recs.size() / kRl;
  std::vector<uint8_t> file(recs.begin(), recs.begin() + kRl), stream;
  laz::ArithEncoder enc(stream);
  GpsV1Writer gps;
  gps.start(laz::loadU64(recs.data()));
  laz::SymbolModel used(64, false);
  laz::IntEncoder rgbIc(8, 6), byteIc(8, kExtra);
  for (size_t i = 1; i < n; ++i) {
    const uint8_t* r = &recs[i * kRl];
    const uint8_t* l = r - kRl;
    gps.write(enc, laz::loadU64(r));
    uint32_t sym = 0;
    for (int b = 0; b < 6; ++b) sym |= uint32_t(l[8 + b] != r[8 + b]) << b;
    enc.encodeSymbol(used, sym);
    for (uint32_t b = 0; b < 6; ++b)
      if (sym & (1u << b)) rgbIc.encode(enc, l[8 + b], r[8 + b], b);
    for (uint32_t b = 0; b < kExtra; ++b) byteIc.encode(enc, l[14 + b], r[14 + b], b);
  }
  enc.finish();
  file.insert(file.end(), stream.begin(), stream.end());
  return file;
}

TEST(LazVersion1, GpsRgbAndByteItemsDecodeThroughCompressor1) {
  const size_t n = 20000;
  const std::vector<uint8_t> recs = records(n);
  const std::vector<uint8_t> file = encode(recs);
  LazInfo info;
  info.compressor = 1;
  info.items = {{LazItemType::GpsTime11, 8, 1}, {LazItemType::Rgb12, 6, 1}, {LazItemType::Byte, kExtra, 1}};
  LazMemorySource src(file.data(), file.size(), "v1.laz");
  std::vector<uint8_t> out;
  decodeLazPoints(src, info, {0, n, uint16_t(kRl)},
                  [&](const uint8_t* r, size_t c) { out.insert(out.end(), r, r + c * kRl); });
  ASSERT_EQ(out.size(), recs.size());
  size_t first = 0;
  while (first < out.size() && out[first] == recs[first]) ++first;
  EXPECT_EQ(first, out.size()) << "first difference in record " << first / kRl << " byte " << first % kRl;
}

}  // namespace
}  // namespace cc
