// Wave packet items (point formats 4, 5, 9, 10): WAVEPACKET13 version 1 in the point10 stream and the layered
// WAVEPACKET14 version 3 (one layer, a context per scanner channel). The 29 bytes are the descriptor index,
// the u64 offset of the waveform data (same as the last, the last plus its packet size, a 32-bit difference
// or raw), the u32 packet size and the return-point and x/y/z parameters as 32-bit integers, each predicted
// from the last packet. Learnt from LASzip's lasreaditemcompressed_v1.cpp and _v3.cpp.
#include <cstring>

#include "io_laz/byte_order.h"
#include "io_laz/item_codecs.h"
#include "io_laz/item_encoders.h"
#include "io_laz/item_models.h"

namespace cc::laz {

namespace {

template <class Coder>
struct WaveModels {
  static constexpr bool kDec = kDecoding<Coder>;
  SymbolModel index{256, kDec};
  SymbolModel offsetKind[4] = {{4, kDec}, {4, kDec}, {4, kDec}, {4, kDec}};
  IntCodec<Coder> offsetDiff{32, 1}, size{32, 1}, returnPoint{32, 1}, xyz{32, 3};
  uint32_t lastKind = 0;  // also selects the model for the next kind
  int32_t lastDiff = 0;
};

void decodeWave(ArithDecoder& dec, WaveModels<ArithDecoder>& m, const uint8_t* last, uint8_t* out) {
  out[0] = uint8_t(dec.decodeSymbol(m.index));
  m.lastKind = dec.decodeSymbol(m.offsetKind[m.lastKind]);
  const uint64_t lastOffset = loadU64(last + 1);
  const uint32_t lastSize = loadU32(last + 9);
  uint64_t offset;
  switch (m.lastKind) {
    case 0: offset = lastOffset; break;
    case 1: offset = lastOffset + lastSize; break;
    case 2:
      m.lastDiff = m.offsetDiff.decode(dec, m.lastDiff);
      offset = lastOffset + uint64_t(int64_t(m.lastDiff));
      break;
    default: offset = dec.readInt64(); break;
  }
  storeU64(out + 1, offset);
  storeU32(out + 9, uint32_t(m.size.decode(dec, int32_t(lastSize))));
  storeU32(out + 13, uint32_t(m.returnPoint.decode(dec, int32_t(loadU32(last + 13)))));
  for (uint32_t k = 0; k < 3; ++k)
    storeU32(out + 17 + 4 * k, uint32_t(m.xyz.decode(dec, int32_t(loadU32(last + 17 + 4 * k)), k)));
}

void encodeWave(ArithEncoder& enc, WaveModels<ArithEncoder>& m, const uint8_t* last, const uint8_t* rec) {
  enc.encodeSymbol(m.index, rec[0]);
  const uint64_t offset = loadU64(rec + 1), lastOffset = loadU64(last + 1);
  const uint32_t lastSize = loadU32(last + 9);
  const int64_t d64 = int64_t(offset - lastOffset);
  const int32_t d = int32_t(d64);
  const uint32_t kind = d64 != int64_t(d) ? 3 : d == 0 ? 0 : d == int32_t(lastSize) ? 1 : 2;
  enc.encodeSymbol(m.offsetKind[m.lastKind], kind);
  m.lastKind = kind;
  if (kind == 2) {
    m.offsetDiff.encode(enc, m.lastDiff, d);
    m.lastDiff = d;
  } else if (kind == 3) {
    enc.writeInt64(offset);
  }
  m.size.encode(enc, int32_t(lastSize), int32_t(loadU32(rec + 9)));
  m.returnPoint.encode(enc, int32_t(loadU32(last + 13)), int32_t(loadU32(rec + 13)));
  for (uint32_t k = 0; k < 3; ++k)
    m.xyz.encode(enc, int32_t(loadU32(last + 17 + 4 * k)), int32_t(loadU32(rec + 17 + 4 * k)), k);
}

constexpr size_t kWave = 29;

class Wave13Reader : public ItemReader {
 public:
  explicit Wave13Reader(ArithDecoder& dec) : dec_(dec) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_, raw, kWave); }
  void next(uint8_t* out, unsigned&) override {
    decodeWave(dec_, m_, last_, out);
    std::memcpy(last_, out, kWave);
  }

 private:
  ArithDecoder& dec_;
  WaveModels<ArithDecoder> m_;
  uint8_t last_[kWave];
};

class Wave13Writer : public ItemWriter {
 public:
  explicit Wave13Writer(ArithEncoder& enc) : enc_(enc) {}
  void start(const uint8_t* raw, unsigned&) override { std::memcpy(last_, raw, kWave); }
  void next(const uint8_t* rec, unsigned&) override {
    encodeWave(enc_, m_, last_, rec);
    std::memcpy(last_, rec, kWave);
  }

 private:
  ArithEncoder& enc_;
  WaveModels<ArithEncoder> m_;
  uint8_t last_[kWave];
};

template <class Coder>
struct WaveContext {
  static std::unique_ptr<WaveContext> first(const uint8_t* raw) {
    auto c = std::make_unique<WaveContext>();
    std::memcpy(c->last, raw, kWave);
    return c;
  }
  static std::unique_ptr<WaveContext> following(const WaveContext& from) { return first(from.last); }

  WaveModels<Coder> m;
  uint8_t last[kWave];
};

class Wave14Reader : public ItemReader {
 public:
  size_t layerCount() const override { return 1; }
  void attachLayers(const LayerSpan* layers) override {
    present_ = layers[0].begin != layers[0].end;
    dec_.start(layers[0].begin, layers[0].end);
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw)); }
  void next(uint8_t* out, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    // An empty layer means no packet changed in this chunk.
    if (present_) {
      decodeWave(dec_, c.m, owner->last, out);
      std::memcpy(owner->last, out, kWave);
    } else {
      std::memcpy(out, owner->last, kWave);
    }
  }

 private:
  using Ctx = WaveContext<ArithDecoder>;
  ChannelSwitch<Ctx> sw_;
  ArithDecoder dec_;
  bool present_ = false;
};

class Wave14Writer : public ItemWriter {
 public:
  size_t layerCount() const override { return 1; }
  void finishLayers(std::vector<std::vector<uint8_t>>& layers) override {
    enc_.finish();
    layers.push_back(std::move(out_));
  }
  void start(const uint8_t* raw, unsigned& context) override { sw_.start(context & 3, Ctx::first(raw)); }
  void next(const uint8_t* rec, unsigned& context) override {
    Ctx* owner = nullptr;
    Ctx& c = sw_.enter(context & 3, owner);
    encodeWave(enc_, c.m, owner->last, rec);
    std::memcpy(owner->last, rec, kWave);
  }

 private:
  using Ctx = WaveContext<ArithEncoder>;
  ChannelSwitch<Ctx> sw_;
  std::vector<uint8_t> out_;
  ArithEncoder enc_{out_};
};

}  // namespace

std::unique_ptr<ItemReader> makeWavepacketReader(const LazItem& item, ArithDecoder& shared) {
  if (item.type == LazItemType::Wavepacket13) return std::make_unique<Wave13Reader>(shared);
  return std::make_unique<Wave14Reader>();
}

std::unique_ptr<ItemWriter> makeWavepacketWriter(const LazItem& item, ArithEncoder& shared) {
  if (item.type == LazItemType::Wavepacket13) return std::make_unique<Wave13Writer>(shared);
  return std::make_unique<Wave14Writer>();
}

}  // namespace cc::laz
