#include "io_laz/int_codec.h"

#include "io_laz/arith_encoder.h"

namespace cc::laz {

IntCodecShape::IntCodecShape(uint32_t bits, uint32_t high) : bitsHigh(high) {
  if (bits > 0 && bits < 32) {
    corrBits = bits;
    corrRange = 1u << bits;
    corrMin = -int32_t(corrRange / 2);
    corrMax = int32_t(int64_t(corrMin) + corrRange - 1);
  } else {
    corrBits = 32;
    corrRange = 0;
    corrMin = INT32_MIN;
    corrMax = INT32_MAX;
  }
}

IntCodecModels::IntCodecModels(uint32_t bits, uint32_t contexts, uint32_t bitsHigh, bool decoding)
    : shape_(bits, bitsHigh) {
  kModels_.reserve(contexts);
  for (uint32_t i = 0; i < contexts; ++i) kModels_.emplace_back(shape_.corrBits + 1, decoding);
  correctors_.resize(shape_.corrBits + 1);
  for (uint32_t k = 1; k <= shape_.corrBits; ++k)
    correctors_[k].create(k <= shape_.bitsHigh ? (1u << k) : (1u << shape_.bitsHigh), decoding);
}

int32_t IntDecoder::decode(ArithDecoder& dec, int32_t pred, uint32_t context) {
  // Differences wrap around the value domain, so the sum is taken modulo 2^corrBits.
  int64_t real = int64_t(pred) + readCorrector(dec, kModels_[context]);
  if (shape_.corrRange) {
    if (real < 0) real += shape_.corrRange;
    else if (real >= int64_t(shape_.corrRange)) real -= shape_.corrRange;
    return int32_t(real);
  }
  return int32_t(uint32_t(uint64_t(real)));
}

int32_t IntDecoder::readCorrector(ArithDecoder& dec, SymbolModel& kModel) {
  k_ = dec.decodeSymbol(kModel);
  if (k_ == 0) return int32_t(dec.decodeBit(zeroCorrector_));
  if (k_ >= 32) return shape_.corrMin;
  int64_t c;
  if (k_ <= shape_.bitsHigh) {
    c = dec.decodeSymbol(correctors_[k_]);
  } else {
    const uint32_t lowBits = k_ - shape_.bitsHigh;
    c = dec.decodeSymbol(correctors_[k_]);
    c = (c << lowBits) | dec.readBits(lowBits);
  }
  // c in [0, 2^k) maps to the two intervals [-(2^k - 1), -2^(k-1)] and [2^(k-1) + 1, 2^k].
  if (c >= (int64_t(1) << (k_ - 1))) c += 1;
  else c -= (int64_t(1) << k_) - 1;
  return int32_t(c);
}

void IntEncoder::encode(ArithEncoder& enc, int32_t pred, int32_t real, uint32_t context) {
  int64_t corr = int64_t(real) - pred;
  if (shape_.corrRange) {
    if (corr < shape_.corrMin) corr += shape_.corrRange;
    else if (corr > shape_.corrMax) corr -= shape_.corrRange;
  } else {
    corr = int32_t(uint32_t(uint64_t(corr)));
  }
  writeCorrector(enc, int32_t(corr), kModels_[context]);
}

void IntEncoder::writeCorrector(ArithEncoder& enc, int32_t c, SymbolModel& kModel) {
  uint64_t mag = c <= 0 ? uint64_t(-int64_t(c)) : uint64_t(c) - 1;
  k_ = 0;
  while (mag) {
    mag >>= 1;
    ++k_;
  }
  enc.encodeSymbol(kModel, k_);
  if (k_ == 0) {
    enc.encodeBit(zeroCorrector_, uint32_t(c));
    return;
  }
  if (k_ >= 32) return;  // only corrMin needs all 32 bits; k alone says so
  int64_t v = c < 0 ? int64_t(c) + ((int64_t(1) << k_) - 1) : int64_t(c) - 1;
  if (k_ <= shape_.bitsHigh) {
    enc.encodeSymbol(correctors_[k_], uint32_t(v));
  } else {
    const uint32_t lowBits = k_ - shape_.bitsHigh;
    enc.encodeSymbol(correctors_[k_], uint32_t(v >> lowBits));
    enc.writeBits(lowBits, uint32_t(v & ((int64_t(1) << lowBits) - 1)));
  }
}

}  // namespace cc::laz
