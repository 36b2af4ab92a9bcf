// LAZ (LASzip-compressed LAS) reading: the LASzip VLR (user "laszip encoded", record 22204), the chunk
// table and a chunk-parallel decoder that hands out uncompressed LAS point records, byte for byte what an
// uncompressed LAS file holds. Format as laid out by LASzip (LAStools) and its design/specification.rst.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/progress.h"

namespace cc {

enum class LazItemType : uint16_t {
  Byte = 0, Point10 = 6, GpsTime11 = 7, Rgb12 = 8, Wavepacket13 = 9,
  Point14 = 10, Rgb14 = 11, RgbNir14 = 12, Wavepacket14 = 13, Byte14 = 14
};

struct LazItem {
  LazItemType type = LazItemType::Byte;
  uint16_t size = 0;     // bytes of the record this item covers
  uint16_t version = 0;  // codec version of the item
};

// Parsed LASzip VLR payload.
struct LazInfo {
  uint16_t compressor = 0;  // 1 pointwise, 2 pointwise chunked, 3 layered chunked (LAS 1.4 native)
  uint16_t coder = 0;       // 0 arithmetic (the only one defined)
  uint8_t versionMajor = 0, versionMinor = 0;
  uint16_t versionRevision = 0;
  uint32_t options = 0;
  uint32_t chunkSize = 0;   // points per chunk; kVariableChunks when each chunk says its own count
  int64_t specialEvlrCount = -1, specialEvlrOffset = -1;
  std::vector<LazItem> items;

  static constexpr uint32_t kVariableChunks = 0xFFFFFFFFu;
  bool variableChunks() const { return chunkSize == kVariableChunks; }
  size_t recordLength() const;  // sum of the item sizes
  std::string describe() const;  // "layered chunked (3), chunk 50000: POINT14 v3, RGB14 v3"
};

// Parses and validates the VLR payload; file names the source in errors (cc::Error kind Input).
LazInfo parseLazVlr(const uint8_t* data, size_t size, const std::string& file);
// True when a VLR with this user id / record id is the LASzip one.
bool isLazVlr(const char userId[16], uint16_t recordId);

// Random access to the bytes of a LAZ file; read() must be callable from several threads at once.
class LazSource {
 public:
  virtual ~LazSource() = default;
  virtual uint64_t size() const = 0;
  // Reads exactly n bytes at offset or throws cc::Error (Input).
  virtual void read(uint64_t offset, uint8_t* dst, size_t n) const = 0;
  virtual const std::string& name() const = 0;
};

// A source over a file on disk (pread; thread-safe).
class LazFileSource : public LazSource {
 public:
  explicit LazFileSource(const std::string& path);
  ~LazFileSource() override;
  LazFileSource(const LazFileSource&) = delete;
  LazFileSource& operator=(const LazFileSource&) = delete;
  uint64_t size() const override { return size_; }
  void read(uint64_t offset, uint8_t* dst, size_t n) const override;
  const std::string& name() const override { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

// A source over bytes in memory (tests, fuzzing, buffers the caller already holds).
class LazMemorySource : public LazSource {
 public:
  LazMemorySource(const uint8_t* data, size_t size, std::string name);
  uint64_t size() const override { return size_; }
  void read(uint64_t offset, uint8_t* dst, size_t n) const override;
  const std::string& name() const override { return name_; }

 private:
  const uint8_t* data_;
  size_t size_;
  std::string name_;
};

struct LazPointLayout {
  uint64_t pointDataOffset = 0;  // from the LAS header (byte 96)
  uint64_t pointCount = 0;       // from the LAS header (legacy or 64-bit count)
  uint16_t recordLength = 0;     // from the LAS header (byte 105); must equal the items' sum
};

struct LazDecodeOptions {
  unsigned threads = 0;  // chunks decoded at once (0: maxThreads()); output order never depends on it
};

// Receives `count` consecutive records (count * recordLength bytes), in file order.
using LazRecordSink = std::function<void(const uint8_t* records, size_t count)>;

// Where the chunks are: start offset, compressed bytes and point count of each.
struct LazChunk {
  uint64_t offset = 0, bytes = 0, points = 0;
};
std::vector<LazChunk> readLazChunkTable(const LazSource& src, const LazInfo& info, const LazPointLayout& layout);

// Decodes all points, chunk by chunk, to sink. Throws cc::Error (Input) on any inconsistency.
void decodeLazPoints(const LazSource& src, const LazInfo& info, const LazPointLayout& layout,
                     const LazRecordSink& sink, Progress& progress = noProgress(),
                     const LazDecodeOptions& opt = {});

}  // namespace cc
