#include <cstring>

#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/laz_decoder.h"

namespace cc {

namespace {

const char* itemName(LazItemType t) {
  switch (t) {
    case LazItemType::Byte: return "BYTE";
    case LazItemType::Point10: return "POINT10";
    case LazItemType::GpsTime11: return "GPSTIME11";
    case LazItemType::Rgb12: return "RGB12";
    case LazItemType::Wavepacket13: return "WAVEPACKET13";
    case LazItemType::Point14: return "POINT14";
    case LazItemType::Rgb14: return "RGB14";
    case LazItemType::RgbNir14: return "RGBNIR14";
    case LazItemType::Wavepacket14: return "WAVEPACKET14";
    case LazItemType::Byte14: return "BYTE14";
  }
  return "?";
}

// Fixed record sizes of the typed items; 0 for the byte items, whose size is the extra-bytes count.
int fixedSize(LazItemType t) {
  switch (t) {
    case LazItemType::Point10: return 20;
    case LazItemType::GpsTime11: return 8;
    case LazItemType::Rgb12: case LazItemType::Rgb14: return 6;
    case LazItemType::RgbNir14: return 8;
    case LazItemType::Wavepacket13: case LazItemType::Wavepacket14: return 29;
    case LazItemType::Point14: return 30;
    default: return 0;
  }
}

bool knownType(uint16_t t) { return t <= 14 && (t == 0 || t >= 6); }

bool pointwiseFamily(LazItemType t) {
  return t == LazItemType::Byte || t == LazItemType::Point10 || t == LazItemType::GpsTime11 ||
         t == LazItemType::Rgb12 || t == LazItemType::Wavepacket13;
}

}  // namespace

size_t LazInfo::recordLength() const {
  size_t n = 0;
  for (const auto& it : items) n += it.size;
  return n;
}

std::string LazInfo::describe() const {
  static const char* names[] = {"none", "pointwise", "pointwise chunked", "layered chunked"};
  std::string s = std::string(compressor < 4 ? names[compressor] : "?") + " (" + std::to_string(compressor) + ")";
  s += variableChunks() ? ", variable chunks" : ", chunk " + std::to_string(chunkSize);
  s += ":";
  for (size_t i = 0; i < items.size(); ++i) {
    s += (i ? ", " : " ") + std::string(itemName(items[i].type));
    if (items[i].type == LazItemType::Byte || items[i].type == LazItemType::Byte14)
      s += "(" + std::to_string(items[i].size) + ")";
    s += " v" + std::to_string(items[i].version);
  }
  return s;
}

bool isLazVlr(const char userId[16], uint16_t recordId) {
  char id[17] = {};
  std::memcpy(id, userId, 16);
  return recordId == 22204 && std::strcmp(id, "laszip encoded") == 0;
}

LazInfo parseLazVlr(const uint8_t* d, size_t size, const std::string& file) {
  const std::string hint = "the LASzip VLR (record 22204) is damaged or from an unsupported LASzip version";
  if (size < 34) throwInput(file, "LASzip VLR is " + std::to_string(size) + " bytes, needs at least 34", hint);
  LazInfo info;
  info.compressor = laz::loadU16(d);
  info.coder = laz::loadU16(d + 2);
  info.versionMajor = d[4];
  info.versionMinor = d[5];
  info.versionRevision = laz::loadU16(d + 6);
  info.options = laz::loadU32(d + 8);
  info.chunkSize = laz::loadU32(d + 12);
  info.specialEvlrCount = int64_t(laz::loadU64(d + 16));
  info.specialEvlrOffset = int64_t(laz::loadU64(d + 24));
  const uint16_t numItems = laz::loadU16(d + 32);
  if (size < 34 + size_t(numItems) * 6)
    throwInput(file, "LASzip VLR lists " + std::to_string(numItems) + " items but holds only " +
                         std::to_string((size - 34) / 6), hint);
  if (info.compressor < 1 || info.compressor > 3)
    throwInput(file, "unknown LASzip compressor " + std::to_string(info.compressor), hint);
  if (info.coder != 0) throwInput(file, "unknown LASzip coder " + std::to_string(info.coder), hint);
  if (numItems == 0) throwInput(file, "LASzip VLR lists no items", hint);
  if (info.compressor != 1 && info.chunkSize == 0) throwInput(file, "LASzip chunk size is 0", hint);

  for (uint16_t i = 0; i < numItems; ++i) {
    const uint8_t* p = d + 34 + size_t(i) * 6;
    const uint16_t type = laz::loadU16(p);
    LazItem it;
    it.size = laz::loadU16(p + 2);
    it.version = laz::loadU16(p + 4);
    if (!knownType(type)) throwInput(file, "unknown LASzip item type " + std::to_string(type), hint);
    it.type = LazItemType(type);
    const std::string what = std::string(itemName(it.type)) + " v" + std::to_string(it.version);
    const int fixed = fixedSize(it.type);
    if (fixed ? it.size != fixed : it.size == 0)
      throwInput(file, "LASzip item " + what + " has size " + std::to_string(it.size), hint);
    // Compressors 1 and 2 take the point10 family's version-1 or version-2 codecs (LASzip 1.x wrote version 1
    // items, chunked or not); compressor 3 the layered version 3.
    const bool family = info.compressor == 3 ? !pointwiseFamily(it.type) : pointwiseFamily(it.type);
    const bool versionOk = info.compressor == 3 ? it.version == 3 : it.version == 1 || it.version == 2;
    if (!family) throwInput(file, "LASzip item " + what + " does not belong to compressor " +
                                      std::to_string(info.compressor), hint);
    if (!versionOk)
      throwInput(file, "unsupported LASzip item version: " + what + " with compressor " +
                           std::to_string(info.compressor), hint);
    if (it.type == LazItemType::Wavepacket13 || it.type == LazItemType::Wavepacket14)
      throwInput(file, "LASzip wave packet items (point formats 4, 5, 9, 10) are not supported yet", hint);
    info.items.push_back(it);
  }
  const LazItemType first = info.items.front().type;
  if (first != (info.compressor == 3 ? LazItemType::Point14 : LazItemType::Point10))
    throwInput(file, std::string("LASzip items must start with ") + (info.compressor == 3 ? "POINT14" : "POINT10"),
               hint);
  for (size_t i = 1; i < info.items.size(); ++i)
    if (info.items[i].type == first) throwInput(file, "LASzip items repeat the point item", hint);
  return info;
}

}  // namespace cc
