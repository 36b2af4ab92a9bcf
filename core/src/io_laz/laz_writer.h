// Writing LAZ point data to an open file: a chunk-table pointer, the chunks (compressed a batch at a time as
// records arrive) and the chunk table. writeLazFile wraps it for a Map (the LAS writer builds the header, VLRs
// and each raw record); the record pass-through (record_copy.cpp) feeds it decoded records directly.
#pragma once
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "io_laz/laz_encoder.h"

namespace cc {

class LazStreamWriter {
 public:
  // The file must be positioned at the point-data offset (header and VLRs already written).
  LazStreamWriter(std::FILE* f, std::string path, const LazInfo& info, uint64_t pointDataOffset,
                  const LazWriteOptions& opt = {});
  // Takes count consecutive raw records (info.recordLength() bytes each); full chunk batches are compressed now.
  void add(const uint8_t* records, size_t count);
  // Compresses what is left, writes the chunk table, fills in its pointer and leaves the file positioned at
  // the end; returns that position (where EVLRs may follow).
  uint64_t finish();
  uint64_t points() const { return points_; }

 private:
  void flush(size_t count);
  void put(const uint8_t* p, size_t n);

  std::FILE* f_;
  std::string path_;
  LazInfo info_;
  LazWriteOptions opt_;
  size_t rl_;
  uint64_t pointDataOffset_, written_, points_ = 0;
  std::vector<uint8_t> pending_;
  std::vector<uint64_t> chunkBytes_;
};

// Fills the raw LAS record of point index (info.recordLength() bytes).
using LazRecordFiller = std::function<void(size_t index, uint8_t* record)>;

void writeLazFile(const Map& map, const std::string& path, const std::vector<uint8_t>& header,
                  const std::vector<uint8_t>& vlrs, const LazInfo& info, const LazRecordFiller& fill,
                  Progress& progress, const LazWriteOptions& opt = {});

}  // namespace cc
