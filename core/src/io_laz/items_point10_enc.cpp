// Item version 2 writers of the point10 family, mirroring items_point10.cpp.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"
#include "io_laz/item_encoders.h"

namespace cc::laz {

namespace {

class LazyEncModels {
 public:
  SymbolModel& at(uint32_t i) {
    SymbolModel& m = models_[i];
    if (!m.created()) m.create(256, false);
    return m;
  }

 private:
  std::vector<SymbolModel> models_ = std::vector<SymbolModel>(256);
};

class Point10Writer : public ItemWriter {
 public:
  explicit Point10Writer(ArithEncoder& enc) : enc_(enc) {}
  void start(const uint8_t* raw, unsigned&) override {
    std::memcpy(last_, raw, 20);
    last_[12] = last_[13] = 0;  // the decoder predicts the first intensity from 0
    for (int i = 0; i < 16; ++i) {
      medX_[i].reset();
      medY_[i].reset();
      lastIntensity_[i] = 0;
      lastHeight_[i / 2] = 0;
    }
  }
  void next(const uint8_t* rec, unsigned&) override {
    const uint32_t r = rec[14] & 7, n = (rec[14] >> 3) & 7;
    const uint32_t m = kReturnMap10[n][r], l = kReturnLevel10[n][r];
    const uint16_t intensity = loadU16(rec + 12), source = loadU16(rec + 18);
    uint32_t changed = 0;
    if (last_[14] != rec[14]) changed |= 32;
    if (lastIntensity_[m] != intensity) changed |= 16;
    if (last_[15] != rec[15]) changed |= 8;
    if (last_[16] != rec[16]) changed |= 4;
    if (last_[17] != rec[17]) changed |= 2;
    if (loadU16(last_ + 18) != source) changed |= 1;
    enc_.encodeSymbol(changed_, changed);
    if (changed & 32) enc_.encodeSymbol(bitByte_.at(last_[14]), rec[14]);
    if (changed & 16) {
      intensity_.encode(enc_, lastIntensity_[m], intensity, m < 3 ? m : 3);
      lastIntensity_[m] = intensity;
    }
    if (changed & 8) enc_.encodeSymbol(classification_.at(last_[15]), rec[15]);
    if (changed & 4) enc_.encodeSymbol(scanAngle_[(rec[14] >> 6) & 1], uint32_t(rec[16] - last_[16]) & 0xFF);
    if (changed & 2) enc_.encodeSymbol(userData_.at(last_[17]), rec[17]);
    if (changed & 1) pointSource_.encode(enc_, loadU16(last_ + 18), source);
    const uint32_t single = n == 1 ? 1 : 0;
    const int32_t dx = int32_t(loadU32(rec) - loadU32(last_));
    dx_.encode(enc_, medX_[m].get(), dx, single);
    medX_[m].add(dx);
    uint32_t k = dx_.lastK();
    const int32_t dy = int32_t(loadU32(rec + 4) - loadU32(last_ + 4));
    dy_.encode(enc_, medY_[m].get(), dy, single + (k < 20 ? (k & ~1u) : 20));
    medY_[m].add(dy);
    k = (dx_.lastK() + dy_.lastK()) / 2;
    const int32_t z = int32_t(loadU32(rec + 8));
    z_.encode(enc_, lastHeight_[l], z, single + (k < 18 ? (k & ~1u) : 18));
    lastHeight_[l] = z;
    std::memcpy(last_, rec, 20);
  }

 private:
  ArithEncoder& enc_;
  uint8_t last_[20];
  SymbolModel changed_{64, false};
  IntEncoder intensity_{16, 4};
  SymbolModel scanAngle_[2] = {{256, false}, {256, false}};
  IntEncoder pointSource_{16, 1};
  LazyEncModels bitByte_, classification_, userData_;
  IntEncoder dx_{32, 2}, dy_{32, 22}, z_{32, 20};
  Median5 medX_[16], medY_[16];
  uint16_t lastIntensity_[16];
  int32_t lastHeight_[8];
};

class GpsTime11Writer : public ItemWriter {
 public:
  explicit GpsTime11Writer(ArithEncoder& enc) : enc_(enc), gps_(false) {}
  void start(const uint8_t* raw, unsigned&) override { gps_.start(loadU64(raw)); }
  void next(const uint8_t* rec, unsigned&) override { gps_.next(enc_, loadU64(rec)); }

 private:
  ArithEncoder& enc_;
  GpsTimeEncoder gps_;
};

class Rgb12Writer : public ItemWriter {
 public:
  explicit Rgb12Writer(ArithEncoder& enc) : enc_(enc) {}
  void start(const uint8_t* raw, unsigned&) override {
    for (int i = 0; i < 3; ++i) last_[i] = loadU16(raw + 2 * i);
  }
  void next(const uint8_t* rec, unsigned&) override {
    const uint16_t rgb[3] = {loadU16(rec), loadU16(rec + 2), loadU16(rec + 4)};
    encodeRgb(enc_, models_, last_, rgb);
    for (int i = 0; i < 3; ++i) last_[i] = rgb[i];
  }

 private:
  ArithEncoder& enc_;
  RgbEncModels models_;
  uint16_t last_[3];
};

class ByteWriter : public ItemWriter {
 public:
  ByteWriter(ArithEncoder& enc, size_t n) : enc_(enc), last_(n), models_(n, SymbolModel(256, false)) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_.data(), raw, last_.size()); }
  void next(const uint8_t* rec, unsigned&) override {
    for (size_t i = 0; i < last_.size(); ++i) {
      enc_.encodeSymbol(models_[i], uint32_t(rec[i] - last_[i]) & 0xFF);
      last_[i] = rec[i];
    }
  }

 private:
  ArithEncoder& enc_;
  std::vector<uint8_t> last_;
  std::vector<SymbolModel> models_;
};

}  // namespace

std::unique_ptr<ItemWriter> makePoint14FamilyWriter(const LazItem& item);

std::unique_ptr<ItemWriter> makeWavepacketWriter(const LazItem& item, ArithEncoder& shared);

std::unique_ptr<ItemWriter> makeItemWriter(const LazItem& item, ArithEncoder& shared) {
  switch (item.type) {
    case LazItemType::Wavepacket13: case LazItemType::Wavepacket14: return makeWavepacketWriter(item, shared);
    case LazItemType::Point10: return std::make_unique<Point10Writer>(shared);
    case LazItemType::GpsTime11: return std::make_unique<GpsTime11Writer>(shared);
    case LazItemType::Rgb12: return std::make_unique<Rgb12Writer>(shared);
    case LazItemType::Byte: return std::make_unique<ByteWriter>(shared, item.size);
    default: return makePoint14FamilyWriter(item);
  }
}

}  // namespace cc::laz
