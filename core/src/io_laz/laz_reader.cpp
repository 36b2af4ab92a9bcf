#include "io_laz/laz_reader.h"

#include <algorithm>
#include <mutex>

#include "cropcloud/error.h"
#include "io_laz/laz_decoder.h"

namespace cc {

namespace {

// The LAS reader's source is not safe for concurrent reads; chunk reads are few and large, so a lock is cheap.
class LockedLasSource : public LazSource {
 public:
  LockedLasSource(las::Source& src, std::string name) : src_(src), name_(std::move(name)) {}
  uint64_t size() const override { return src_.size(); }
  void read(uint64_t offset, uint8_t* dst, size_t n) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    src_.read(offset, n, dst);
  }
  const std::string& name() const override { return name_; }

 private:
  las::Source& src_;
  std::string name_;
  mutable std::mutex mutex_;
};

}  // namespace

Map readLazPoints(las::Source& src, const las::Header& h, const std::string& path, Progress& progress) {
  const las::Vlr* vlr = nullptr;
  for (const auto& v : h.vlrs)
    if (!v.extended && v.userId == "laszip encoded" && v.recordId == 22204) vlr = &v;
  if (!vlr)
    throwInput(path, "the point format is marked compressed but there is no LASzip VLR (laszip encoded, 22204)",
               "the file is damaged or not LAZ");
  const LazInfo info = parseLazVlr(vlr->data.data(), vlr->data.size(), path);
  Map m;
  // Reserve by what the file could hold at the best real-world ratio, not by the (unvalidated) header count.
  beginMap(h, m, size_t(std::min<uint64_t>(h.pointCount, h.fileSize / 2)));
  LockedLasSource lazSrc(src, path);
  decodeLazPoints(lazSrc, info, {h.pointDataOffset, h.pointCount, h.recordLength},
                  [&](const uint8_t* records, size_t count) { appendLasRecords(records, count, h, m); }, progress);
  m.lasCompression = "LASzip " + info.describe();
  m.lazCompressor = info.compressor;
  m.lazChunkSize = info.chunkSize;
  return m;
}

}  // namespace cc
