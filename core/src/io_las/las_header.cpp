// Parsing and validating the LAS public header, VLRs and EVLRs. Every size and offset is checked against the file
// size before anything is allocated from it, so a lying header is an Input error, never a huge allocation.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/units.h"
#include "io_las/las_bytes.h"
#include "io_las/las_format.h"

namespace cc::las {
namespace {

constexpr size_t kVlrHeader = 54, kEvlrHeader = 60, kDescriptorSize = 192;
constexpr char kLazHint[] = "decompress it first: laszip -i F.laz -o F.las, or pdal translate F.laz F.las";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string fixedString(const uint8_t* p, size_t n) {
  size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

std::string vlrName(size_t i, const Vlr& v) {
  return "VLR " + std::to_string(i) + " ('" + v.userId + "' " + std::to_string(v.recordId) + ")";
}

size_t requiredHeaderSize(int minor) {
  return minor <= 2 ? 227 : minor == 3 ? 235 : 375;
}

void readFixedFields(const uint8_t* b, size_t have, Header& h) {
  h.fileSourceId = get<uint16_t>(b + 4);
  h.globalEncoding = get<uint16_t>(b + 6);
  h.versionMajor = b[24];
  h.versionMinor = b[25];
  h.systemId = fixedString(b + 26, 32);
  h.software = fixedString(b + 58, 32);
  h.creationDay = get<uint16_t>(b + 90);
  h.creationYear = get<uint16_t>(b + 92);
  h.headerSize = get<uint16_t>(b + 94);
  h.pointDataOffset = get<uint32_t>(b + 96);
  h.vlrCount = get<uint32_t>(b + 100);
  h.pointFormatByte = b[104];
  h.recordLength = get<uint16_t>(b + 105);
  h.legacyPointCount = get<uint32_t>(b + 107);
  for (int r = 0; r < 5; ++r) h.pointsByReturn[r] = get<uint32_t>(b + 111 + 4 * r);
  for (int k = 0; k < 3; ++k) {
    h.scale[k] = get<double>(b + 131 + 8 * k);
    h.offset[k] = get<double>(b + 155 + 8 * k);
    h.max[k] = get<double>(b + 179 + 16 * k);
    h.min[k] = get<double>(b + 187 + 16 * k);
  }
  h.pointCount = h.legacyPointCount;
  if (h.versionMinor >= 3 && have >= 235) h.waveformStart = get<uint64_t>(b + 227);
  if (h.versionMinor >= 4 && have >= 375) {
    h.evlrStart = get<uint64_t>(b + 235);
    h.evlrCount = get<uint32_t>(b + 243);
    const uint64_t count64 = get<uint64_t>(b + 247);
    // The 64-bit count is authoritative in 1.4; a few writers leave it 0 and fill only the legacy one.
    if (count64 != 0 || h.legacyPointCount == 0) h.pointCount = count64;
    for (int r = 0; r < 15; ++r) h.pointsByReturn[r] = get<uint64_t>(b + 255 + 8 * r);
  }
}

void checkFixedFields(const Header& h, const std::string& path) {
  const std::string ver = std::to_string(h.versionMajor) + "." + std::to_string(h.versionMinor);
  if (h.versionMajor != 1 || h.versionMinor > 4)
    throwInput(path, "unsupported LAS version " + ver, "cropcloud reads LAS 1.0 to 1.4");
  const size_t need = requiredHeaderSize(h.versionMinor);
  if (h.headerSize < need)
    throwInput(path,
               "header size " + std::to_string(h.headerSize) + " is smaller than the " + std::to_string(need) +
                   " bytes LAS " + ver + " needs",
               "the file is corrupt");
  if (h.headerSize > h.fileSize)
    throwInput(path,
               "header size " + std::to_string(h.headerSize) + " is past the end of the " + std::to_string(h.fileSize) +
                   "-byte file",
               "the file is truncated");
  if (h.pointDataOffset < h.headerSize)
    throwInput(path,
               "point-data offset " + std::to_string(h.pointDataOffset) + " lies inside the " +
                   std::to_string(h.headerSize) + "-byte header",
               "the file is corrupt");
  if (h.pointDataOffset > h.fileSize)
    throwInput(path,
               "point-data offset " + std::to_string(h.pointDataOffset) + " is past the end of the " +
                   std::to_string(h.fileSize) + "-byte file",
               "the file is truncated");
  const int fmt = h.pointFormatByte & 0x3F;
  if (fmt > 10)
    throwInput(path, "unknown point format " + std::to_string(fmt), "LAS 1.4 defines point formats 0 to 10");
  static const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(h.scale[k]) || h.scale[k] == 0.0)
      throwInput(path,
                 std::string(axis[k]) + " scale factor is " + num(h.scale[k]) +
                     ", it must be a finite non-zero number",
                 "the header is corrupt");
    if (!std::isfinite(h.offset[k]))
      throwInput(path, std::string(axis[k]) + " offset is " + num(h.offset[k]) + ", not a finite number",
                 "the header is corrupt");
  }
}

void readVlrs(Source& src, Header& h, const std::string& path) {
  uint64_t pos = h.headerSize;
  // Each VLR takes at least its 54-byte header, so the count itself can be checked before looping.
  if (h.vlrCount > (h.pointDataOffset - h.headerSize) / kVlrHeader)
    throwInput(path,
               "header claims " + std::to_string(h.vlrCount) + " VLRs but only " +
                   std::to_string(h.pointDataOffset - h.headerSize) + " bytes lie before the point data",
               "the file is corrupt");
  h.vlrs.reserve(h.vlrCount);
  for (uint32_t i = 0; i < h.vlrCount; ++i) {
    uint8_t b[kVlrHeader];
    src.read(pos, kVlrHeader, b);
    Vlr v;
    v.userId = fixedString(b + 2, 16);
    v.recordId = get<uint16_t>(b + 18);
    v.payloadLength = get<uint16_t>(b + 20);
    v.description = fixedString(b + 22, 32);
    v.payloadOffset = pos + kVlrHeader;
    const uint64_t end = v.payloadOffset + v.payloadLength;
    if (end > h.fileSize)
      throwInput(path,
                 vlrName(i, v) + " claims " + std::to_string(v.payloadLength) + " bytes, ending at byte " +
                     std::to_string(end) + " past the end of the " + std::to_string(h.fileSize) + "-byte file",
                 "the file is truncated");
    if (end > h.pointDataOffset)
      throwInput(path,
                 vlrName(i, v) + " ends at byte " + std::to_string(end) + ", past the point-data offset " +
                     std::to_string(h.pointDataOffset),
                 "the file is corrupt");
    v.data.resize(v.payloadLength);
    if (v.payloadLength) src.read(v.payloadOffset, v.payloadLength, v.data.data());
    pos = end;
    h.vlrs.push_back(std::move(v));
  }
}

bool keepEvlrPayload(const Vlr& v) {
  return v.userId == "LASF_Projection" || v.userId == "LASF_Spec";
}

void readEvlrs(Source& src, Header& h, const std::string& path) {
  if (h.versionMinor < 4 || h.evlrCount == 0) return;
  if (h.evlrStart < h.pointDataOffset || h.evlrStart > h.fileSize || h.fileSize - h.evlrStart < kEvlrHeader)
    throwInput(path,
               "first EVLR offset " + std::to_string(h.evlrStart) + " is not between the point-data offset " +
                   std::to_string(h.pointDataOffset) + " and the end of the " + std::to_string(h.fileSize) +
                   "-byte file",
               "the file is truncated or corrupt");
  if (h.evlrCount > (h.fileSize - h.evlrStart) / kEvlrHeader)
    throwInput(path,
               "header claims " + std::to_string(h.evlrCount) + " EVLRs but only " +
                   std::to_string(h.fileSize - h.evlrStart) + " bytes follow the first one's offset",
               "the file is truncated");
  uint64_t pos = h.evlrStart;
  for (uint32_t i = 0; i < h.evlrCount; ++i) {
    if (h.fileSize - pos < kEvlrHeader)
      throwInput(path,
                 "EVLR " + std::to_string(i) + " starts at byte " + std::to_string(pos) +
                     ", too close to the end of the " + std::to_string(h.fileSize) + "-byte file",
                 "the file is truncated");
    uint8_t b[kEvlrHeader];
    src.read(pos, kEvlrHeader, b);
    Vlr v;
    v.extended = true;
    v.userId = fixedString(b + 2, 16);
    v.recordId = get<uint16_t>(b + 18);
    v.payloadLength = get<uint64_t>(b + 20);
    v.description = fixedString(b + 28, 32);
    v.payloadOffset = pos + kEvlrHeader;
    if (v.payloadLength > h.fileSize - v.payloadOffset)
      throwInput(path,
                 "E" + vlrName(i, v) + " claims " + std::to_string(v.payloadLength) + " bytes from byte " +
                     std::to_string(v.payloadOffset) + ", past the end of the " + std::to_string(h.fileSize) +
                     "-byte file",
                 "the file is truncated");
    if (keepEvlrPayload(v) && v.payloadLength) {
      v.data.resize(v.payloadLength);
      src.read(v.payloadOffset, v.payloadLength, v.data.data());
    }
    pos = v.payloadOffset + v.payloadLength;
    h.vlrs.push_back(std::move(v));
  }
}

size_t baseTypeSize(int base) {
  static const size_t sizes[11] = {0, 1, 1, 2, 2, 4, 4, 8, 8, 4, 8};
  return sizes[base];
}

void parseExtraBytes(const Vlr& v, Header& h, const std::string& path) {
  size_t pos = h.layout.minimumLength;
  const size_t n = v.data.size() / kDescriptorSize;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* d = v.data.data() + i * kDescriptorSize;
    const int type = d[2];
    const int options = d[3];
    std::string name = fixedString(d + 4, 32);
    if (name.empty()) name = "extra" + std::to_string(i);
    // Type 0 is undocumented bytes whose count is in the options field: skipped, not decoded.
    if (type == 0) {
      pos += static_cast<size_t>(options);
      continue;
    }
    // Types past 30 are not defined; their size is unknown, so the remaining bytes are skipped.
    if (type > 30) return;
    const int base = (type - 1) % 10 + 1;
    const int dim = 1 + (type - 1) / 10;
    const size_t bytes = baseTypeSize(base) * static_cast<size_t>(dim);
    if (pos + bytes > h.recordLength)
      throwInput(path,
                 "extra-bytes descriptor " + std::to_string(i) + " ('" + name + "') needs record bytes " +
                     std::to_string(pos) + ".." + std::to_string(pos + bytes) + " but records are " +
                     std::to_string(h.recordLength) + " bytes long",
                 "the extra-bytes VLR is corrupt");
    for (int k = 0; k < dim; ++k) {
      ExtraField f;
      f.name = dim > 1 ? name + "[" + std::to_string(k) + "]" : name;
      f.dataType = base;
      f.offsetInRecord = pos + baseTypeSize(base) * static_cast<size_t>(k);
      if (options & 8) f.scale = get<double>(d + 112 + 8 * k);
      if (options & 16) f.offset = get<double>(d + 136 + 8 * k);
      if (!std::isfinite(f.scale) || f.scale == 0.0 || !std::isfinite(f.offset))
        throwInput(path,
                   "extra-bytes field '" + f.name + "' has scale " + num(f.scale) + " and offset " +
                       num(f.offset),
                   "the extra-bytes VLR is corrupt");
      h.layout.extra.push_back(f);
    }
    pos += bytes;
  }
}

std::string payloadText(const Vlr& v) {
  return fixedString(v.data.data(), v.data.size());
}

std::string describeCrs(const Header& h) {
  const Vlr *wkt = nullptr, *keys = nullptr, *ascii = nullptr;
  for (const auto& v : h.vlrs) {
    if (v.userId != "LASF_Projection" || v.data.empty()) continue;
    if (v.recordId == 2112 && !wkt) wkt = &v;
    if (v.recordId == 34735 && !keys) keys = &v;
    if (v.recordId == 34737 && !ascii) ascii = &v;
  }
  if (wkt) {
    std::string text = payloadText(*wkt);
    if (!text.empty()) return text;
  }
  if (!keys || keys->data.size() < 8) return {};
  const uint8_t* k = keys->data.data();
  const size_t available = (keys->data.size() - 8) / 8;
  const size_t count = std::min<size_t>(get<uint16_t>(k + 6), available);
  int projected = 0, geographic = 0, linearUnit = 0;
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* e = k + 8 + 8 * i;
    const uint16_t id = get<uint16_t>(e), location = get<uint16_t>(e + 2), value = get<uint16_t>(e + 6);
    // 32767 means "user-defined": no EPSG code to report.
    if (location != 0 || value == 0 || value == 32767) continue;
    if (id == 3072) projected = value;
    if (id == 2048) geographic = value;
    if (id == 3076) linearUnit = value;
  }
  const int code = projected ? projected : geographic;
  std::string text = code ? "EPSG:" + std::to_string(code) : std::string();
  const std::string params = ascii ? payloadText(*ascii) : std::string();
  if (!params.empty()) text += text.empty() ? params : "; " + params;
  // Feet are common in US LiDAR and an EPSG code alone does not say so to a reader without the EPSG database.
  bool known = false;
  const LengthUnit unit = lengthUnitOfEpsg(linearUnit, known);
  if (known && unit.metres != 1) text += (text.empty() ? "" : "; ") + linearUnitTag(unit);
  return text;
}

}  // namespace

size_t formatMinimumLength(int pointFormat) {
  static const size_t lengths[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  return pointFormat >= 0 && pointFormat <= 10 ? lengths[pointFormat] : 0;
}

RecordLayout recordLayout(int pointFormat, uint16_t recordLength, const std::string& path) {
  RecordLayout L;
  L.pointFormat = pointFormat;
  L.minimumLength = formatMinimumLength(pointFormat);
  if (L.minimumLength == 0)
    throwInput(path, "unknown point format " + std::to_string(pointFormat), "LAS 1.4 defines point formats 0 to 10");
  if (recordLength < L.minimumLength)
    throwInput(path,
               "point record length " + std::to_string(recordLength) + " is shorter than the " +
                   std::to_string(L.minimumLength) + " bytes point format " + std::to_string(pointFormat) + " needs",
               "the header is corrupt");
  L.extended = pointFormat >= 6;
  switch (pointFormat) {
    case 1:
    case 4: L.gpsOffset = 20; break;
    case 2: L.rgbOffset = 20; break;
    case 3:
    case 5: L.gpsOffset = 20, L.rgbOffset = 28; break;
    case 6:
    case 9: L.gpsOffset = 22; break;
    case 7:
    case 8:
    case 10: L.gpsOffset = 22, L.rgbOffset = 30; break;
    default: break;
  }
  return L;
}

Header parseHeader(Source& src, const std::string& path) {
  Header h;
  h.fileSize = src.size();
  if (h.fileSize == 0) throwInput(path, "the file is empty (0 bytes)", "expected a LAS file");
  uint8_t b[375] = {};
  const size_t have = static_cast<size_t>(std::min<uint64_t>(h.fileSize, sizeof b));
  src.read(0, have, b);
  if (have < 4 || std::memcmp(b, "LASF", 4) != 0)
    throwInput(path, "not a LAS file: it does not start with the signature 'LASF'", "is it another format?");
  if (have < 227)
    throwInput(path, "the file is " + std::to_string(h.fileSize) + " bytes, shorter than a LAS header (227 bytes)",
               "the file is truncated");
  readFixedFields(b, have, h);
  checkFixedFields(h, path);
  readVlrs(src, h, path);
  readEvlrs(src, h, path);

  const int fmt = h.pointFormatByte & 0x3F;
  h.compressed = (h.pointFormatByte & 0xC0) != 0;
  for (const auto& v : h.vlrs)
    if (v.userId == "laszip encoded" && v.recordId == 22204) h.compressed = true;

  h.layout = recordLayout(fmt, h.recordLength, path);
  for (const auto& v : h.vlrs)
    if (v.userId == "LASF_Spec" && v.recordId == 4) {
      parseExtraBytes(v, h, path);
      break;
    }
  h.crs = describeCrs(h);

  if (!h.compressed) {
    const uint64_t end = h.evlrCount > 0 && h.versionMinor >= 4 ? h.evlrStart : h.fileSize;
    const uint64_t available = end - h.pointDataOffset;
    if (h.pointCount > available / h.recordLength)
      throwInput(path,
                 "header claims " + std::to_string(h.pointCount) + " points of " + std::to_string(h.recordLength) +
                     " bytes but only " + std::to_string(available) + " bytes of point data follow offset " +
                     std::to_string(h.pointDataOffset),
                 "the file is truncated or its header is wrong");
  }
  return h;
}

std::string lazHint() {
  return kLazHint;
}

}  // namespace cc::las
