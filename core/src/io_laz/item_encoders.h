// Per-item encoders mirroring item_codecs.h: point10 family (item version 2, one shared stream) and the
// layered point14 family (version 3). They make choices the decoders accept (LASzip's bitstream), not
// necessarily the choices LASzip itself makes, so files differ from LASzip's but read back in any reader.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "io_laz/arith_encoder.h"
#include "io_laz/int_codec.h"
#include "io_laz/laz_decoder.h"

namespace cc::laz {

class ItemWriter {
 public:
  virtual ~ItemWriter() = default;
  virtual size_t layerCount() const { return 0; }
  // Layered items: the finished bytes of each layer, appended in layer order after the chunk's points.
  virtual void finishLayers(std::vector<std::vector<uint8_t>>& layers) { (void)layers; }
  virtual void start(const uint8_t* raw, unsigned& context) = 0;
  virtual void next(const uint8_t* rec, unsigned& context) = 0;
};

std::unique_ptr<ItemWriter> makeItemWriter(const LazItem& item, ArithEncoder& shared);

struct RgbEncModels {
  SymbolModel used{128, false};
  SymbolModel diff[6] = {{256, false}, {256, false}, {256, false}, {256, false}, {256, false}, {256, false}};
};
void encodeRgb(ArithEncoder& enc, RgbEncModels& m, const uint16_t last[3], const uint16_t rgb[3]);

class GpsTimeEncoder {
 public:
  explicit GpsTimeEncoder(bool layered);
  void start(uint64_t firstTimeBits);
  // v2 also codes "unchanged"; v3 is only called for times that changed.
  void next(ArithEncoder& enc, uint64_t timeBits);

 private:
  bool layered_;
  SymbolModel multi_, zeroDiff_;
  IntEncoder ic_;
  uint64_t time_[4] = {0, 0, 0, 0};
  int32_t diff_[4] = {0, 0, 0, 0};
  int32_t extremes_[4] = {0, 0, 0, 0};
  unsigned last_ = 0, next_ = 0;
};

}  // namespace cc::laz
