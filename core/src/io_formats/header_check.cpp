#include "io_formats/header_check.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cropcloud/error.h"

namespace cc::formats {
namespace {

constexpr size_t kMaxHeaderBytes = 1 << 20;
using u128 = unsigned __int128;

struct Head {
  std::string text;  // the first bytes of the file, at most kMaxHeaderBytes
  uint64_t fileSize = 0;
};

Head readHead(const std::string& path) {
  Head h;
  std::error_code ec;
  h.fileSize = std::filesystem::file_size(path, ec);
  if (ec) throwInput(path, "cannot read: " + ec.message());
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throwInput(path, std::string("cannot open: ") + std::strerror(errno));
  h.text.resize(static_cast<size_t>(std::min<uint64_t>(h.fileSize, kMaxHeaderBytes)));
  const size_t got = std::fread(h.text.data(), 1, h.text.size(), f);
  std::fclose(f);
  h.text.resize(got);
  return h;
}

// Splits the header into lines; returns the offset just past the line for which stop() is true, or npos.
template <class Stop>
size_t scanLines(const std::string& text, Stop stop) {
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return std::string::npos;
    std::string line = text.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = nl + 1;
    if (stop(line)) return pos;
  }
  return std::string::npos;
}

bool parseCount(const std::string& s, uint64_t& v) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19) return false;
  v = std::stoull(s);
  return true;
}

std::string bytes(u128 n) {
  // Claims can exceed 64 bits once multiplied by the record size.
  if (n > UINT64_MAX) return "more than 2^64 bytes";
  return std::to_string(static_cast<uint64_t>(n)) + " bytes";
}

[[noreturn]] void tooShort(const std::string& path, uint64_t points, const char* what, u128 need, uint64_t have) {
  throwInput(path,
             "the header declares " + std::to_string(points) + " " + what + " (" + bytes(need) + ") but only " +
                 std::to_string(have) + " bytes follow it",
             "the file is truncated or its header is wrong");
}

}  // namespace

void checkPcdHeader(const std::string& path) {
  const Head h = readHead(path);
  std::vector<std::string> fields, sizes, types, counts;
  uint64_t width = 0, height = 1, points = 0;
  bool havePoints = false, haveWidth = false;
  std::string data;
  auto words = [](std::istringstream& in) {
    std::vector<std::string> w;
    for (std::string s; in >> s;) w.push_back(s);
    return w;
  };
  const size_t bodyAt = scanLines(h.text, [&](const std::string& line) {
    std::istringstream in(line);
    std::string key;
    if (!(in >> key) || key[0] == '#') return false;
    std::vector<std::string> rest = words(in);
    auto one = [&](uint64_t& v) {
      if (rest.size() != 1 || !parseCount(rest[0], v)) throwInput(path, "bad PCD header line '" + line + "'");
    };
    if (key == "FIELDS" || key == "COLUMNS")
      fields = rest;
    else if (key == "SIZE")
      sizes = rest;
    else if (key == "TYPE")
      types = rest;
    else if (key == "COUNT")
      counts = rest;
    else if (key == "WIDTH")
      one(width), haveWidth = true;
    else if (key == "HEIGHT")
      one(height);
    else if (key == "POINTS")
      one(points), havePoints = true;
    else if (key == "DATA") {
      data = rest.empty() ? "" : rest[0];
      return true;
    }
    return false;
  });
  if (bodyAt == std::string::npos) throwInput(path, "not a PCD file: no DATA line in its header");
  if (fields.empty()) throwInput(path, "the PCD header has no FIELDS line");
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size()))
    throwInput(path,
               "the PCD header lists " + std::to_string(fields.size()) + " fields but SIZE/TYPE/COUNT do not match");
  if (!haveWidth) throwInput(path, "the PCD header has no WIDTH");
  if (!havePoints) points = width * height;
  if (static_cast<u128>(width) * height != points)
    throwInput(path, "the PCD header says POINTS " + std::to_string(points) + " but WIDTH x HEIGHT is " +
                         std::to_string(width) + " x " + std::to_string(height));
  uint64_t step = 0, values = 0;
  for (size_t i = 0; i < fields.size(); ++i) {
    uint64_t size = 0, count = 1;
    if (!parseCount(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      throwInput(path, "field '" + fields[i] + "' has an invalid SIZE '" + sizes[i] + "'");
    if (types[i] != "F" && types[i] != "U" && types[i] != "I")
      throwInput(path, "field '" + fields[i] + "' has an invalid TYPE '" + types[i] + "'");
    if (!counts.empty() && (!parseCount(counts[i], count) || count == 0 || count > 100000))
      throwInput(path, "field '" + fields[i] + "' has an invalid COUNT '" + counts[i] + "'");
    step += size * count;
    values += count;
  }
  const uint64_t have = h.fileSize - bodyAt;
  if (data == "binary") {
    const u128 need = static_cast<u128>(points) * step;
    if (need > have) tooShort(path, points, "points", need, have);
  } else if (data == "binary_compressed") {
    if (points == 0) return;
    uint32_t sz[2] = {0, 0};
    if (have < 8 || h.text.size() < bodyAt + 8) tooShort(path, points, "points", 8, have);
    std::memcpy(sz, h.text.data() + bodyAt, 8);
    if (sz[0] > have - 8) tooShort(path, points, "points, compressed", sz[0], have - 8);
    if (static_cast<u128>(points) * step != sz[1])
      throwInput(path, "the header declares " + std::to_string(points) + " points but the compressed block holds " +
                           std::to_string(sz[1]) + " bytes, not " + bytes(static_cast<u128>(points) * step));
    // LZF cannot expand by much more than 100x; a larger claim is a lie that would make PCL allocate blindly.
    if (static_cast<u128>(sz[0]) * 128 + 4096 < sz[1]) tooShort(path, points, "points, compressed", sz[1] / 128, sz[0]);
  } else if (data == "ascii") {
    // Every value needs at least a digit and a separator.
    const u128 need = static_cast<u128>(points) * values * 2;
    if (need > static_cast<u128>(have) + 1) tooShort(path, points, "points as text", need, have);
  } else {
    throwInput(path, "unknown PCD DATA type '" + data + "'", "expected ascii, binary or binary_compressed");
  }
}

void checkPlyHeader(const std::string& path) {
  const Head h = readHead(path);
  if (h.text.compare(0, 3, "ply") != 0) throwInput(path, "not a PLY file: it does not start with 'ply'");
  struct Element {
    std::string name;
    uint64_t count = 0;
    uint64_t minBytes = 0;  // per element: fixed properties plus the count field of each list
    uint64_t properties = 0;
  };
  std::vector<Element> elements;
  std::string format;
  auto typeSize = [&](const std::string& t) -> uint64_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    throwInput(path, "unknown PLY property type '" + t + "'");
  };
  size_t lineNo = 0;
  const size_t bodyAt = scanLines(h.text, [&](const std::string& line) {
    ++lineNo;
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "end_header") return true;
    if (key == "format") {
      in >> format;
    } else if (key == "element") {
      Element e;
      std::string count;
      in >> e.name >> count;
      if (!parseCount(count, e.count))
        throwInput(path, "PLY header line " + std::to_string(lineNo) + ": bad element count '" + count + "'");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throwInput(path, "PLY header line " + std::to_string(lineNo) + ": property before element");
      std::string type;
      in >> type;
      if (type == "list") {
        std::string countType, itemType;
        in >> countType >> itemType;
        elements.back().minBytes += typeSize(countType);
        typeSize(itemType);
      } else {
        elements.back().minBytes += typeSize(type);
      }
      ++elements.back().properties;
    }
    return false;
  });
  if (bodyAt == std::string::npos) throwInput(path, "the PLY header has no end_header line");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throwInput(path, "unknown PLY format '" + format + "'");
  bool vertex = false;
  u128 need = 0;
  uint64_t vertices = 0;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = true, vertices = e.count;
    need += static_cast<u128>(e.count) * (format == "ascii" ? 2 * e.properties : e.minBytes);
  }
  if (!vertex) throwInput(path, "the PLY file has no vertex element");
  const uint64_t have = h.fileSize - bodyAt;
  if (need > static_cast<u128>(have) + 1) tooShort(path, vertices, "vertices", need, have);
}

}  // namespace cc::formats
