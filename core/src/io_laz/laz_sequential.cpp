// Streams whose chunks are not listed in a table: compressor 1 (all points in one arithmetic stream from the
// point-data offset) and fixed-size chunks left without a chunk table by an interrupted or streaming writer.
// Compressor 2 chunks end exactly where their decoder stops reading (the encoder's flush is in step with the
// decoder's reads), so the stream is decoded through a sliding window of the file; compressor 3 chunks give
// their own size in their layer byte counts. Memory stays at one window plus one batch of records.
#include <algorithm>

#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/chunk_decode.h"
#include "io_laz/item_codecs.h"

namespace cc::laz {

namespace {

constexpr uint64_t kBatchPoints = 50000;     // records handed to the sink at a time
constexpr uint64_t kMaxPointsPerByte = 2048;  // as for tabled chunks: more is a lying point count

// Bytes of the file from a moving offset, read on as the decoder advances.
class Window {
 public:
  Window(const LazSource& src, uint64_t at, size_t capacity) : src_(src), at_(at), cap_(capacity) { fill(); }
  const uint8_t* begin() const { return buf_.data(); }
  const uint8_t* end() const { return buf_.data() + buf_.size(); }
  bool atFileEnd() const { return at_ + buf_.size() >= src_.size(); }
  // Drops the bytes before p (which becomes begin()) and reads on up to the capacity.
  void slide(const uint8_t* p) {
    const size_t drop = size_t(p - buf_.data());
    buf_.erase(buf_.begin(), buf_.begin() + long(drop));
    at_ += drop;
    fill();
  }

 private:
  void fill() {
    const size_t have = buf_.size();
    const size_t want = size_t(std::min<uint64_t>(cap_, src_.size() - at_));
    if (want <= have) return;
    buf_.resize(want);
    src_.read(at_ + have, buf_.data() + have, want - have);
  }
  const LazSource& src_;
  uint64_t at_;
  size_t cap_;
  std::vector<uint8_t> buf_;
};

class Batch {
 public:
  Batch(const LazRecordSink& sink, Progress& progress, uint64_t total, size_t rl)
      : sink_(sink), progress_(progress), total_(total), rl_(rl) {
    buf_.reserve(size_t(std::min(total, kBatchPoints)) * rl);
  }
  uint8_t* slot() {
    buf_.resize(buf_.size() + rl_);
    return buf_.data() + buf_.size() - rl_;
  }
  void commit() {
    if (buf_.size() < kBatchPoints * rl_) return;
    flush();
    progress_.check(double(done_) / double(total_), "decoding LAZ");
  }
  void flush() {
    if (buf_.empty()) return;
    sink_(buf_.data(), buf_.size() / rl_);
    done_ += buf_.size() / rl_;
    buf_.clear();
  }

 private:
  const LazRecordSink& sink_;
  Progress& progress_;
  uint64_t total_, done_ = 0;
  size_t rl_;
  std::vector<uint8_t> buf_;
};

void decodePointwiseStream(const LazSource& src, const LazInfo& info, const LazPointLayout& layout, Batch& out,
                           size_t& chunkIndex) {
  const size_t rl = info.recordLength();
  const uint64_t first = layout.pointDataOffset + (info.compressor == 1 ? 0 : 8);
  const uint64_t perChunk = info.compressor == 1 ? layout.pointCount : info.chunkSize;
  // No point reads more than a few bytes per record byte, so this much look-ahead never runs dry mid-point.
  const size_t margin = 64 * rl + 4096;
  Window win(src, first, std::max<size_t>(size_t(1) << 20, 4 * margin));
  const uint8_t* cur = win.begin();
  ArithDecoder dec;
  for (uint64_t done = 0; done < layout.pointCount; ++chunkIndex) {
    if (size_t(win.end() - cur) < margin + rl && !win.atFileEnd()) {
      win.slide(cur);
      cur = win.begin();
    }
    if (size_t(win.end() - cur) < rl) throw CorruptStream("the data end inside a chunk's raw first point");
    std::vector<std::unique_ptr<ItemReader>> readers;
    unsigned context = 0;
    size_t off = 0;
    for (const auto& it : info.items) {
      readers.push_back(makeItemReader(it, dec));
      readers.back()->start(cur + off, context);
      off += it.size;
    }
    std::copy(cur, cur + rl, out.slot());
    out.commit();
    const uint64_t n = std::min(perChunk, layout.pointCount - done);
    if (n > 1 && win.end() - cur == long(rl)) throw CorruptStream("a chunk has no compressed data");
    dec.start(cur + rl, win.end());
    for (uint64_t p = 1; p < n; ++p) {
      if (size_t(win.end() - dec.position()) < margin && !win.atFileEnd()) {
        win.slide(dec.position());
        dec.rebase(win.begin(), win.end());
      }
      uint8_t* rec = out.slot();
      off = 0;
      for (size_t i = 0; i < readers.size(); ++i) {
        readers[i]->next(rec + off, context);
        off += info.items[i].size;
      }
      out.commit();
    }
    done += n;
    cur = dec.position();
  }
}

void decodeLayeredStream(const LazSource& src, const LazInfo& info, const LazPointLayout& layout, Batch& out,
                         size_t& chunkIndex) {
  const size_t rl = info.recordLength();
  ArithDecoder unused;
  size_t layers = 0;
  for (const auto& it : info.items) layers += makeItemReader(it, unused)->layerCount();
  const size_t head = rl + 4 + 4 * layers;
  std::vector<uint8_t> data;
  ChunkBuffer records;
  uint64_t at = layout.pointDataOffset + 8;
  for (uint64_t done = 0; done < layout.pointCount; ++chunkIndex) {
    if (src.size() - at < head) throw CorruptStream("the data end inside a chunk header");
    data.resize(head);
    src.read(at, data.data(), head);
    uint64_t total = head;
    for (size_t i = 0; i < layers; ++i) total += loadU32(data.data() + rl + 4 + 4 * i);
    if (total > src.size() - at) throw CorruptStream("chunk layer sizes reach past the end of the file");
    data.resize(size_t(total));
    src.read(at + head, data.data() + head, data.size() - head);
    const uint64_t n = std::min<uint64_t>(info.chunkSize, layout.pointCount - done);
    decodeLayeredChunk(info, data.data(), data.size(), n, rl, records);
    for (uint64_t p = 0; p < n; ++p) {
      std::copy_n(records.data() + p * rl, rl, out.slot());
      out.commit();
    }
    done += n;
    at += total;
  }
}

}  // namespace

void decodeSequentially(const LazSource& src, const LazInfo& info, const LazPointLayout& layout,
                        const LazRecordSink& sink, Progress& progress) {
  const uint64_t first = layout.pointDataOffset + (info.compressor == 1 ? 0 : 8);
  if (first > src.size() || layout.pointCount > (src.size() - first) * kMaxPointsPerByte + 1)
    throwInput(src.name(), "the LAS header claims " + std::to_string(layout.pointCount) +
                               " points, more than the compressed data could hold",
               "the header's point count is wrong or the file is truncated");
  Batch out(sink, progress, layout.pointCount, info.recordLength());
  size_t chunk = 0;
  try {
    if (info.compressor == 3)
      decodeLayeredStream(src, info, layout, out, chunk);
    else
      decodePointwiseStream(src, info, layout, out, chunk);
  } catch (const CorruptStream& e) {
    const std::string where = info.compressor == 1 ? "LAZ point stream (compressor 1): "
                                                   : "LAZ chunk " + std::to_string(chunk) + " (no chunk table): ";
    throwInput(src.name(), where + e.what(), "the file is truncated or damaged");
  }
  out.flush();
  progress.check(1.0, "decoding LAZ");
}

}  // namespace cc::laz
