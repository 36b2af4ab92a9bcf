// The LASzip adaptive arithmetic decoder over one byte span (a chunk or one layer of a chunk), plus raw
// bit reads. Reading past the span yields zero bytes for a few bytes (as a flushed encoder allows) and then
// throws CorruptStream, so a truncated or garbage stream ends in an error rather than a loop.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "io_laz/arith_models.h"

namespace cc::laz {

struct CorruptStream : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArithDecoder {
 public:
  ArithDecoder() = default;
  // An empty span gives a decoder that must never be asked for symbols (an unchanged layer).
  void start(const uint8_t* begin, const uint8_t* end) {
    p_ = begin;
    end_ = end;
    overrun_ = 0;
    length_ = kMaxLength;
    value_ = 0;
    if (begin == end) return;
    for (int i = 0; i < 4; ++i) value_ = (value_ << 8) | nextByte();
    // No encoder can produce this start value; accepting it would break the value < length invariant that
    // keeps every table lookup in range.
    if (value_ == 0xFFFFFFFFu) throw CorruptStream("invalid arithmetic-coded stream start");
  }

  uint32_t decodeBit(BitModel& m) {
    const uint32_t x = m.zeroProb * (length_ >> kBitLengthShift);
    uint32_t bit;
    if (value_ < x) {
      length_ = x;
      ++m.zeroCount;
      bit = 0;
    } else {
      value_ -= x;
      length_ -= x;
      bit = 1;
    }
    if (length_ < kMinLength) renormalise();
    if (--m.untilUpdate == 0) m.update();
    return bit;
  }

  uint32_t decodeSymbol(SymbolModel& m) {
    uint32_t sym, x, y = length_;
    if (!m.table_.empty()) {
      length_ >>= kSymLengthShift;
      const uint32_t dv = value_ / length_;
      const uint32_t t = dv >> m.tableShift_;
      sym = m.table_[t];
      uint32_t n = m.table_[t + 1] + 1;
      while (n > sym + 1) {
        const uint32_t k = (sym + n) >> 1;
        if (m.dist_[k] > dv) n = k; else sym = k;
      }
      x = m.dist_[sym] * length_;
      if (sym != m.last_) y = m.dist_[sym + 1] * length_;
    } else {
      x = sym = 0;
      length_ >>= kSymLengthShift;
      uint32_t n = m.symbols_;
      uint32_t k = n >> 1;
      do {
        const uint32_t z = length_ * m.dist_[k];
        if (z > value_) {
          n = k;
          y = z;
        } else {
          sym = k;
          x = z;
        }
      } while ((k = (sym + n) >> 1) != sym);
    }
    value_ -= x;
    length_ = y - x;
    if (length_ < kMinLength) renormalise();
    ++m.count_[sym];
    if (--m.untilUpdate_ == 0) m.update();
    return sym;
  }

  // Raw (model-free) reads: up to 19 bits in one step, more in two.
  uint32_t readBits(uint32_t bits) {
    if (bits > 19) {
      const uint32_t low = readShort();
      return (readBits(bits - 16) << 16) | low;
    }
    length_ >>= bits;
    const uint32_t v = value_ / length_;
    value_ -= length_ * v;
    if (length_ < kMinLength) renormalise();
    return v;
  }
  uint32_t readShort() {
    length_ >>= 16;
    const uint32_t v = value_ / length_;
    value_ -= length_ * v;
    if (length_ < kMinLength) renormalise();
    return v;
  }
  uint32_t readInt() {
    const uint32_t low = readShort();
    return (readShort() << 16) | low;
  }
  // Bytes read past the span so far (zeros were used for them).
  uint32_t overrun() const { return overrun_; }
  // The next byte the decoder will read; after a chunk's last symbol this is where the next chunk begins
  // (the encoder's flush leaves exactly the bytes the decoder reads).
  const uint8_t* position() const { return p_; }
  // Continues over a new span whose first byte is the one position() pointed at (a refilled window).
  void rebase(const uint8_t* begin, const uint8_t* end) {
    p_ = begin;
    end_ = end;
  }

  uint64_t readInt64() {
    const uint64_t low = readInt();
    return (uint64_t(readInt()) << 32) | low;
  }

 private:
  uint32_t nextByte() {
    if (p_ < end_) return *p_++;
    if (++overrun_ > 4) throw CorruptStream("compressed data ends early (truncated or corrupt chunk)");
    return 0;
  }
  void renormalise() {
    do {
      value_ = (value_ << 8) | nextByte();
    } while ((length_ <<= 8) < kMinLength);
  }

  const uint8_t* p_ = nullptr;
  const uint8_t* end_ = nullptr;
  uint32_t overrun_ = 0;
  uint32_t value_ = 0, length_ = kMaxLength;
};

}  // namespace cc::laz
