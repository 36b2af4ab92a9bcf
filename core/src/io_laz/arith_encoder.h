// The encoding half of the LASzip arithmetic coder: appends bytes to a growing buffer, propagating carries
// back into bytes already written. finish() flushes so that a decoder reading four bytes ahead stays
// inside the stream.
#pragma once
#include <cstdint>
#include <vector>

#include "io_laz/arith_models.h"

namespace cc::laz {

class ArithEncoder {
 public:
  explicit ArithEncoder(std::vector<uint8_t>& out) : out_(out) {}

  void encodeBit(BitModel& m, uint32_t bit);
  void encodeSymbol(SymbolModel& m, uint32_t sym);
  void writeBits(uint32_t bits, uint32_t value);
  void writeShort(uint32_t value);
  void writeInt(uint32_t value) {
    writeShort(value & 0xFFFF);
    writeShort(value >> 16);
  }
  void writeInt64(uint64_t value) {
    writeInt(uint32_t(value));
    writeInt(uint32_t(value >> 32));
  }
  void finish();

 private:
  void carry();
  void renormalise();
  std::vector<uint8_t>& out_;
  uint32_t base_ = 0, length_ = kMaxLength;
};

}  // namespace cc::laz
