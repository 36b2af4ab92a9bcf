#include "io_laz/laz_writer.h"

#include <algorithm>

#include "cropcloud/threads.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_laz/byte_order.h"

namespace cc {

LazStreamWriter::LazStreamWriter(std::FILE* f, std::string path, const LazInfo& info, uint64_t pointDataOffset,
                                 const LazWriteOptions& opt)
    : f_(f), path_(std::move(path)), info_(info), opt_(opt), rl_(info.recordLength()),
      pointDataOffset_(pointDataOffset), written_(pointDataOffset + 8) {
  const uint8_t pointer[8] = {};
  put(pointer, 8);  // the chunk table position, filled in by finish()
}

void LazStreamWriter::put(const uint8_t* p, size_t n) {
  if (n && std::fwrite(p, 1, n, f_) != n) throwProcessing(path_, "writing failed (disk full?)");
}

void LazStreamWriter::flush(size_t count) {
  for (const auto& c : encodeLazChunks(pending_.data(), count, info_, opt_)) {
    put(c.data(), c.size());
    chunkBytes_.push_back(c.size());
    written_ += c.size();
  }
  pending_.erase(pending_.begin(), pending_.begin() + long(count * rl_));
}

void LazStreamWriter::add(const uint8_t* records, size_t count) {
  const size_t batch = size_t(info_.chunkSize) * (opt_.threads ? opt_.threads : maxThreads());
  pending_.insert(pending_.end(), records, records + count * rl_);
  points_ += count;
  if (pending_.size() >= batch * rl_) flush(pending_.size() / rl_ / batch * batch);
}

uint64_t LazStreamWriter::finish() {
  if (!pending_.empty()) flush(pending_.size() / rl_);
  const std::vector<uint8_t> table = lazChunkTable(chunkBytes_);
  put(table.data(), table.size());
  uint8_t pointer[8];
  laz::storeU64(pointer, written_);
  if (fseeko(f_, off_t(pointDataOffset_), SEEK_SET) != 0) throwProcessing(path_, "cannot seek in the output");
  put(pointer, 8);
  if (fseeko(f_, 0, SEEK_END) != 0) throwProcessing(path_, "cannot seek in the output");
  return written_ + table.size();
}

void writeLazFile(const Map& map, const std::string& path, const std::vector<uint8_t>& header,
                  const std::vector<uint8_t>& vlrs, const LazInfo& info, const LazRecordFiller& fill,
                  Progress& progress, const LazWriteOptions& opt) {
  const size_t rl = info.recordLength();
  const size_t perBatch = size_t(info.chunkSize) * (opt.threads ? opt.threads : maxThreads());
  writeAtomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throwProcessing(path, "cannot create " + tmp);
    try {
      if (std::fwrite(header.data(), 1, header.size(), f) != header.size() ||
          std::fwrite(vlrs.data(), 1, vlrs.size(), f) != vlrs.size())
        throwProcessing(path, "writing failed (disk full?)");
      LazStreamWriter out(f, path, info, header.size() + vlrs.size(), opt);
      std::vector<uint8_t> records;
      for (size_t done = 0; done < map.size();) {
        progress.check(double(done) / double(map.size()), "writing LAZ");
        const size_t n = std::min(perBatch, map.size() - done);
        records.resize(n * rl);
        for (size_t i = 0; i < n; ++i) fill(done + i, &records[i * rl]);
        out.add(records.data(), n);
        done += n;
      }
      out.finish();
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0) throwProcessing(path, "writing failed (disk full?)");
  });
  progress.check(1.0, "writing LAZ");
}

}  // namespace cc
