// Item version 2 readers of the point10 family; all read from the chunk's one arithmetic stream.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"

namespace cc::laz {

namespace {

class Point10Reader : public ItemReader {
 public:
  explicit Point10Reader(ArithDecoder& dec) : dec_(dec) {}

  void start(const uint8_t* raw, unsigned&) override {
    std::memcpy(last_, raw, 20);
    // The reference coder predicts the first intensity change from 0, not from the raw point.
    last_[12] = last_[13] = 0;
    for (int i = 0; i < 16; ++i) {
      medX_[i].reset();
      medY_[i].reset();
      lastIntensity_[i] = 0;
      lastHeight_[i / 2] = 0;
    }
  }

  void next(uint8_t* out, unsigned&) override {
    const uint32_t changed = dec_.decodeSymbol(changed_);
    uint32_t r, n, m, l;
    if (changed) {
      if (changed & 32) last_[14] = uint8_t(dec_.decodeSymbol(bitByte_.at(last_[14])));
      r = last_[14] & 7;
      n = (last_[14] >> 3) & 7;
      m = kReturnMap10[n][r];
      l = kReturnLevel10[n][r];
      if (changed & 16) {
        lastIntensity_[m] = uint16_t(intensity_.decode(dec_, lastIntensity_[m], m < 3 ? m : 3));
      }
      storeU16(last_ + 12, lastIntensity_[m]);
      if (changed & 8) last_[15] = uint8_t(dec_.decodeSymbol(classification_.at(last_[15])));
      if (changed & 4) {
        const uint32_t d = dec_.decodeSymbol(scanAngle_[(last_[14] >> 6) & 1]);
        last_[16] = uint8_t(d + last_[16]);
      }
      if (changed & 2) last_[17] = uint8_t(dec_.decodeSymbol(userData_.at(last_[17])));
      if (changed & 1) storeU16(last_ + 18, uint16_t(pointSource_.decode(dec_, loadU16(last_ + 18))));
    } else {
      r = last_[14] & 7;
      n = (last_[14] >> 3) & 7;
      m = kReturnMap10[n][r];
      l = kReturnLevel10[n][r];
    }
    const uint32_t single = n == 1 ? 1 : 0;
    int32_t diff = dx_.decode(dec_, medX_[m].get(), single);
    storeU32(last_, loadU32(last_) + uint32_t(diff));
    medX_[m].add(diff);
    uint32_t k = dx_.lastK();
    diff = dy_.decode(dec_, medY_[m].get(), single + (k < 20 ? (k & ~1u) : 20));
    storeU32(last_ + 4, loadU32(last_ + 4) + uint32_t(diff));
    medY_[m].add(diff);
    k = (dx_.lastK() + dy_.lastK()) / 2;
    lastHeight_[l] = z_.decode(dec_, lastHeight_[l], single + (k < 18 ? (k & ~1u) : 18));
    storeU32(last_ + 8, uint32_t(lastHeight_[l]));
    std::memcpy(out, last_, 20);
  }

 private:
  ArithDecoder& dec_;
  uint8_t last_[20];
  SymbolModel changed_{64, true};
  IntDecoder intensity_{16, 4};
  SymbolModel scanAngle_[2] = {{256, true}, {256, true}};
  IntDecoder pointSource_{16, 1};
  LazySymbolModels bitByte_{256}, classification_{256}, userData_{256};
  IntDecoder dx_{32, 2}, dy_{32, 22}, z_{32, 20};
  Median5 medX_[16], medY_[16];
  uint16_t lastIntensity_[16];
  int32_t lastHeight_[8];
};

class GpsTime11Reader : public ItemReader {
 public:
  explicit GpsTime11Reader(ArithDecoder& dec) : dec_(dec), gps_(false) {}
  void start(const uint8_t* raw, unsigned&) override { gps_.start(loadU64(raw)); }
  void next(uint8_t* out, unsigned&) override { storeU64(out, gps_.next(dec_)); }

 private:
  ArithDecoder& dec_;
  GpsTimeDecoder gps_;
};

class Rgb12Reader : public ItemReader {
 public:
  explicit Rgb12Reader(ArithDecoder& dec) : dec_(dec) {}
  void start(const uint8_t* raw, unsigned&) override {
    for (int i = 0; i < 3; ++i) last_[i] = loadU16(raw + 2 * i);
  }
  void next(uint8_t* out, unsigned&) override {
    uint16_t rgb[3];
    decodeRgb(dec_, models_, last_, rgb);
    for (int i = 0; i < 3; ++i) {
      storeU16(out + 2 * i, rgb[i]);
      last_[i] = rgb[i];
    }
  }

 private:
  ArithDecoder& dec_;
  RgbModels models_;
  uint16_t last_[3];
};

class ByteReader : public ItemReader {
 public:
  ByteReader(ArithDecoder& dec, size_t n) : dec_(dec), last_(n), models_(n, SymbolModel(256, true)) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_.data(), raw, last_.size()); }
  void next(uint8_t* out, unsigned&) override {
    for (size_t i = 0; i < last_.size(); ++i) {
      last_[i] = uint8_t(last_[i] + dec_.decodeSymbol(models_[i]));
      out[i] = last_[i];
    }
  }

 private:
  ArithDecoder& dec_;
  std::vector<uint8_t> last_;
  std::vector<SymbolModel> models_;
};

}  // namespace

std::unique_ptr<ItemReader> makePoint14FamilyReader(const LazItem& item);
std::unique_ptr<ItemReader> makeVersion1Reader(const LazItem& item, ArithDecoder& shared);

std::unique_ptr<ItemReader> makeItemReader(const LazItem& item, ArithDecoder& shared) {
  if (item.version == 1) return makeVersion1Reader(item, shared);
  switch (item.type) {
    case LazItemType::Point10: return std::make_unique<Point10Reader>(shared);
    case LazItemType::GpsTime11: return std::make_unique<GpsTime11Reader>(shared);
    case LazItemType::Rgb12: return std::make_unique<Rgb12Reader>(shared);
    case LazItemType::Byte: return std::make_unique<ByteReader>(shared, item.size);
    default: return makePoint14FamilyReader(item);
  }
}

}  // namespace cc::laz
