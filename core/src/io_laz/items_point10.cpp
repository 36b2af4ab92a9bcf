// Item version 2 readers of the point10 family; all read from the chunk's one arithmetic stream.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

class Point10Reader : public ItemReader {
 public:
  explicit Point10Reader(ArithDecoder& dec) : dec_(dec) {}

  void start(const uint8_t* raw, unsigned&) override { m_.start(raw); }

  void next(uint8_t* out, unsigned&) override {
    const uint32_t changed = dec_.decodeSymbol(m_.changed);
    uint32_t r, n, m, l;
    if (changed) {
      if (changed & 32) m_.last[14] = uint8_t(dec_.decodeSymbol(m_.bitByte.at(m_.last[14])));
      r = m_.last[14] & 7;
      n = (m_.last[14] >> 3) & 7;
      m = kReturnMap10[n][r];
      l = kReturnLevel10[n][r];
      if (changed & 16) {
        m_.lastIntensity[m] = uint16_t(m_.intensity.decode(dec_, m_.lastIntensity[m], m < 3 ? m : 3));
      }
      storeU16(m_.last + 12, m_.lastIntensity[m]);
      if (changed & 8) m_.last[15] = uint8_t(dec_.decodeSymbol(m_.classification.at(m_.last[15])));
      if (changed & 4) {
        const uint32_t d = dec_.decodeSymbol(m_.scanAngle[(m_.last[14] >> 6) & 1]);
        m_.last[16] = uint8_t(d + m_.last[16]);
      }
      if (changed & 2) m_.last[17] = uint8_t(dec_.decodeSymbol(m_.userData.at(m_.last[17])));
      if (changed & 1) storeU16(m_.last + 18, uint16_t(m_.pointSource.decode(dec_, loadU16(m_.last + 18))));
    } else {
      r = m_.last[14] & 7;
      n = (m_.last[14] >> 3) & 7;
      m = kReturnMap10[n][r];
      l = kReturnLevel10[n][r];
    }
    const uint32_t single = n == 1 ? 1 : 0;
    int32_t diff = m_.dx.decode(dec_, m_.medX[m].get(), single);
    storeU32(m_.last, loadU32(m_.last) + uint32_t(diff));
    m_.medX[m].add(diff);
    uint32_t k = m_.dx.lastK();
    diff = m_.dy.decode(dec_, m_.medY[m].get(), single + (k < 20 ? (k & ~1u) : 20));
    storeU32(m_.last + 4, loadU32(m_.last + 4) + uint32_t(diff));
    m_.medY[m].add(diff);
    k = (m_.dx.lastK() + m_.dy.lastK()) / 2;
    m_.lastHeight[l] = m_.z.decode(dec_, m_.lastHeight[l], single + (k < 18 ? (k & ~1u) : 18));
    storeU32(m_.last + 8, uint32_t(m_.lastHeight[l]));
    std::memcpy(out, m_.last, 20);
  }

 private:
  ArithDecoder& dec_;
  Point10Models<ArithDecoder> m_;
};

class GpsTime11Reader : public ItemReader {
 public:
  explicit GpsTime11Reader(ArithDecoder& dec) : dec_(dec), gps_(false) {}
  void start(const uint8_t* raw, unsigned&) override { gps_.start(loadU64(raw)); }
  void next(uint8_t* out, unsigned&) override { storeU64(out, decodeGpsTime(dec_, gps_)); }

 private:
  ArithDecoder& dec_;
  GpsTimeModels<ArithDecoder> gps_;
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
  RgbModels<ArithDecoder> models_;
  uint16_t last_[3];
};

class ByteReader : public ItemReader {
 public:
  ByteReader(ArithDecoder& dec, size_t n) : dec_(dec), m_(n) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(m_.last.data(), raw, m_.last.size()); }
  void next(uint8_t* out, unsigned&) override {
    for (size_t i = 0; i < m_.last.size(); ++i) {
      m_.last[i] = uint8_t(m_.last[i] + dec_.decodeSymbol(m_.models[i]));
      out[i] = m_.last[i];
    }
  }

 private:
  ArithDecoder& dec_;
  ByteModels<ArithDecoder> m_;
};

}  // namespace

std::unique_ptr<ItemReader> makePoint14FamilyReader(const LazItem& item);
std::unique_ptr<ItemReader> makeVersion1Reader(const LazItem& item, ArithDecoder& shared);
std::unique_ptr<ItemReader> makeWavepacketReader(const LazItem& item, ArithDecoder& shared);

std::unique_ptr<ItemReader> makeItemReader(const LazItem& item, ArithDecoder& shared) {
  if (item.type == LazItemType::Wavepacket13 || item.type == LazItemType::Wavepacket14)
    return makeWavepacketReader(item, shared);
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
