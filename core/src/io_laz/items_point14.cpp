// Item version 3 readers of the layered point14 family. Each reader keeps one context per scanner channel;
// a context starts as a copy of the channel it was switched from.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

class Point14Reader : public ItemReader {
 public:
  size_t layerCount() const override { return kLayers14; }
  void attachLayers(const LayerSpan* layers) override {
    for (int i = 0; i < kLayers14; ++i) {
      present_[i] = layers[i].begin != layers[i].end;
      dec_[i].start(layers[i].begin, layers[i].end);
    }
  }
  void start(const uint8_t* raw, unsigned& context) override {
    Point14 p;
    p.parse(raw);
    current_ = p.channel;
    ctx_[current_] = std::make_unique<Ctx>(p);
    context = current_;
  }
  void next(uint8_t* out, unsigned& context) override;

 private:
  using Ctx = Point14Models<ArithDecoder>;
  std::unique_ptr<Ctx> ctx_[4];
  unsigned current_ = 0;
  ArithDecoder dec_[kLayers14];
  bool present_[kLayers14] = {};
};

void Point14Reader::next(uint8_t* out, unsigned& context) {
  ArithDecoder& xy = dec_[kXY];
  Ctx* c = ctx_[current_].get();
  uint32_t changed;
  {
    const Point14& l = c->last;
    const uint32_t lpr = (l.returnNumber == 1 ? 1u : 0u) + (l.returnNumber >= l.returns ? 2u : 0u) +
                         (l.gpsChanged ? 4u : 0u);
    changed = xy.decodeSymbol(c->changed[lpr]);
    // Items after the point item see the channel only on the point where it switches, else channel 0:
    // that is what the reference coder passes along (LASzip issue 74), and the files follow it.
    context = 0;
    if (changed & 64) {
      const unsigned channel = (current_ + xy.decodeSymbol(c->channelDelta) + 1) % 4;
      if (!ctx_[channel]) ctx_[channel] = std::make_unique<Ctx>(c->last);
      current_ = channel;
      context = channel;
      c = ctx_[current_].get();
      c->last.channel = uint8_t(channel);
    }
  }
  Point14& p = c->last;
  const bool sourceChanged = changed & 32, gpsChanged = changed & 16, angleChanged = changed & 8;

  if (changed & 4) p.returns = uint8_t(xy.decodeSymbol(c->returnsModels.at(p.returns)));
  const uint32_t n = p.returns;
  switch (changed & 3) {
    case 1: p.returnNumber = (p.returnNumber + 1) & 15; break;
    case 2: p.returnNumber = (p.returnNumber + 15) & 15; break;
    case 3:
      if (gpsChanged) {
        p.returnNumber = uint8_t(xy.decodeSymbol(c->returnNumber.at(p.returnNumber)));
      } else {
        p.returnNumber = uint8_t((p.returnNumber + xy.decodeSymbol(c->returnNumberSameTime) + 2) & 15);
      }
      break;
    default: break;
  }
  const uint32_t r = p.returnNumber;
  const uint32_t m = kReturnMap14[n][r], l = kReturnLevel14[n][r];
  const uint32_t cpr = (r == 1 ? 2u : 0u) + (r >= n ? 1u : 0u);
  const uint32_t single = n == 1 ? 1 : 0;
  const uint32_t mg = (m << 1) | (gpsChanged ? 1u : 0u);

  int32_t diff = c->dx.decode(xy, c->medX[mg].get(), single);
  p.x = int32_t(uint32_t(p.x) + uint32_t(diff));
  c->medX[mg].add(diff);
  uint32_t k = c->dx.lastK();
  diff = c->dy.decode(xy, c->medY[mg].get(), single + (k < 20 ? (k & ~1u) : 20));
  p.y = int32_t(uint32_t(p.y) + uint32_t(diff));
  c->medY[mg].add(diff);

  if (present_[kZ]) {
    k = (c->dx.lastK() + c->dy.lastK()) / 2;
    p.z = c->z.decode(dec_[kZ], c->lastZ[l], single + (k < 18 ? (k & ~1u) : 18));
    c->lastZ[l] = p.z;
  }
  if (present_[kClass]) {
    const uint32_t ccc = ((p.classification & 0x1Fu) << 1) + (cpr == 3 ? 1u : 0u);
    p.classification = uint8_t(dec_[kClass].decodeSymbol(c->classification.at(ccc)));
  }
  if (present_[kFlags]) {
    const uint32_t lastFlags = (uint32_t(p.edge) << 5) | (uint32_t(p.scanDirection) << 4) | p.classFlags;
    const uint32_t f = dec_[kFlags].decodeSymbol(c->flags.at(lastFlags));
    p.edge = (f >> 5) & 1;
    p.scanDirection = (f >> 4) & 1;
    p.classFlags = f & 15;
  }
  if (present_[kIntensity]) {
    const uint32_t idx = (cpr << 1) | (gpsChanged ? 1u : 0u);
    p.intensity = uint16_t(c->intensity.decode(dec_[kIntensity], c->lastIntensity[idx], cpr));
    c->lastIntensity[idx] = p.intensity;
  }
  if (present_[kAngle] && angleChanged)
    p.scanAngle = int16_t(c->scanAngle.decode(dec_[kAngle], p.scanAngle, gpsChanged ? 1 : 0));
  if (present_[kUser]) p.userData = uint8_t(dec_[kUser].decodeSymbol(c->user.at(p.userData / 4)));
  if (present_[kSource] && sourceChanged)
    p.pointSource = uint16_t(c->pointSource.decode(dec_[kSource], p.pointSource));
  if (present_[kGps] && gpsChanged) p.gpsBits = decodeGpsTime(dec_[kGps], c->gps);
  p.store(out);
  p.gpsChanged = gpsChanged;
}

class RgbNir14Reader : public ItemReader {
 public:
  explicit RgbNir14Reader(bool nir) : nir_(nir) {}
  size_t layerCount() const override { return nir_ ? 2 : 1; }
  void attachLayers(const LayerSpan* layers) override {
    for (size_t i = 0; i < layerCount(); ++i) {
      present_[i] = layers[i].begin != layers[i].end;
      dec_[i].start(layers[i].begin, layers[i].end);
    }
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw, nir_)); }
  void next(uint8_t* out, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    uint16_t* last = owner->last;
    if (present_[0]) {
      uint16_t rgb[3];
      decodeRgb(dec_[0], c.rgb, last, rgb);
      for (int i = 0; i < 3; ++i) last[i] = rgb[i];
    }
    for (int i = 0; i < 3; ++i) storeU16(out + 2 * i, last[i]);
    if (!nir_) return;
    if (present_[1]) {
      const uint32_t used = dec_[1].decodeSymbol(c.nirUsed);
      uint32_t lo = last[3] & 0xFF, hi = last[3] >> 8;
      if (used & 1) lo = (dec_[1].decodeSymbol(c.nirDiff[0]) + lo) & 0xFF;
      if (used & 2) hi = (dec_[1].decodeSymbol(c.nirDiff[1]) + hi) & 0xFF;
      last[3] = uint16_t(lo | (hi << 8));
    }
    storeU16(out + 6, last[3]);
  }

 private:
  using Ctx = RgbNirModels<ArithDecoder>;
  bool nir_;
  ChannelSwitch<Ctx> sw_;
  ArithDecoder dec_[2];
  bool present_[2] = {};
};

class Byte14Reader : public ItemReader {
 public:
  explicit Byte14Reader(size_t n) : n_(n), dec_(n), present_(n) {}
  size_t layerCount() const override { return n_; }
  void attachLayers(const LayerSpan* layers) override {
    for (size_t i = 0; i < n_; ++i) {
      present_[i] = layers[i].begin != layers[i].end;
      dec_[i].start(layers[i].begin, layers[i].end);
    }
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw, n_)); }
  void next(uint8_t* out, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    uint8_t* last = owner->last.data();
    for (size_t i = 0; i < n_; ++i) {
      if (present_[i]) last[i] = uint8_t(last[i] + dec_[i].decodeSymbol(c.models[i]));
      out[i] = last[i];
    }
  }

 private:
  using Ctx = ByteModels<ArithDecoder>;
  size_t n_;
  ChannelSwitch<Ctx> sw_;
  std::vector<ArithDecoder> dec_;
  std::vector<char> present_;
};

}  // namespace

std::unique_ptr<ItemReader> makePoint14FamilyReader(const LazItem& item) {
  switch (item.type) {
    case LazItemType::Point14: return std::make_unique<Point14Reader>();
    case LazItemType::Rgb14: return std::make_unique<RgbNir14Reader>(false);
    case LazItemType::RgbNir14: return std::make_unique<RgbNir14Reader>(true);
    case LazItemType::Byte14: return std::make_unique<Byte14Reader>(item.size);
    default: throw CorruptStream("no decoder for this LASzip item");
  }
}

}  // namespace cc::laz
