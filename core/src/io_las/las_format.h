// The ASPRS LAS file format (1.0-1.4, point formats 0-10) as cropcloud parses it: the public header, the
// (extended) variable-length records, the byte layout of one point record, and the decoding of raw records into a
// cc::Map. Private to core; the seam a LAZ decoder uses is parseLasHeader() + beginLasMap() + appendLasRecords().
// Seed: ASPRS "LAS Specification 1.4 R15" (header table, point data record formats, extra-bytes VLR).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the LAS code reads little-endian fields with memcpy; port it before building on a big-endian host"
#endif

namespace cc::las {

// Random access to the bytes of a LAS file (on disk or in memory, the latter for the fuzzer).
class Source {
 public:
  virtual ~Source() = default;
  virtual uint64_t size() const = 0;
  // Copies n bytes from offset into dst; throws an Input error when the range is not all there.
  virtual void read(uint64_t offset, size_t n, uint8_t* dst) = 0;
};

struct Vlr {
  std::string userId;     // e.g. "LASF_Projection", "LASF_Spec", "laszip encoded"
  uint16_t recordId = 0;  // e.g. 2112 (OGC WKT), 34735 (GeoKeyDirectory), 4 (extra bytes), 22204 (LASzip)
  std::string description;
  std::vector<uint8_t> data;   // payload; EVLR payloads are only kept for the records cropcloud uses
  uint64_t payloadOffset = 0;  // where the payload starts in the file
  uint64_t payloadLength = 0;  // its length as the record header states it
  bool extended = false;       // an EVLR (LAS 1.4, after the points)
};

// One value described by an extra-bytes descriptor (an array descriptor yields 2 or 3 of these).
struct ExtraField {
  std::string name;
  int dataType = 0;           // LAS base type 1..10 (uchar, char, ushort, short, ulong, long, u64, i64, float, double)
  size_t offsetInRecord = 0;  // byte offset from the start of the point record
  double scale = 1.0, offset = 0.0;  // applied as value * scale + offset (1 and 0 unless the options say so)
};

// Where each attribute sits in a point record of the file's format.
struct RecordLayout {
  int pointFormat = 0;            // 0..10
  bool extended = false;          // formats 6-10: 4-bit returns, full 8-bit classification
  size_t minimumLength = 0;       // bytes the format itself needs (20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67)
  int gpsOffset = -1;             // byte offset of the GPS time double, -1 when the format has none
  int rgbOffset = -1;             // byte offset of the three uint16 colours, -1 when none
  std::vector<ExtraField> extra;  // documented extra bytes; undocumented ones are skipped
};

struct Header {
  uint16_t fileSourceId = 0, globalEncoding = 0;
  uint8_t versionMajor = 0, versionMinor = 0;
  std::string systemId, software;
  uint16_t creationDay = 0, creationYear = 0;
  uint16_t headerSize = 0;
  uint32_t pointDataOffset = 0, vlrCount = 0;
  uint8_t pointFormatByte = 0;  // as stored: bits 6/7 are LASzip's compression flags
  uint16_t recordLength = 0;
  uint32_t legacyPointCount = 0;
  uint64_t pointCount = 0;  // the count that applies (64-bit count of 1.4 when present)
  std::array<uint64_t, 15> pointsByReturn{};
  std::array<double, 3> scale{}, offset{}, min{}, max{};
  uint64_t waveformStart = 0, evlrStart = 0;
  uint32_t evlrCount = 0;

  std::vector<Vlr> vlrs;    // VLRs then EVLRs, in file order
  bool compressed = false;  // LAZ: compression bits or a "laszip encoded" VLR
  RecordLayout layout;
  std::string crs;  // WKT text verbatim, or "EPSG:n" (+ GeoTIFF ASCII params); empty when none
  uint64_t fileSize = 0;
};

// Reads and validates the header, VLRs and EVLRs against the file size; every problem is an Input error naming
// path. For an uncompressed file it also checks that the points fit in the file. A LAZ file is parsed (so a LAZ
// decoder can use the result) with compressed = true; the caller decides whether to refuse it.
Header parseHeader(Source& src, const std::string& path);

// Point-record layout of a format (0..10) with the given record length; throws Input when too short.
RecordLayout recordLayout(int pointFormat, uint16_t recordLength, const std::string& path);

// Sets the map's metadata (format, version, point format, CRS, extra-field names) and reserves room for
// expectedPoints (pass a count already validated against the data size). The offset is chosen on the first
// appendRecords() call: the floor of the header minimum, unless the first point contradicts the header bounds.
void beginMap(const Header& h, Map& map, size_t expectedPoints = 0);

// Decodes count raw point records (each h.recordLength bytes, back to back) and appends them to map.
// Points whose coordinates are not finite are dropped and counted in map.droppedInvalid.
void appendRecords(const uint8_t* records, size_t count, const Header& h, Map& map);

// The whole reader over a source (readLas uses a file source; the fuzzer uses memory).
Map readFrom(Source& src, const std::string& path, Progress& progress);
Map readFromMemory(const uint8_t* data, size_t size, const std::string& name, Progress& progress);

// The hint given when a LAZ file is refused (how to decompress it).
std::string lazHint();

// Base point-record length of a format 0..10, or 0 for an unknown format.
size_t formatMinimumLength(int pointFormat);

}  // namespace cc::las

namespace cc {
// The seam named in the brief: a LAZ decoder hands decompressed raw records here.
inline void appendLasRecords(const uint8_t* records, size_t count, const las::Header& h, Map& map) {
  las::appendRecords(records, count, h, map);
}
}  // namespace cc
