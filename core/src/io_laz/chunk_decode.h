// Decoding of one LAZ chunk held in memory (the parallel path), and the sequential path for streams whose
// chunks are not listed in a chunk table. Private to io_laz.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io_laz/laz_decoder.h"

namespace cc::laz {

// Decode a whole chunk (data, size bytes) of `points` records into out; throw CorruptStream.
void decodePointwiseChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                          std::vector<uint8_t>& out);
void decodeLayeredChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                        std::vector<uint8_t>& out);

// Compressor 1 (one stream from the point-data offset) or fixed-size chunks without a chunk table: each chunk
// ends where decoding its points stops (compressor 2) or where its layer sizes say (compressor 3).
void decodeSequentially(const LazSource& src, const LazInfo& info, const LazPointLayout& layout,
                        const LazRecordSink& sink, Progress& progress);

}  // namespace cc::laz
