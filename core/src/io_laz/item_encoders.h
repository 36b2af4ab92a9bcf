// Per-item encoders mirroring item_codecs.h: point10 family (item version 2, one shared stream) and the
// layered point14 family (version 3), over the same model tables (item_models.h). They make choices the
// decoders accept (LASzip's bitstream), not necessarily the choices LASzip itself makes, so files differ
// from LASzip's but read back in any reader.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "io_laz/arith_encoder.h"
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

}  // namespace cc::laz
