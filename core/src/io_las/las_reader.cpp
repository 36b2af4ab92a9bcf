// cc::readLas: header + VLRs validated first (las_header.cpp), then the point records in blocks of about 1 MB,
// decoded by appendRecords (las_records.cpp). LAZ files are recognised and refused with a hint.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_las/las_format.h"

namespace cc::las {
namespace {

class FileSource : public Source {
 public:
  explicit FileSource(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "rb")) {
    if (!f_) throwInput(path, std::string("cannot open: ") + std::strerror(errno));
    const off_t end = fseeko(f_, 0, SEEK_END) == 0 ? ftello(f_) : -1;
    if (end < 0) {
      const std::string why = std::strerror(errno);
      std::fclose(f_);
      throwInput(path, "cannot find the file size: " + why);
    }
    size_ = static_cast<uint64_t>(end);
  }
  ~FileSource() override { std::fclose(f_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  uint64_t size() const override { return size_; }
  void read(uint64_t offset, size_t n, uint8_t* dst) override {
    if (offset > size_ || n > size_ - offset || fseeko(f_, static_cast<off_t>(offset), SEEK_SET) != 0 ||
        std::fread(dst, 1, n, f_) != n)
      throwInput(path_,
                 "the file ended while reading bytes " + std::to_string(offset) + ".." + std::to_string(offset + n) +
                     " (it is " + std::to_string(size_) + " bytes)",
                 "the file is truncated or changed while being read");
  }

 private:
  std::string path_;
  std::FILE* f_;
  uint64_t size_ = 0;
};

class MemorySource : public Source {
 public:
  MemorySource(const uint8_t* data, size_t size, std::string name) : data_(data), size_(size), name_(std::move(name)) {}
  uint64_t size() const override { return size_; }
  void read(uint64_t offset, size_t n, uint8_t* dst) override {
    if (offset > size_ || n > size_ - offset)
      throwInput(name_, "the data end before bytes " + std::to_string(offset) + ".." + std::to_string(offset + n),
                 "the file is truncated");
    if (n) std::memcpy(dst, data_ + offset, n);
  }

 private:
  const uint8_t* data_;
  size_t size_;
  std::string name_;
};

}  // namespace

Map readFrom(Source& src, const std::string& path, Progress& progress) {
  progress.check(0.0, "reading LAS header");
  const Header h = parseHeader(src, path);
  if (h.compressed)
    throwInput(path, "the file is LAZ-compressed (LASzip); cropcloud reads uncompressed LAS", lazHint());
  Map m;
  const size_t total = static_cast<size_t>(h.pointCount);
  beginMap(h, m, total);
  const size_t perBlock = std::max<size_t>(1, (size_t{1} << 20) / h.recordLength);
  std::vector<uint8_t> block(std::min(total, perBlock) * h.recordLength);
  for (size_t done = 0; done < total;) {
    progress.check(static_cast<double>(done) / static_cast<double>(total), "reading points");
    const size_t n = std::min(perBlock, total - done);
    src.read(h.pointDataOffset + static_cast<uint64_t>(done) * h.recordLength, n * h.recordLength, block.data());
    appendRecords(block.data(), n, h, m);
    done += n;
  }
  progress.check(1.0, "reading points");
  m.sourcePath = path;
  return m;
}

Map readFromMemory(const uint8_t* data, size_t size, const std::string& name, Progress& progress) {
  MemorySource src(data, size, name);
  return readFrom(src, name, progress);
}

}  // namespace cc::las

namespace cc {

Map readLas(const std::string& path, Progress& progress) {
  las::FileSource src(path);
  return las::readFrom(src, path, progress);
}

}  // namespace cc
