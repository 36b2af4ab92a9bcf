// Item version 3 writers of the layered point14 family, mirroring items_point14.cpp (contexts per scanner
// channel, the channel passed to the other items only on the point where it switches).
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_encoders.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

class Point14Writer : public ItemWriter {
 public:
  Point14Writer() {
    for (auto& o : out_) enc_.emplace_back(std::make_unique<ArithEncoder>(o));
  }
  size_t layerCount() const override { return kLayers14; }
  void finishLayers(std::vector<std::vector<uint8_t>>& layers) override {
    for (int i = 0; i < kLayers14; ++i) {
      enc_[size_t(i)]->finish();
      layers.push_back(std::move(out_[i]));
    }
  }
  void start(const uint8_t* raw, unsigned& context) override {
    Point14 p;
    p.parse(raw);
    current_ = p.channel;
    ctx_[current_] = std::make_unique<Ctx>(p);
    context = current_;
  }
  void next(const uint8_t* rec, unsigned& context) override;

 private:
  using Ctx = Point14Models<ArithEncoder>;
  std::unique_ptr<Ctx> ctx_[4];
  unsigned current_ = 0;
  std::vector<uint8_t> out_[kLayers14];
  std::vector<std::unique_ptr<ArithEncoder>> enc_;
};

void Point14Writer::next(const uint8_t* rec, unsigned& context) {
  Point14 p;
  p.parse(rec);
  ArithEncoder& xy = *enc_[kXY];
  Ctx* old = ctx_[current_].get();
  const Point14& ol = old->last;
  const uint32_t lpr =
      (ol.returnNumber == 1 ? 1u : 0u) + (ol.returnNumber >= ol.returns ? 2u : 0u) + (ol.gpsChanged ? 4u : 0u);
  const bool switching = p.channel != current_;
  if (switching && !ctx_[p.channel]) ctx_[p.channel] = std::make_unique<Ctx>(old->last);
  Ctx* c = ctx_[p.channel].get();
  Point14& l = c->last;
  if (switching) l.channel = p.channel;

  const bool gpsChanged = p.gpsBits != l.gpsBits;
  const bool sourceChanged = p.pointSource != l.pointSource, angleChanged = p.scanAngle != l.scanAngle;
  const uint32_t rdiff = (uint32_t(p.returnNumber) + 16 - l.returnNumber) & 15;
  uint32_t changed = (switching ? 64u : 0u) | (sourceChanged ? 32u : 0u) | (gpsChanged ? 16u : 0u) |
                     (angleChanged ? 8u : 0u) | (p.returns != l.returns ? 4u : 0u);
  changed |= rdiff == 0 ? 0u : rdiff == 1 ? 1u : rdiff == 15 ? 2u : 3u;
  xy.encodeSymbol(old->changed[lpr], changed);
  context = 0;
  if (switching) {
    xy.encodeSymbol(old->channelDelta, (p.channel + 4 - current_ - 1) & 3);
    current_ = p.channel;
    context = current_;
  }
  if (changed & 4) {
    xy.encodeSymbol(c->returnsModels.at(l.returns), p.returns);
    l.returns = p.returns;
  }
  if ((changed & 3) == 3) {
    if (gpsChanged) xy.encodeSymbol(c->returnNumber.at(l.returnNumber), p.returnNumber);
    else xy.encodeSymbol(c->returnNumberSameTime, rdiff - 2);
  }
  l.returnNumber = p.returnNumber;
  const uint32_t n = l.returns, r = l.returnNumber;
  const uint32_t m = kReturnMap14[n][r], lv = kReturnLevel14[n][r];
  const uint32_t cpr = (r == 1 ? 2u : 0u) + (r >= n ? 1u : 0u);
  const uint32_t single = n == 1 ? 1 : 0;
  const uint32_t mg = (m << 1) | (gpsChanged ? 1u : 0u);

  const int32_t dx = int32_t(uint32_t(p.x) - uint32_t(l.x));
  c->dx.encode(xy, c->medX[mg].get(), dx, single);
  c->medX[mg].add(dx);
  uint32_t k = c->dx.lastK();
  const int32_t dy = int32_t(uint32_t(p.y) - uint32_t(l.y));
  c->dy.encode(xy, c->medY[mg].get(), dy, single + (k < 20 ? (k & ~1u) : 20));
  c->medY[mg].add(dy);
  l.x = p.x;
  l.y = p.y;

  k = (c->dx.lastK() + c->dy.lastK()) / 2;
  c->z.encode(*enc_[kZ], c->lastZ[lv], p.z, single + (k < 18 ? (k & ~1u) : 18));
  c->lastZ[lv] = l.z = p.z;

  const uint32_t ccc = ((l.classification & 0x1Fu) << 1) + (cpr == 3 ? 1u : 0u);
  enc_[kClass]->encodeSymbol(c->classification.at(ccc), p.classification);
  l.classification = p.classification;

  const uint32_t lastFlags = (uint32_t(l.edge) << 5) | (uint32_t(l.scanDirection) << 4) | l.classFlags;
  enc_[kFlags]->encodeSymbol(c->flags.at(lastFlags),
                             (uint32_t(p.edge) << 5) | (uint32_t(p.scanDirection) << 4) | p.classFlags);
  l.edge = p.edge;
  l.scanDirection = p.scanDirection;
  l.classFlags = p.classFlags;

  const uint32_t idx = (cpr << 1) | (gpsChanged ? 1u : 0u);
  c->intensity.encode(*enc_[kIntensity], c->lastIntensity[idx], p.intensity, cpr);
  c->lastIntensity[idx] = l.intensity = p.intensity;

  if (angleChanged) c->scanAngle.encode(*enc_[kAngle], l.scanAngle, p.scanAngle, gpsChanged ? 1 : 0);
  l.scanAngle = p.scanAngle;
  enc_[kUser]->encodeSymbol(c->user.at(l.userData / 4), p.userData);
  l.userData = p.userData;
  if (sourceChanged) c->pointSource.encode(*enc_[kSource], l.pointSource, p.pointSource);
  l.pointSource = p.pointSource;
  if (gpsChanged) encodeGpsTime(*enc_[kGps], c->gps, p.gpsBits);
  l.gpsBits = p.gpsBits;
  l.gpsChanged = gpsChanged;
}

class RgbNir14Writer : public ItemWriter {
 public:
  explicit RgbNir14Writer(bool nir) : nir_(nir), rgbEnc_(out_[0]), nirEnc_(out_[1]) {}
  size_t layerCount() const override { return nir_ ? 2 : 1; }
  void finishLayers(std::vector<std::vector<uint8_t>>& layers) override {
    rgbEnc_.finish();
    layers.push_back(std::move(out_[0]));
    if (!nir_) return;
    nirEnc_.finish();
    layers.push_back(std::move(out_[1]));
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw, nir_)); }
  void next(const uint8_t* rec, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    uint16_t* last = owner->last;
    const uint16_t rgb[3] = {loadU16(rec), loadU16(rec + 2), loadU16(rec + 4)};
    encodeRgb(rgbEnc_, c.rgb, last, rgb);
    for (int i = 0; i < 3; ++i) last[i] = rgb[i];
    if (!nir_) return;
    const uint16_t nir = loadU16(rec + 6);
    const uint32_t used = ((nir & 0xFF) != (last[3] & 0xFF) ? 1u : 0u) | ((nir >> 8) != (last[3] >> 8) ? 2u : 0u);
    nirEnc_.encodeSymbol(c.nirUsed, used);
    if (used & 1) nirEnc_.encodeSymbol(c.nirDiff[0], uint32_t((nir & 0xFF) - (last[3] & 0xFF)) & 0xFF);
    if (used & 2) nirEnc_.encodeSymbol(c.nirDiff[1], uint32_t((nir >> 8) - (last[3] >> 8)) & 0xFF);
    last[3] = nir;
  }

 private:
  using Ctx = RgbNirModels<ArithEncoder>;
  bool nir_;
  std::vector<uint8_t> out_[2];
  ArithEncoder rgbEnc_, nirEnc_;
  ChannelSwitch<Ctx> sw_;
};

class Byte14Writer : public ItemWriter {
 public:
  explicit Byte14Writer(size_t n) : n_(n), out_(n) {
    for (auto& o : out_) enc_.emplace_back(std::make_unique<ArithEncoder>(o));
  }
  size_t layerCount() const override { return n_; }
  void finishLayers(std::vector<std::vector<uint8_t>>& layers) override {
    for (size_t i = 0; i < n_; ++i) {
      enc_[i]->finish();
      layers.push_back(std::move(out_[i]));
    }
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw, n_)); }
  void next(const uint8_t* rec, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    uint8_t* last = owner->last.data();
    for (size_t i = 0; i < n_; ++i) {
      enc_[i]->encodeSymbol(c.models[i], uint32_t(rec[i] - last[i]) & 0xFF);
      last[i] = rec[i];
    }
  }

 private:
  using Ctx = ByteModels<ArithEncoder>;
  size_t n_;
  std::vector<std::vector<uint8_t>> out_;
  std::vector<std::unique_ptr<ArithEncoder>> enc_;
  ChannelSwitch<Ctx> sw_;
};

}  // namespace

std::unique_ptr<ItemWriter> makePoint14FamilyWriter(const LazItem& item) {
  switch (item.type) {
    case LazItemType::Point14: return std::make_unique<Point14Writer>();
    case LazItemType::Rgb14: return std::make_unique<RgbNir14Writer>(false);
    case LazItemType::RgbNir14: return std::make_unique<RgbNir14Writer>(true);
    case LazItemType::Byte14: return std::make_unique<Byte14Writer>(item.size);
    default: return nullptr;
  }
}

}  // namespace cc::laz
