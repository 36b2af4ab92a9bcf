// Per-item decoders of LASzip chunks: the point10 family (compressors 1 and 2, item versions 1 and 2: POINT10,
// GPSTIME11, RGB12, BYTE) sharing one arithmetic stream, and the layered point14 family (compressor 3, version 3:
// POINT14, RGB14, RGBNIR14, BYTE14) where each attribute layer has its own stream. Predictions and
// contexts follow the LASzip bitstream (lasreaditemcompressed_v2/_v3, specification.rst).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "io_laz/arith_decoder.h"
#include "io_laz/int_codec.h"
#include "io_laz/laz_decoder.h"

namespace cc::laz {

struct LayerSpan {
  const uint8_t* begin = nullptr;
  const uint8_t* end = nullptr;
};

class ItemReader {
 public:
  virtual ~ItemReader() = default;
  // Layered items: number of layer byte counts in the chunk header, then the spans of those layers.
  virtual size_t layerCount() const { return 0; }
  virtual void attachLayers(const LayerSpan* layers) { (void)layers; }
  // The chunk's first record (stored raw); context is the scanner channel the point item chooses.
  virtual void start(const uint8_t* raw, unsigned& context) = 0;
  virtual void next(uint8_t* out, unsigned& context) = 0;
};

// Readers for compressor 2 decode from the chunk's single stream `shared`; layered readers ignore it.
std::unique_ptr<ItemReader> makeItemReader(const LazItem& item, ArithDecoder& shared);

// Models that exist for each possible previous byte value are made on first use, like the reference coder
// (an unused model costs nothing then, and a fresh model equals a reset one).
class LazySymbolModels {
 public:
  explicit LazySymbolModels(uint32_t symbols) : symbols_(symbols), models_(256) {}
  SymbolModel& at(uint32_t i) {
    SymbolModel& m = models_[i];
    if (!m.created()) m.create(symbols_, true);
    return m;
  }

 private:
  uint32_t symbols_;
  std::vector<SymbolModel> models_;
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

// Models for the RGB predictor shared by RGB12 v2 and the RGB layer of RGB14/RGBNIR14 v3.
struct RgbModels {
  SymbolModel used{128, true};
  SymbolModel diff[6] = {{256, true}, {256, true}, {256, true}, {256, true}, {256, true}, {256, true}};
  void reset() {
    used.reset();
    for (auto& d : diff) d.reset();
  }
};
void decodeRgb(ArithDecoder& dec, RgbModels& m, const uint16_t last[3], uint16_t out[3]);

// GPS time predictor: four interleaved sequences, multiples of the last difference, full resets.
// Version 2 and version 3 differ in their symbol numbering only.
class GpsTimeDecoder {
 public:
  explicit GpsTimeDecoder(bool layered);
  void start(uint64_t firstTimeBits);
  // Decodes the next time (v2 also decides here whether the time changed at all).
  uint64_t next(ArithDecoder& dec);

 private:
  bool layered_;
  SymbolModel multi_, zeroDiff_;
  IntDecoder ic_;
  uint64_t time_[4] = {0, 0, 0, 0};
  int32_t diff_[4] = {0, 0, 0, 0};
  int32_t extremes_[4] = {0, 0, 0, 0};
  unsigned last_ = 0, next_ = 0;
};

}  // namespace cc::laz
