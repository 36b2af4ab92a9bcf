// Adaptive probability models of the LASzip arithmetic coder (the bitstream laid out by LASzip's
// arithmeticmodel.cpp): a binary model and a multi-symbol model whose counts are rescaled on a growing
// update cycle. Encoder and decoder must update them identically, so both sides share these types.
#pragma once
#include <cstdint>
#include <vector>

namespace cc::laz {

constexpr uint32_t kBitLengthShift = 13;     // binary probabilities are 13-bit fractions
constexpr uint32_t kBitMaxCount = 1u << kBitLengthShift;
constexpr uint32_t kSymLengthShift = 15;     // symbol distributions are 15-bit fractions
constexpr uint32_t kSymMaxCount = 1u << kSymLengthShift;
constexpr uint32_t kMinLength = 0x01000000u;  // interval length that triggers renormalisation
constexpr uint32_t kMaxLength = 0xFFFFFFFFu;

struct BitModel {
  uint32_t zeroProb = 1u << (kBitLengthShift - 1);
  uint32_t zeroCount = 1, total = 2, cycle = 4, untilUpdate = 4;

  void reset() { *this = BitModel{}; }
  void update() {
    total += cycle;
    if (total > kBitMaxCount) {
      total = (total + 1) >> 1;
      zeroCount = (zeroCount + 1) >> 1;
      if (zeroCount == total) ++total;
    }
    zeroProb = (zeroCount * (0x80000000u / total)) >> (31 - kBitLengthShift);
    cycle = (5 * cycle) >> 2;
    if (cycle > 64) cycle = 64;
    untilUpdate = cycle;
  }
};

// A model over `symbols` values. The decoder side keeps a coarse lookup table (for more than 16 symbols)
// so that finding a symbol is a table hit plus a short bisection; the encoder does not need it.
class SymbolModel {
 public:
  SymbolModel() = default;
  SymbolModel(uint32_t symbols, bool forDecoding) { create(symbols, forDecoding); }
  void create(uint32_t symbols, bool forDecoding);
  void reset();  // back to the uniform initial state
  bool created() const { return symbols_ != 0; }
  void update();

  uint32_t symbols_ = 0, last_ = 0;
  uint32_t totalCount_ = 0, cycle_ = 0, untilUpdate_ = 0;
  uint32_t tableShift_ = 0, tableSize_ = 0;
  std::vector<uint32_t> dist_, count_, table_;
};

}  // namespace cc::laz
