// LAZ files whose chunk table is missing (a writer interrupted or streaming to a pipe) are decoded chunk after
// chunk: the files are made by our writer from random records (any bytes must survive), then their table
// pointer is set to -1 or to the point-data offset and the table cut off.
#include <gtest/gtest.h>

#include <random>

#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/laz_decoder.h"
#include "io_laz/laz_encoder.h"

namespace cc {
namespace {

constexpr uint64_t kOffset = 227;

struct Written {
  std::vector<uint8_t> records, file;
  LazInfo info;
  uint64_t n = 0, tablePos = 0;
  uint16_t rl = 0;
};

Written write(uint8_t pf, uint16_t rl, uint64_t n, uint32_t chunk) {
  Written w;
  w.rl = rl;
  w.n = n;
  std::mt19937 rng(pf * 7 + chunk);
  w.records.resize(n * rl);
  for (auto& b : w.records) b = uint8_t(rng() % 4 ? rng() % 3 : rng());  // compressible but irregular
  LazWriteOptions wo;
  wo.chunkSize = chunk;
  w.info = lazInfoForPointFormat(pf, rl, wo);
  w.file.assign(kOffset, 0);
  const auto section = encodeLazPoints(w.records.data(), n, w.info, kOffset, wo);
  w.file.insert(w.file.end(), section.begin(), section.end());
  w.tablePos = laz::loadU64(&w.file[kOffset]);
  return w;
}

std::vector<uint8_t> decode(const Written& w, const std::vector<uint8_t>& file) {
  LazMemorySource src(file.data(), file.size(), "seq.laz");
  std::vector<uint8_t> out;
  decodeLazPoints(src, w.info, {kOffset, w.n, w.rl},
                  [&](const uint8_t* r, size_t c) { out.insert(out.end(), r, r + c * w.rl); });
  return out;
}

std::vector<uint8_t> withPointer(const Written& w, uint64_t pointer, bool keepTable) {
  std::vector<uint8_t> f(w.file.begin(), keepTable ? w.file.end() : w.file.begin() + long(w.tablePos));
  laz::storeU64(&f[kOffset], pointer);
  return f;
}

struct Family {
  uint8_t pf;
  uint16_t rl;
};
const Family kFamilies[] = {{1, 31}, {3, 34}, {7, 36}, {8, 41}};  // compressor 2 (one with extra bytes) and 3

TEST(LazNoChunkTable, MinusOneWithoutTableDecodesChunkByChunk) {
  for (const Family f : kFamilies) {
    const Written w = write(f.pf, f.rl, 5003, 1000);
    EXPECT_EQ(decode(w, withPointer(w, uint64_t(-1), false)), w.records) << "pf " << int(f.pf);
  }
}

TEST(LazNoChunkTable, InterruptedWriterPointerDecodesChunkByChunk) {
  for (const Family f : kFamilies) {
    const Written w = write(f.pf, f.rl, 2501, 500);
    EXPECT_EQ(decode(w, withPointer(w, kOffset, true)), w.records) << "pf " << int(f.pf);
  }
}

TEST(LazNoChunkTable, ChunkOfOnePoint) {
  const Written w = write(1, 28, 7, 1);
  EXPECT_EQ(decode(w, withPointer(w, uint64_t(-1), false)), w.records);
}

TEST(LazNoChunkTable, TrailingPointerFindsTheTable) {
  const Written w = write(7, 36, 3000, 1000);
  std::vector<uint8_t> f = withPointer(w, uint64_t(-1), true);
  f.resize(f.size() + 8);
  laz::storeU64(&f[f.size() - 8], w.tablePos);
  LazMemorySource src(f.data(), f.size(), "seq.laz");
  EXPECT_EQ(readLazChunkTable(src, w.info, {kOffset, w.n, w.rl}).size(), 3u);
  EXPECT_EQ(decode(w, f), w.records);
}

TEST(LazNoChunkTable, VariableChunksWithoutTableAreRefused) {
  Written w = write(7, 36, 300, 100);
  w.info.chunkSize = LazInfo::kVariableChunks;
  try {
    decode(w, withPointer(w, uint64_t(-1), false));
    FAIL() << "variable chunks decoded without a table";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(e.problem().find("no chunk table"), std::string::npos) << e.problem();
  }
}

TEST(LazNoChunkTable, TruncatedOrLyingFilesAreInputErrors) {
  for (const Family f : kFamilies) {
    const Written w = write(f.pf, f.rl, 3000, 1000);
    std::vector<uint8_t> cut = withPointer(w, uint64_t(-1), false);
    cut.resize(kOffset + (cut.size() - kOffset) / 2);
    Written lying = w;
    lying.n = 4000;
    for (const auto& [written, file] : {std::pair{w, cut}, std::pair{lying, withPointer(w, uint64_t(-1), false)}}) {
      try {
        decode(written, file);
        ADD_FAILURE() << "pf " << int(f.pf) << ": decoded " << written.n << " points from " << file.size() << " bytes";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input) << e.problem();
      }
    }
  }
}

}  // namespace
}  // namespace cc
