// Item version 2 writers of the point10 family, mirroring items_point10.cpp.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_encoders.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

class Point10Writer : public ItemWriter {
 public:
  explicit Point10Writer(ArithEncoder& enc) : enc_(enc) {}
  void start(const uint8_t* raw, unsigned&) override { m_.start(raw); }
  void next(const uint8_t* rec, unsigned&) override {
    const uint32_t r = rec[14] & 7, n = (rec[14] >> 3) & 7;
    const uint32_t m = kReturnMap10[n][r], l = kReturnLevel10[n][r];
    const uint16_t intensity = loadU16(rec + 12), source = loadU16(rec + 18);
    uint32_t changed = 0;
    if (m_.last[14] != rec[14]) changed |= 32;
    if (m_.lastIntensity[m] != intensity) changed |= 16;
    if (m_.last[15] != rec[15]) changed |= 8;
    if (m_.last[16] != rec[16]) changed |= 4;
    if (m_.last[17] != rec[17]) changed |= 2;
    if (loadU16(m_.last + 18) != source) changed |= 1;
    enc_.encodeSymbol(m_.changed, changed);
    if (changed & 32) enc_.encodeSymbol(m_.bitByte.at(m_.last[14]), rec[14]);
    if (changed & 16) {
      m_.intensity.encode(enc_, m_.lastIntensity[m], intensity, m < 3 ? m : 3);
      m_.lastIntensity[m] = intensity;
    }
    if (changed & 8) enc_.encodeSymbol(m_.classification.at(m_.last[15]), rec[15]);
    if (changed & 4) enc_.encodeSymbol(m_.scanAngle[(rec[14] >> 6) & 1], uint32_t(rec[16] - m_.last[16]) & 0xFF);
    if (changed & 2) enc_.encodeSymbol(m_.userData.at(m_.last[17]), rec[17]);
    if (changed & 1) m_.pointSource.encode(enc_, loadU16(m_.last + 18), source);
    const uint32_t single = n == 1 ? 1 : 0;
    const int32_t dx = int32_t(loadU32(rec) - loadU32(m_.last));
    m_.dx.encode(enc_, m_.medX[m].get(), dx, single);
    m_.medX[m].add(dx);
    uint32_t k = m_.dx.lastK();
    const int32_t dy = int32_t(loadU32(rec + 4) - loadU32(m_.last + 4));
    m_.dy.encode(enc_, m_.medY[m].get(), dy, single + (k < 20 ? (k & ~1u) : 20));
    m_.medY[m].add(dy);
    k = (m_.dx.lastK() + m_.dy.lastK()) / 2;
    const int32_t z = int32_t(loadU32(rec + 8));
    m_.z.encode(enc_, m_.lastHeight[l], z, single + (k < 18 ? (k & ~1u) : 18));
    m_.lastHeight[l] = z;
    std::memcpy(m_.last, rec, 20);
  }

 private:
  ArithEncoder& enc_;
  Point10Models<ArithEncoder> m_;
};

class GpsTime11Writer : public ItemWriter {
 public:
  explicit GpsTime11Writer(ArithEncoder& enc) : enc_(enc), gps_(false) {}
  void start(const uint8_t* raw, unsigned&) override { gps_.start(loadU64(raw)); }
  void next(const uint8_t* rec, unsigned&) override { encodeGpsTime(enc_, gps_, loadU64(rec)); }

 private:
  ArithEncoder& enc_;
  GpsTimeModels<ArithEncoder> gps_;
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
  RgbModels<ArithEncoder> models_;
  uint16_t last_[3];
};

class ByteWriter : public ItemWriter {
 public:
  ByteWriter(ArithEncoder& enc, size_t n) : enc_(enc), m_(n) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(m_.last.data(), raw, m_.last.size()); }
  void next(const uint8_t* rec, unsigned&) override {
    for (size_t i = 0; i < m_.last.size(); ++i) {
      enc_.encodeSymbol(m_.models[i], uint32_t(rec[i] - m_.last[i]) & 0xFF);
      m_.last[i] = rec[i];
    }
  }

 private:
  ArithEncoder& enc_;
  ByteModels<ArithEncoder> m_;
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
