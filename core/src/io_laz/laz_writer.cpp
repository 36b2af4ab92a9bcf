#include "io_laz/laz_writer.h"

#include <algorithm>
#include <cstdio>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_laz/byte_order.h"

namespace cc {

void writeLazFile(const Map& map, const std::string& path, const std::vector<uint8_t>& header,
                  const std::vector<uint8_t>& vlrs, const LazInfo& info, const LazRecordFiller& fill,
                  Progress& progress, const LazWriteOptions& opt) {
  const size_t rl = info.recordLength();
  const uint64_t pointDataOffset = header.size() + vlrs.size();
  const size_t perBatch = size_t(info.chunkSize) * std::max(1u, opt.threads);
  writeAtomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throwProcessing(path, "cannot create " + tmp);
    const auto put = [&](const uint8_t* p, size_t n) {
      if (n && std::fwrite(p, 1, n, f) != n) throwProcessing(path, "writing failed (disk full?)");
    };
    try {
      put(header.data(), header.size());
      put(vlrs.data(), vlrs.size());
      uint8_t pointer[8] = {};
      put(pointer, 8);  // the chunk table position, patched at the end
      std::vector<uint64_t> sizes;
      uint64_t written = pointDataOffset + 8;
      std::vector<uint8_t> records;
      for (size_t done = 0; done < map.size();) {
        progress.check(double(done) / double(map.size()), "writing LAZ");
        const size_t n = std::min(perBatch, map.size() - done);
        records.resize(n * rl);
        for (size_t i = 0; i < n; ++i) fill(done + i, &records[i * rl]);
        for (const auto& c : encodeLazChunks(records.data(), n, info, opt)) {
          put(c.data(), c.size());
          sizes.push_back(c.size());
          written += c.size();
        }
        done += n;
      }
      const std::vector<uint8_t> table = lazChunkTable(sizes);
      put(table.data(), table.size());
      laz::storeU64(pointer, written);
      if (fseeko(f, off_t(pointDataOffset), SEEK_SET) != 0) throwProcessing(path, "cannot seek in " + tmp);
      put(pointer, 8);
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0) throwProcessing(path, "writing failed (disk full?)");
  });
  progress.check(1.0, "writing LAZ");
}

}  // namespace cc
