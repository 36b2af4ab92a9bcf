// Item version 1 readers of the point10 family (LASzip 1.x, compressor 1 and early compressor 2 files):
// coordinates first, predicted from the median of the last three differences, then the changed-fields
// symbol; colours, extra bytes and scan angle go through the integer compressor rather than byte models.
// Learnt from LASzip's lasreaditemcompressed_v1.cpp; only POINT10 v1 has an oracle (pf0_pointwise_v1).
#include <algorithm>
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

int32_t median3(const int32_t v[3]) {
  return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
}

class Point10V1Reader : public ItemReader {
 public:
  explicit Point10V1Reader(ArithDecoder& dec) : dec_(dec) {}

  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_, raw, 20); }

  void next(uint8_t* out, unsigned&) override {
    const int32_t dx = dx_.decode(dec_, median3(lastDx_), 0);
    storeU32(last_, loadU32(last_) + uint32_t(dx));
    uint32_t k = dx_.lastK();
    const int32_t dy = dy_.decode(dec_, median3(lastDy_), std::min(k, 19u));
    storeU32(last_ + 4, loadU32(last_ + 4) + uint32_t(dy));
    k = (k + dy_.lastK()) / 2;
    storeU32(last_ + 8, uint32_t(z_.decode(dec_, int32_t(loadU32(last_ + 8)), std::min(k, 19u))));
    const uint32_t changed = dec_.decodeSymbol(changed_);
    if (changed & 32) storeU16(last_ + 12, uint16_t(intensity_.decode(dec_, loadU16(last_ + 12))));
    if (changed & 16) last_[14] = uint8_t(dec_.decodeSymbol(bitByte_.at(last_[14])));
    if (changed & 8) last_[15] = uint8_t(dec_.decodeSymbol(classification_.at(last_[15])));
    if (changed & 4) last_[16] = uint8_t(scanAngle_.decode(dec_, last_[16], k < 3 ? 1 : 0));
    if (changed & 2) last_[17] = uint8_t(dec_.decodeSymbol(userData_.at(last_[17])));
    if (changed & 1) storeU16(last_ + 18, uint16_t(pointSource_.decode(dec_, loadU16(last_ + 18))));
    lastDx_[slot_] = dx;
    lastDy_[slot_] = dy;
    slot_ = slot_ == 2 ? 0 : slot_ + 1;
    std::memcpy(out, last_, 20);
  }

 private:
  ArithDecoder& dec_;
  uint8_t last_[20];
  int32_t lastDx_[3] = {0, 0, 0}, lastDy_[3] = {0, 0, 0};
  unsigned slot_ = 0;
  IntDecoder dx_{32, 1}, dy_{32, 20}, z_{32, 20};
  IntDecoder intensity_{16, 1}, scanAngle_{8, 2}, pointSource_{16, 1};
  SymbolModel changed_{64, true};
  LazyModels<ArithDecoder> bitByte_{256, 256}, classification_{256, 256}, userData_{256, 256};
};

// GPS time v1: one sequence, the difference predicted as a multiple (0..509) of the last one.
class GpsTime11V1Reader : public ItemReader {
 public:
  explicit GpsTime11V1Reader(ArithDecoder& dec) : dec_(dec) {}
  void start(const uint8_t* raw, unsigned&) override { time_ = loadU64(raw); }

  void next(uint8_t* out, unsigned&) override {
    if (lastDiff_ == 0) {
      const uint32_t s = dec_.decodeSymbol(zeroDiff_);
      if (s == 1) {
        lastDiff_ = ic_.decode(dec_, 0, 0);
        time_ += uint64_t(int64_t(lastDiff_));
      } else if (s == 2) {
        time_ = dec_.readInt64();
      }
    } else {
      const uint32_t multi = dec_.decodeSymbol(multi_);
      if (multi < kFull) {
        int32_t d;
        if (multi == 1) {
          d = ic_.decode(dec_, lastDiff_, 1);
          lastDiff_ = d;
          extremes_ = 0;
        } else if (multi == 0) {
          d = ic_.decode(dec_, lastDiff_ / 4, 2);
          countExtreme(d);
        } else {
          const int32_t pred = int32_t(multi * uint32_t(lastDiff_));
          d = ic_.decode(dec_, pred, multi < 10 ? 3 : multi < 50 ? 4 : 5);
          if (multi == kFull - 1) countExtreme(d);
        }
        time_ += uint64_t(int64_t(d));
      } else if (multi == kFull) {
        time_ = dec_.readInt64();
      }  // kFull + 1: unchanged
    }
    storeU64(out, time_);
  }

 private:
  static constexpr uint32_t kFull = 510;  // symbol for a raw 64-bit time; 511 means unchanged
  // A difference far from the prediction becomes the new reference only after it repeats.
  void countExtreme(int32_t d) {
    if (++extremes_ > 3) {
      lastDiff_ = d;
      extremes_ = 0;
    }
  }
  ArithDecoder& dec_;
  SymbolModel multi_{512, true}, zeroDiff_{3, true};
  IntDecoder ic_{32, 6};
  uint64_t time_ = 0;
  int32_t lastDiff_ = 0;
  int extremes_ = 0;
};

class Rgb12V1Reader : public ItemReader {
 public:
  explicit Rgb12V1Reader(ArithDecoder& dec) : dec_(dec) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_, raw, 6); }
  void next(uint8_t* out, unsigned&) override {
    // Byte i of the six colour bytes (red low, red high, green low, ...) changed when bit i is set.
    const uint32_t used = dec_.decodeSymbol(used_);
    for (uint32_t i = 0; i < 6; ++i)
      if (used & (1u << i)) last_[i] = uint8_t(ic_.decode(dec_, last_[i], i));
    std::memcpy(out, last_, 6);
  }

 private:
  ArithDecoder& dec_;
  SymbolModel used_{64, true};
  IntDecoder ic_{8, 6};
  uint8_t last_[6];
};

class ByteV1Reader : public ItemReader {
 public:
  ByteV1Reader(ArithDecoder& dec, size_t n) : dec_(dec), last_(n), ic_(8, uint32_t(n)) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_.data(), raw, last_.size()); }
  void next(uint8_t* out, unsigned&) override {
    for (size_t i = 0; i < last_.size(); ++i) last_[i] = uint8_t(ic_.decode(dec_, last_[i], uint32_t(i)));
    std::memcpy(out, last_.data(), last_.size());
  }

 private:
  ArithDecoder& dec_;
  std::vector<uint8_t> last_;
  IntDecoder ic_;
};

}  // namespace

std::unique_ptr<ItemReader> makeVersion1Reader(const LazItem& item, ArithDecoder& shared) {
  switch (item.type) {
    case LazItemType::Point10: return std::make_unique<Point10V1Reader>(shared);
    case LazItemType::GpsTime11: return std::make_unique<GpsTime11V1Reader>(shared);
    case LazItemType::Rgb12: return std::make_unique<Rgb12V1Reader>(shared);
    case LazItemType::Byte: return std::make_unique<ByteV1Reader>(shared, item.size);
    default: throw CorruptStream("no version 1 codec for this item");
  }
}

}  // namespace cc::laz
