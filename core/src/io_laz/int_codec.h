// The LASzip integer compressor: a value is coded as its difference from a prediction, split into k (the
// number of significant bits, coded with a per-context symbol model) and the k-bit corrector (coded with a
// model per k for the high bits, raw bits below). Decoder and encoder halves share the shape and the models.
#pragma once
#include <cstdint>
#include <vector>

#include "io_laz/arith_decoder.h"
#include "io_laz/arith_models.h"

namespace cc::laz {

class ArithEncoder;

struct IntCodecShape {
  uint32_t corrBits = 0;   // bits of the difference domain (32 for full-range integers)
  uint32_t corrRange = 0;  // 2^corrBits, 0 meaning the full 32-bit domain
  int32_t corrMin = 0, corrMax = 0;
  uint32_t bitsHigh = 8;   // k above this codes the low k - bitsHigh bits raw
  IntCodecShape(uint32_t bits, uint32_t bitsHigh);
};

// What both halves hold and update alike: the shape and the models for k and for the corrector.
class IntCodecModels {
 public:
  uint32_t lastK() const { return k_; }

 protected:
  IntCodecModels(uint32_t bits, uint32_t contexts, uint32_t bitsHigh, bool decoding);
  IntCodecShape shape_;
  uint32_t k_ = 0;
  std::vector<SymbolModel> kModels_;     // per context
  BitModel zeroCorrector_;               // k == 0: the difference is 0 or 1
  std::vector<SymbolModel> correctors_;  // index k (1..corrBits)
};

class IntDecoder : public IntCodecModels {
 public:
  IntDecoder(uint32_t bits = 16, uint32_t contexts = 1, uint32_t bitsHigh = 8)
      : IntCodecModels(bits, contexts, bitsHigh, true) {}
  int32_t decode(ArithDecoder& dec, int32_t pred, uint32_t context = 0);

 private:
  int32_t readCorrector(ArithDecoder& dec, SymbolModel& kModel);
};

class IntEncoder : public IntCodecModels {
 public:
  IntEncoder(uint32_t bits = 16, uint32_t contexts = 1, uint32_t bitsHigh = 8)
      : IntCodecModels(bits, contexts, bitsHigh, false) {}
  void encode(ArithEncoder& enc, int32_t pred, int32_t real, uint32_t context = 0);

 private:
  void writeCorrector(ArithEncoder& enc, int32_t c, SymbolModel& kModel);
};

}  // namespace cc::laz
