// Decoding of one LAZ chunk held in memory (the parallel path), and the sequential path for streams whose
// chunks are not listed in a chunk table. Private to io_laz.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "io_laz/laz_decoder.h"

namespace cc::laz {

// A grow-only byte buffer whose new bytes are not cleared (they are all overwritten before use), reused from
// chunk to chunk so that decoding allocates and faults in memory once, not per chunk.
class ChunkBuffer {
 public:
  uint8_t* data() { return p_.get(); }
  const uint8_t* data() const { return p_.get(); }
  size_t size() const { return size_; }
  void grow(size_t n) {
    if (n <= size_) return;
    std::unique_ptr<uint8_t[]> q(new uint8_t[n]);
    if (size_) std::memcpy(q.get(), p_.get(), size_);
    p_ = std::move(q);
    size_ = n;
  }

 private:
  std::unique_ptr<uint8_t[]> p_;
  size_t size_ = 0;
};

// Decode a whole chunk (data, size bytes) of `points` records into out's first points * rl bytes; throw
// CorruptStream.
void decodePointwiseChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                          ChunkBuffer& out);
void decodeLayeredChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                        ChunkBuffer& out);

// Compressor 1 (one stream from the point-data offset) or fixed-size chunks without a chunk table: each chunk
// ends where decoding its points stops (compressor 2) or where its layer sizes say (compressor 3).
void decodeSequentially(const LazSource& src, const LazInfo& info, const LazPointLayout& layout,
                        const LazRecordSink& sink, Progress& progress);

}  // namespace cc::laz
