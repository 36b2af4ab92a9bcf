#include "io_laz/arith_models.h"

namespace cc::laz {

void SymbolModel::create(uint32_t symbols, bool forDecoding) {
  symbols_ = symbols;
  last_ = symbols - 1;
  dist_.assign(symbols, 0);
  count_.assign(symbols, 1);
  if (forDecoding && symbols > 16) {
    uint32_t bits = 3;
    while (symbols > (1u << (bits + 2))) ++bits;
    tableSize_ = 1u << bits;
    tableShift_ = kSymLengthShift - bits;
    table_.assign(tableSize_ + 2, 0);
  } else {
    tableSize_ = tableShift_ = 0;
    table_.clear();
  }
  reset();
}

void SymbolModel::reset() {
  totalCount_ = 0;
  cycle_ = symbols_;
  for (auto& c : count_) c = 1;
  update();
  untilUpdate_ = cycle_ = (symbols_ + 6) >> 1;
}

void SymbolModel::update() {
  totalCount_ += cycle_;
  if (totalCount_ > kSymMaxCount) {
    totalCount_ = 0;
    for (auto& c : count_) {
      c = (c + 1) >> 1;
      totalCount_ += c;
    }
  }
  const uint32_t scale = 0x80000000u / totalCount_;
  uint32_t sum = 0;
  if (tableSize_ == 0) {
    for (uint32_t k = 0; k < symbols_; ++k) {
      dist_[k] = (scale * sum) >> (31 - kSymLengthShift);
      sum += count_[k];
    }
  } else {
    uint32_t s = 0;
    for (uint32_t k = 0; k < symbols_; ++k) {
      dist_[k] = (scale * sum) >> (31 - kSymLengthShift);
      sum += count_[k];
      const uint32_t w = dist_[k] >> tableShift_;
      while (s < w) table_[++s] = k - 1;
    }
    table_[0] = 0;
    while (s <= tableSize_) table_[++s] = symbols_ - 1;
  }
  cycle_ = (5 * cycle_) >> 2;
  const uint32_t maxCycle = (symbols_ + 6) << 3;
  if (cycle_ > maxCycle) cycle_ = maxCycle;
  untilUpdate_ = cycle_;
}

}  // namespace cc::laz
