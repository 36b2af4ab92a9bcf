// The model tables and predictor state of the LAZ item codecs, written once for both sides. A reader
// instantiates them over ArithDecoder and a writer over ArithEncoder: the bitstream requires both to start
// from the same models and to update the same state, so only the coding of each symbol differs between
// items_*.cpp and items_*_enc.cpp. Layouts and contexts follow LASzip (lasreaditemcompressed_v2/_v3).
#pragma once
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "io_laz/arith_decoder.h"
#include "io_laz/byte_order.h"
#include "io_laz/int_codec.h"

namespace cc::laz {

// What a table needs to know of its side: decoding symbol models keep a lookup table (arith_models.h), and
// integers go through the matching half of the integer compressor.
template <class Coder>
struct CoderSide;
template <>
struct CoderSide<ArithDecoder> {
  static constexpr bool kDecoding = true;
  using Int = IntDecoder;
};
template <>
struct CoderSide<ArithEncoder> {
  static constexpr bool kDecoding = false;
  using Int = IntEncoder;
};
template <class Coder>
constexpr bool kDecoding = CoderSide<Coder>::kDecoding;
template <class Coder>
using IntCodec = typename CoderSide<Coder>::Int;

// Models that exist for each possible previous value are made on first use, like the reference coder
// (an unused model costs nothing then, and a fresh model equals a reset one).
template <class Coder>
class LazyModels {
 public:
  LazyModels(size_t count, uint32_t symbols) : symbols_(symbols), models_(count) {}
  SymbolModel& at(size_t i) {
    SymbolModel& m = models_[i];
    if (!m.created()) m.create(symbols_, kDecoding<Coder>);
    return m;
  }

 private:
  uint32_t symbols_;
  std::vector<SymbolModel> models_;
};

// The reference reader switches its working copy only when it enters a channel it has not seen in this
// chunk; entering a seen channel keeps reading from (and writing to) the previous channel's last values.
// Files are written with the same behaviour, so both sides reproduce it. Ctx::following(from) makes the
// context of a channel entered for the first time: fresh models, the last values of `from`.
template <class Ctx>
struct ChannelSwitch {
  std::unique_ptr<Ctx> ctx[4];
  unsigned current = 0;

  // The chunk's first context, in the channel the point item chose.
  void start(unsigned channel, std::unique_ptr<Ctx> first) {
    current = channel;
    ctx[current] = std::move(first);
  }
  // Returns the context whose models code this point and sets `owner` to the one whose last values it
  // predicts from.
  Ctx& enter(unsigned channel, Ctx*& owner) {
    owner = ctx[current].get();
    if (channel != current) {
      current = channel;
      if (!ctx[channel]) {
        ctx[channel] = Ctx::following(*owner);
        owner = ctx[channel].get();
      }
    }
    return *ctx[current];
  }
};

// Running median of the last five values (the XY difference predictor).
class Median5 {
 public:
  void reset() {
    for (auto& v : v_) v = 0;
    high_ = true;
  }
  int32_t get() const { return v_[2]; }
  void add(int32_t x);

 private:
  int32_t v_[5] = {0, 0, 0, 0, 0};
  bool high_ = true;
};

// Context tables indexed [number of returns][return number].
extern const uint8_t kReturnMap10[8][8];
extern const uint8_t kReturnLevel10[8][8];
extern const uint8_t kReturnMap14[16][16];
extern const uint8_t kReturnLevel14[16][16];

// The RGB predictor shared by RGB12 v2 and the RGB layer of RGB14/RGBNIR14 v3.
template <class Coder>
struct RgbModels {
  static constexpr bool kDec = kDecoding<Coder>;
  SymbolModel used{128, kDec};
  SymbolModel diff[6] = {{256, kDec}, {256, kDec}, {256, kDec}, {256, kDec}, {256, kDec}, {256, kDec}};
};
void decodeRgb(ArithDecoder& dec, RgbModels<ArithDecoder>& m, const uint16_t last[3], uint16_t out[3]);
void encodeRgb(ArithEncoder& enc, RgbModels<ArithEncoder>& m, const uint16_t last[3], const uint16_t rgb[3]);

// GPS time predictor: four interleaved sequences, multiples of the last difference, full resets.
// Version 2 and version 3 differ in their symbol numbering only.
constexpr int32_t kGpsMultiMax = 500;  // largest multiple of the last difference with its own symbol
constexpr int32_t kGpsMultiMin = -10;  // most negative multiple with its own symbol

template <class Coder>
struct GpsTimeModels {
  explicit GpsTimeModels(bool layered)
      : layered(layered),
        multi(uint32_t(kGpsMultiMax - kGpsMultiMin + (layered ? 5 : 6)), kDecoding<Coder>),
        zeroDiff(layered ? 5 : 6, kDecoding<Coder>),
        ic(32, 9) {}
  // Models are made fresh with every chunk's readers and writers (a fresh model equals a reset one), so
  // starting a chunk only sets the sequences.
  void start(uint64_t firstTimeBits) {
    last = next = 0;
    for (int i = 0; i < 4; ++i) {
      time[i] = 0;
      diff[i] = 0;
      extremes[i] = 0;
    }
    time[0] = firstTimeBits;
  }

  bool layered;
  SymbolModel multi, zeroDiff;
  IntCodec<Coder> ic;
  uint64_t time[4] = {0, 0, 0, 0};
  int32_t diff[4] = {0, 0, 0, 0};
  int32_t extremes[4] = {0, 0, 0, 0};
  unsigned last = 0;  // the sequence the last time belongs to
  unsigned next = 0;  // the slot the next full reset fills
};
// v2 also codes whether the time changed at all; v3 knows that from the point layer, and its writer is
// given only times that changed.
uint64_t decodeGpsTime(ArithDecoder& dec, GpsTimeModels<ArithDecoder>& m);
void encodeGpsTime(ArithEncoder& enc, GpsTimeModels<ArithEncoder>& m, uint64_t timeBits);

// BYTE v2 and BYTE14 v3 (extra bytes): each byte is coded as its difference from the last one, a model per
// byte. BYTE14 keeps one of these per scanner channel.
template <class Coder>
struct ByteModels {
  explicit ByteModels(size_t n) : models(n, SymbolModel(256, kDecoding<Coder>)), last(n) {}
  static std::unique_ptr<ByteModels> first(const uint8_t* raw, size_t n) {
    auto c = std::make_unique<ByteModels>(n);
    std::memcpy(c->last.data(), raw, n);
    return c;
  }
  static std::unique_ptr<ByteModels> following(const ByteModels& from) {
    auto c = std::make_unique<ByteModels>(from.last.size());
    c->last = from.last;
    return c;
  }

  std::vector<SymbolModel> models;
  std::vector<uint8_t> last;
};

// POINT10 v2, one stream: a changed-fields symbol, byte models keyed by the last return byte,
// classification and user data, and the coordinates predicted per return context (medians for x and y,
// the last height of the same return level for z).
template <class Coder>
struct Point10Models {
  static constexpr bool kDec = kDecoding<Coder>;
  void start(const uint8_t* raw) {
    std::memcpy(last, raw, 20);
    // The reference coder predicts the first intensity change from 0, not from the raw point.
    last[12] = last[13] = 0;
    for (int i = 0; i < 16; ++i) {
      medX[i].reset();
      medY[i].reset();
      lastIntensity[i] = 0;
      lastHeight[i / 2] = 0;
    }
  }

  uint8_t last[20];
  SymbolModel changed{64, kDec};
  IntCodec<Coder> intensity{16, 4};
  SymbolModel scanAngle[2] = {{256, kDec}, {256, kDec}};
  IntCodec<Coder> pointSource{16, 1};
  LazyModels<Coder> bitByte{256, 256}, classification{256, 256}, userData{256, 256};
  IntCodec<Coder> dx{32, 2}, dy{32, 22}, z{32, 20};
  Median5 medX[16], medY[16];
  uint16_t lastIntensity[16];
  int32_t lastHeight[8];
};

// One POINT14 record, unpacked: the v3 predictors work on its fields.
struct Point14 {
  int32_t x = 0, y = 0, z = 0;
  uint16_t intensity = 0;
  uint8_t returnNumber = 0, returns = 0;
  uint8_t classFlags = 0, channel = 0, scanDirection = 0, edge = 0;
  uint8_t classification = 0, userData = 0;
  int16_t scanAngle = 0;
  uint16_t pointSource = 0;
  uint64_t gpsBits = 0;
  bool gpsChanged = false;  // whether this point's time differed from its predecessor's

  void parse(const uint8_t* p) {
    x = int32_t(loadU32(p));
    y = int32_t(loadU32(p + 4));
    z = int32_t(loadU32(p + 8));
    intensity = loadU16(p + 12);
    returnNumber = p[14] & 15;
    returns = p[14] >> 4;
    classFlags = p[15] & 15;
    channel = (p[15] >> 4) & 3;
    scanDirection = (p[15] >> 6) & 1;
    edge = p[15] >> 7;
    classification = p[16];
    userData = p[17];
    scanAngle = int16_t(loadU16(p + 18));
    pointSource = loadU16(p + 20);
    gpsBits = loadU64(p + 22);
  }
  void store(uint8_t* p) const {
    storeU32(p, uint32_t(x));
    storeU32(p + 4, uint32_t(y));
    storeU32(p + 8, uint32_t(z));
    storeU16(p + 12, intensity);
    p[14] = uint8_t(returnNumber | (returns << 4));
    p[15] = uint8_t(classFlags | (channel << 4) | (scanDirection << 6) | (edge << 7));
    p[16] = classification;
    p[17] = userData;
    storeU16(p + 18, uint16_t(scanAngle));
    storeU16(p + 20, pointSource);
    storeU64(p + 22, gpsBits);
  }
};

// The layers of a POINT14 v3 chunk, in their order in the chunk.
enum Point14Layer { kXY, kZ, kClass, kFlags, kIntensity, kAngle, kUser, kSource, kGps, kLayers14 };

// POINT14 v3: the models and last values of one scanner channel. A channel entered for the first time in
// a chunk starts from the last point of the channel it was switched from.
template <class Coder>
struct Point14Models {
  static constexpr bool kDec = kDecoding<Coder>;
  explicit Point14Models(const Point14& from) : last(from) {
    for (auto& v : lastZ) v = from.z;
    for (auto& v : lastIntensity) v = from.intensity;
    gps.start(from.gpsBits);
    last.gpsChanged = false;
  }

  Point14 last;
  std::vector<SymbolModel> changed = std::vector<SymbolModel>(8, SymbolModel(128, kDec));
  SymbolModel channelDelta{3, kDec};
  LazyModels<Coder> returnsModels{16, 16}, returnNumber{16, 16};
  SymbolModel returnNumberSameTime{13, kDec};
  IntCodec<Coder> dx{32, 2}, dy{32, 22}, z{32, 20};
  LazyModels<Coder> classification{64, 256}, flags{64, 64}, user{64, 256};
  IntCodec<Coder> intensity{16, 4}, scanAngle{16, 2}, pointSource{16, 1};
  GpsTimeModels<Coder> gps{true};
  Median5 medX[12], medY[12];
  int32_t lastZ[8];
  uint16_t lastIntensity[8];
};

// RGB14 and RGBNIR14 v3: one scanner channel's models (the RGB layer, the NIR layer) and last colour.
template <class Coder>
struct RgbNirModels {
  static constexpr bool kDec = kDecoding<Coder>;
  // From the chunk's raw record: three colours, or four with NIR.
  static std::unique_ptr<RgbNirModels> first(const uint8_t* raw, bool nir) {
    auto c = std::make_unique<RgbNirModels>();
    for (size_t i = 0; i < (nir ? 4u : 3u); ++i) c->last[i] = loadU16(raw + 2 * i);
    return c;
  }
  static std::unique_ptr<RgbNirModels> following(const RgbNirModels& from) {
    auto c = std::make_unique<RgbNirModels>();
    std::memcpy(c->last, from.last, sizeof c->last);
    return c;
  }

  RgbModels<Coder> rgb;
  SymbolModel nirUsed{4, kDec};
  SymbolModel nirDiff[2] = {{256, kDec}, {256, kDec}};
  uint16_t last[4] = {0, 0, 0, 0};
};

}  // namespace cc::laz
