// LAZ writing: the LASzip VLR for a LAS point format and the compressed point-data section (chunk table
// pointer, chunks, chunk table) for records laid out as in an uncompressed LAS file. Point formats 0-5 use
// compressor 2 (point10 items, version 2; wave packets version 1), 6-10 compressor 3 (layered, version 3).
#pragma once
#include <cstdint>
#include <vector>

#include "io_laz/laz_decoder.h"

namespace cc {

struct LazWriteOptions {
  uint32_t chunkSize = 50000;  // points per chunk (LASzip's default)
  unsigned threads = 0;        // chunks compressed at once (0: maxThreads()); the bytes never depend on it
};

// Items for a LAS point format with recordLength bytes per point (extra bytes beyond the format become a
// BYTE / BYTE14 item). Throws cc::Error (Usage) for an unknown format or a too-short record.
LazInfo lazInfoForPointFormat(uint8_t pointFormat, uint16_t recordLength, const LazWriteOptions& opt = {});

// The VLR payload (34 + 6 * items bytes) for user "laszip encoded", record 22204.
std::vector<uint8_t> lazVlrPayload(const LazInfo& info);

// Compresses count records (any count) into chunks of info.chunkSize points, threads at a time, in order.
std::vector<std::vector<uint8_t>> encodeLazChunks(const uint8_t* records, uint64_t count, const LazInfo& info,
                                                  const LazWriteOptions& opt = {});
// The chunk table for chunks of these byte sizes (fixed chunk size): header plus coded entries.
std::vector<uint8_t> lazChunkTable(const std::vector<uint64_t>& chunkBytes);

// Compresses count records; the result is the whole point-data section, to be written at pointDataOffset
// (the chunk table's position inside it is stored as an absolute file offset).
std::vector<uint8_t> encodeLazPoints(const uint8_t* records, uint64_t count, const LazInfo& info,
                                     uint64_t pointDataOffset, const LazWriteOptions& opt = {});

}  // namespace cc
