#include "io_laz/arith_encoder.h"

#include <cstddef>

namespace cc::laz {

void ArithEncoder::encodeBit(BitModel& m, uint32_t bit) {
  const uint32_t x = m.zeroProb * (length_ >> kBitLengthShift);
  if (bit == 0) {
    length_ = x;
    ++m.zeroCount;
  } else {
    const uint32_t before = base_;
    base_ += x;
    length_ -= x;
    if (before > base_) carry();
  }
  if (length_ < kMinLength) renormalise();
  if (--m.untilUpdate == 0) m.update();
}

void ArithEncoder::encodeSymbol(SymbolModel& m, uint32_t sym) {
  const uint32_t before = base_;
  const uint32_t unit = length_ >> kSymLengthShift;
  const uint32_t x = m.dist_[sym] * unit;
  base_ += x;
  // The top symbol takes the whole remaining interval, as the decoder assumes.
  length_ = (sym == m.last_) ? length_ - x : m.dist_[sym + 1] * unit - x;
  if (before > base_) carry();
  if (length_ < kMinLength) renormalise();
  ++m.count_[sym];
  if (--m.untilUpdate_ == 0) m.update();
}

void ArithEncoder::writeBits(uint32_t bits, uint32_t value) {
  if (bits > 19) {
    writeShort(value & 0xFFFF);
    value >>= 16;
    bits -= 16;
  }
  const uint32_t before = base_;
  length_ >>= bits;
  base_ += value * length_;
  if (before > base_) carry();
  if (length_ < kMinLength) renormalise();
}

void ArithEncoder::writeShort(uint32_t value) {
  const uint32_t before = base_;
  length_ >>= 16;
  base_ += value * length_;
  if (before > base_) carry();
  if (length_ < kMinLength) renormalise();
}

void ArithEncoder::finish() {
  const uint32_t before = base_;
  bool oneMore = true;
  if (length_ > 2 * kMinLength) {
    base_ += kMinLength;
    length_ = kMinLength >> 1;
  } else {
    base_ += kMinLength >> 1;
    length_ = kMinLength >> 9;
    oneMore = false;
  }
  if (before > base_) carry();
  renormalise();
  // The decoder keeps four bytes in flight; pad so its last reads stay inside this stream.
  out_.push_back(0);
  out_.push_back(0);
  if (oneMore) out_.push_back(0);
}

void ArithEncoder::carry() {
  size_t i = out_.size();
  while (i > 0 && out_[i - 1] == 0xFF) out_[--i] = 0;
  if (i > 0) ++out_[i - 1];
}

void ArithEncoder::renormalise() {
  do {
    out_.push_back(uint8_t(base_ >> 24));
    base_ <<= 8;
  } while ((length_ <<= 8) < kMinLength);
}

}  // namespace cc::laz
