// Decoding LAZ chunk by chunk. Chunks are independent, so a batch of them is decoded on several threads and
// handed to the sink in file order; memory holds one batch of compressed and decompressed chunks.
#include "io_laz/laz_decoder.h"

#include <algorithm>
#include <cstring>
#include <exception>

#include "cropcloud/threads.h"
#include "cropcloud/error.h"
#include "cropcloud/parallel.h"
#include "io_laz/byte_order.h"
#include "io_laz/chunk_decode.h"
#include "io_laz/item_codecs.h"

namespace cc {

namespace laz {

// Grows the output as points are decoded, so a lying point count costs decoding time, not memory up front:
// the first guess is what a chunk of this many bytes plausibly holds, then it doubles.
inline uint8_t* recordSlot(ChunkBuffer& out, uint64_t p, uint64_t points, size_t rl) {
  if ((p + 1) * rl > out.size()) out.grow(size_t(std::min<uint64_t>(points, std::max<uint64_t>(2 * p, 4096)) * rl));
  return out.data() + p * rl;
}

inline void storeRawFirst(ChunkBuffer& out, const uint8_t* data, size_t size, uint64_t points, size_t rl) {
  out.grow(size_t(std::min<uint64_t>(std::max<uint64_t>(points, 1), std::max<uint64_t>(4096, 16 * uint64_t(size))) * rl));
  std::memcpy(out.data(), data, rl);
}

void decodePointwiseChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                          ChunkBuffer& out) {
  if (size < rl) throw laz::CorruptStream("chunk is shorter than one raw point");
  laz::ArithDecoder dec;
  std::vector<std::unique_ptr<laz::ItemReader>> readers;
  unsigned context = 0;
  size_t off = 0;
  for (const auto& it : info.items) {
    readers.push_back(laz::makeItemReader(it, dec));
    readers.back()->start(data + off, context);
    off += it.size;
  }
  storeRawFirst(out, data, size, points, rl);
  if (points <= 1) return;
  dec.start(data + rl, data + size);
  for (uint64_t p = 1; p < points; ++p) {
    uint8_t* rec = recordSlot(out, p, points, rl);
    off = 0;
    for (size_t i = 0; i < readers.size(); ++i) {
      readers[i]->next(rec + off, context);
      off += info.items[i].size;
    }
  }
}

void decodeLayeredChunk(const LazInfo& info, const uint8_t* data, size_t size, uint64_t points, size_t rl,
                        ChunkBuffer& out) {
  if (size < rl + 4) throw laz::CorruptStream("chunk is shorter than one raw point and its count");
  const uint32_t stored = laz::loadU32(data + rl);
  if (stored < points)
    throw laz::CorruptStream("chunk holds " + std::to_string(stored) + " points, the chunk table says " +
                             std::to_string(points));
  laz::ArithDecoder unused;
  std::vector<std::unique_ptr<laz::ItemReader>> readers;
  size_t layers = 0;
  for (const auto& it : info.items) {
    readers.push_back(laz::makeItemReader(it, unused));
    layers += readers.back()->layerCount();
  }
  size_t pos = rl + 4;
  if (size - pos < 4 * layers) throw laz::CorruptStream("chunk ends inside its layer sizes");
  std::vector<laz::LayerSpan> spans(layers);
  uint64_t at = pos + 4 * layers;
  for (size_t i = 0; i < layers; ++i) {
    const uint32_t n = laz::loadU32(data + pos + 4 * i);
    if (n > size - at) throw laz::CorruptStream("chunk layer sizes exceed the chunk");
    spans[i] = {data + at, data + at + n};
    at += n;
  }
  if (points > 1 && spans[0].begin == spans[0].end) throw laz::CorruptStream("chunk has no point layer");
  unsigned context = 0;
  size_t off = 0, layer = 0;
  for (size_t i = 0; i < readers.size(); ++i) {
    readers[i]->attachLayers(spans.data() + layer);
    layer += readers[i]->layerCount();
    readers[i]->start(data + off, context);
    off += info.items[i].size;
  }
  storeRawFirst(out, data, size, points, rl);
  if (points <= 1) return;
  for (uint64_t p = 1; p < points; ++p) {
    uint8_t* rec = recordSlot(out, p, points, rl);
    off = 0;
    for (size_t i = 0; i < readers.size(); ++i) {
      readers[i]->next(rec + off, context);
      off += info.items[i].size;
    }
  }
}

}  // namespace laz

namespace {

struct ChunkJob {
  LazChunk chunk;
  size_t index = 0;
  laz::ChunkBuffer records, compressed;  // reused by the next chunk this slot decodes
  std::exception_ptr error;
};

void runJob(const LazSource& src, const LazInfo& info, size_t rl, ChunkJob& job) {
  try {
    laz::ChunkBuffer& data = job.compressed;
    data.grow(size_t(job.chunk.bytes));
    src.read(job.chunk.offset, data.data(), size_t(job.chunk.bytes));
    if (info.compressor == 3)
      laz::decodeLayeredChunk(info, data.data(), size_t(job.chunk.bytes), job.chunk.points, rl, job.records);
    else
      laz::decodePointwiseChunk(info, data.data(), size_t(job.chunk.bytes), job.chunk.points, rl, job.records);
  } catch (const laz::CorruptStream& e) {
    try {
      throwInput(src.name(), "LAZ chunk " + std::to_string(job.index) + ": " + e.what(),
                 "the file is truncated or damaged");
    } catch (...) {
      job.error = std::current_exception();
    }
  } catch (...) {
    job.error = std::current_exception();
  }
}

}  // namespace

void decodeLazPoints(const LazSource& src, const LazInfo& info, const LazPointLayout& layout,
                     const LazRecordSink& sink, Progress& progress, const LazDecodeOptions& opt) {
  const size_t rl = info.recordLength();
  if (rl != layout.recordLength)
    throwInput(src.name(), "LAZ items cover " + std::to_string(rl) + " bytes per point but the LAS header says " +
                               std::to_string(layout.recordLength), "the LASzip VLR does not match the header");
  if (layout.pointCount == 0) return;
  const std::vector<LazChunk> chunks = readLazChunkTable(src, info, layout);
  if (chunks.empty()) return laz::decodeSequentially(src, info, layout, sink, progress);
  // A chunk's point count is bounded by the fixed chunk size or, for variable chunks, by the header count
  // (already enforced); the decoded buffer only grows as points are really decoded.
  const unsigned threads = (opt.threads ? opt.threads : maxThreads());
  std::vector<ChunkJob> jobs(std::min<size_t>(threads, chunks.size()));
  for (size_t first = 0; first < chunks.size(); first += threads) {
    progress.check(double(first) / double(chunks.size()), "decoding LAZ");
    const size_t n = std::min<size_t>(threads, chunks.size() - first);
    for (size_t j = 0; j < n; ++j) {
      jobs[j].error = nullptr;
      jobs[j].chunk = chunks[first + j];
      jobs[j].index = first + j;
    }
    parallelChunks(
        n, 1, [&](size_t j, size_t, const std::atomic<bool>&) { runJob(src, info, rl, jobs[j]); }, threads);
    for (size_t j = 0; j < n; ++j) {
      ChunkJob& job = jobs[j];
      if (job.error) std::rethrow_exception(job.error);
      sink(job.records.data(), size_t(job.chunk.points));
    }
  }
  progress.check(1.0, "decoding LAZ");
}

}  // namespace cc
