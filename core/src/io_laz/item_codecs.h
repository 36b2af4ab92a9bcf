// Per-item decoders of LASzip chunks: the point10 family (compressors 1 and 2, item versions 1 and 2: POINT10,
// GPSTIME11, RGB12, BYTE) sharing one arithmetic stream, and the layered point14 family (compressor 3, version 3:
// POINT14, RGB14, RGBNIR14, BYTE14) where each attribute layer has its own stream. Predictions and
// contexts follow the LASzip bitstream (lasreaditemcompressed_v2/_v3, specification.rst); the model tables
// they share with the writers are in item_models.h.
#pragma once
#include <cstdint>
#include <memory>

#include "io_laz/arith_decoder.h"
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

}  // namespace cc::laz
