// The chunk table: an i64 at the point-data offset gives its position (-1 or 0: look in the last 8 bytes of the
// file); there a u32 version (0) and u32 chunk count precede the arithmetic-coded per-chunk byte counts
// (and point counts when chunks are variable), each predicted from the previous chunk's value. An empty result
// means the chunks must be found by decoding them in turn (compressor 1, or an interrupted writer).
#include <algorithm>

#include "cropcloud/error.h"
#include "io_laz/arith_decoder.h"
#include "io_laz/byte_order.h"
#include "io_laz/int_codec.h"
#include "io_laz/laz_decoder.h"

namespace cc {

std::vector<LazChunk> readLazChunkTable(const LazSource& src, const LazInfo& info, const LazPointLayout& layout) {
  const std::string& file = src.name();
  const uint64_t size = src.size();
  const uint64_t chunksStart = layout.pointDataOffset + 8;
  if (layout.pointDataOffset > size || size - layout.pointDataOffset < 8)
    throwInput(file, "LAZ point data offset " + std::to_string(layout.pointDataOffset) + " is past the end of the file");
  if (info.compressor == 1) return {};  // one stream from the point-data offset, no table
  // Without a table, fixed-size chunks are found by decoding them in turn; variable ones cannot be.
  const auto missing = [&](const char* why) {
    if (info.variableChunks())
      throwInput(file, std::string("the LAZ file has no chunk table (") + why + ") and variable-size chunks",
                 "the file is incomplete; recompress it from the original");
    return std::vector<LazChunk>{};
  };
  uint8_t b[8];
  src.read(layout.pointDataOffset, b, 8);
  int64_t tablePos = int64_t(laz::loadU64(b));
  // The writer was interrupted before it could store the table's position.
  if (uint64_t(tablePos) == layout.pointDataOffset) return missing("the compressor was interrupted");
  const bool atEnd = tablePos == -1 || tablePos == 0;
  if (atEnd) {
    // Written by a compressor that could not seek back: the position is in the last 8 bytes of the file.
    src.read(size - 8, b, 8);
    tablePos = int64_t(laz::loadU64(b));
  }
  const bool inside = tablePos >= int64_t(chunksStart) && uint64_t(tablePos) <= size && size - uint64_t(tablePos) >= 8;
  if (!inside && atEnd) return missing("its position is unknown");
  if (!inside)
    throwInput(file, "LAZ chunk table position " + std::to_string(tablePos) + " is outside the file (size " +
                         std::to_string(size) + ")", "the file is truncated or damaged");
  src.read(uint64_t(tablePos), b, 8);
  const uint32_t version = laz::loadU32(b), count = laz::loadU32(b + 4);
  if (version != 0 && atEnd) return missing("the end of the file holds no table");
  if (version != 0) throwInput(file, "unknown LAZ chunk table version " + std::to_string(version));
  // Every chunk holds at least its raw first point, which bounds the count by the compressed bytes.
  const uint64_t compressedBytes = uint64_t(tablePos) - chunksStart;
  if (count > compressedBytes)
    throwInput(file, "LAZ chunk table lists " + std::to_string(count) + " chunks in " +
                         std::to_string(compressedBytes) + " bytes of point data", "the file is damaged");

  const bool variable = info.variableChunks();
  const uint64_t entryBytes = 12 * uint64_t(count) * (variable ? 2 : 1) + 16;  // generous bound per coded value
  const uint64_t avail = size - uint64_t(tablePos) - 8;
  std::vector<uint8_t> coded(size_t(std::min(avail, entryBytes)));
  src.read(uint64_t(tablePos) + 8, coded.data(), coded.size());

  std::vector<LazChunk> chunks(count);
  try {
    laz::ArithDecoder dec;
    if (count) dec.start(coded.data(), coded.data() + coded.size());
    laz::IntDecoder ic(32, 2);
    uint32_t prevPoints = 0, prevBytes = 0;
    uint64_t offset = chunksStart;
    for (uint32_t i = 0; i < count; ++i) {
      if (variable) prevPoints = uint32_t(ic.decode(dec, int32_t(prevPoints), 0));
      prevBytes = uint32_t(ic.decode(dec, int32_t(prevBytes), 1));
      chunks[i].offset = offset;
      chunks[i].bytes = prevBytes;
      chunks[i].points = variable ? prevPoints : info.chunkSize;
      offset += prevBytes;
      if (offset > uint64_t(tablePos))
        throwInput(file, "LAZ chunk " + std::to_string(i) + " reaches past the chunk table (offset " +
                             std::to_string(offset) + ")", "the file is damaged");
    }
  } catch (const laz::CorruptStream& e) {
    throwInput(file, std::string("LAZ chunk table: ") + e.what());
  }

  // Keep exactly the header's point count: a fixed-size last chunk is partial, extra chunks are ignored.
  uint64_t remaining = layout.pointCount;
  size_t used = 0;
  for (; used < chunks.size() && remaining > 0; ++used) {
    chunks[used].points = std::min<uint64_t>(chunks[used].points, remaining);
    remaining -= chunks[used].points;
  }
  if (remaining > 0)
    throwInput(file, "the LAS header claims " + std::to_string(layout.pointCount) +
                         " points but the LAZ chunks hold only " + std::to_string(layout.pointCount - remaining),
               "the header's point count is wrong or the file is truncated");
  chunks.resize(used);
  // Arithmetic coding cannot go below a small fraction of a bit per point even for identical points (about
  // 150 points per byte at LASzip's chunk size), so a chunk claiming far more points than its bytes could hold
  // is a lie; this bounds the decoded size by the file size.
  constexpr uint64_t kMaxPointsPerByte = 2048;
  for (size_t i = 0; i < chunks.size(); ++i)
    if (chunks[i].points > 1 && chunks[i].points > chunks[i].bytes * kMaxPointsPerByte)
      throwInput(file, "LAZ chunk " + std::to_string(i) + " of " + std::to_string(chunks[i].bytes) +
                           " bytes cannot hold " + std::to_string(chunks[i].points) + " points",
                 "the header's point count or the chunk table is wrong");
  return chunks;
}

}  // namespace cc
