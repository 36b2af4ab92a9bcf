// PCD (binary) and PLY (binary little-endian) writers. Both write one fixed-size record per point built from the
// same field list. x/y/z are written as doubles whenever a float could not hold the original coordinates to
// 1 mm (|coordinate| >= 16384 m, where a float's step reaches 2 mm), so UTM maps survive the trip; small local
// clouds stay float for the tools that expect PointXYZ. Colour is written 8-bit (the convention of both formats)
// when every value is an exact 8-bit level (a multiple of 257), otherwise as 16-bit channels so nothing is lost.
#include <algorithm>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_formats/file_out.h"

// Records are copied from memory as they are; the PLY header promises little-endian.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the PCD/PLY writers assume a little-endian host");

namespace cc {
namespace {

struct OutField {
  std::string name;
  char kind;  // 'F' float, 'U' unsigned
  int size;   // bytes
  // Writes this field of points [first, first + count) to dst, one record (stride bytes) apart.
  std::function<void(size_t first, size_t count, uint8_t* dst, size_t stride)> fill;
};

template <class T, class Get>
OutField field(std::string name, char kind, Get get) {
  return {std::move(name), kind, static_cast<int>(sizeof(T)),
          [get](size_t first, size_t count, uint8_t* dst, size_t stride) {
            for (size_t i = 0; i < count; ++i) {
              const T v = static_cast<T>(get(first + i));
              std::memcpy(dst + i * stride, &v, sizeof v);
            }
          }};
}

bool needsDoubleXyz(const Map& m) {
  const Bounds b = originalBounds(m);
  return b.valid && std::max(b.min.cwiseAbs().maxCoeff(), b.max.cwiseAbs().maxCoeff()) >= 16384.0;
}

bool rgbIsExact8Bit(const Map& m) {
  for (const auto& c : m.rgb)
    if (c[0] % 257 || c[1] % 257 || c[2] % 257) return false;
  return true;
}

// Field names must be single words in both headers.
std::string safeName(const std::string& name, size_t index) {
  std::string s = name;
  for (char& c : s)
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') c = '_';
  return s.empty() ? "extra_" + std::to_string(index) : s;
}

// packedRgb: PCD's single "rgb" field instead of three channels.
std::vector<OutField> recordLayout(const Map& m, bool packedRgb) {
  std::vector<OutField> f;
  const char* axes[3] = {"x", "y", "z"};
  const bool wide = needsDoubleXyz(m);
  for (int k = 0; k < 3; ++k) {
    auto original = [&m, k](size_t i) { return static_cast<double>(m.points[i][k]) + m.offset[k]; };
    f.push_back(wide ? field<double>(axes[k], 'F', original) : field<float>(axes[k], 'F', original));
  }
  if (m.hasIntensity()) f.push_back(field<uint16_t>("intensity", 'U', [&m](size_t i) { return m.intensity[i]; }));
  if (m.hasClassification())
    f.push_back(field<uint8_t>("classification", 'U', [&m](size_t i) { return m.classification[i]; }));
  if (m.hasReturns()) {
    f.push_back(field<uint8_t>("return_number", 'U', [&m](size_t i) { return m.returnNumber[i]; }));
    if (!m.numberOfReturns.empty())
      f.push_back(field<uint8_t>("number_of_returns", 'U', [&m](size_t i) { return m.numberOfReturns[i]; }));
  }
  if (m.hasRgb()) {
    const char* names[3] = {"red", "green", "blue"};
    if (!rgbIsExact8Bit(m)) {
      for (int k = 0; k < 3; ++k)
        f.push_back(field<uint16_t>(names[k], 'U', [&m, k](size_t i) { return m.rgb[i][k]; }));
    } else if (packedRgb) {
      // PCL's packed colour: 0x00RRGGBB stored in a float field.
      f.push_back({"rgb", 'F', 4, [&m](size_t first, size_t count, uint8_t* dst, size_t stride) {
                     for (size_t i = 0; i < count; ++i) {
                       const auto& c = m.rgb[first + i];
                       const uint32_t v = (uint32_t(c[0] / 257) << 16) | (uint32_t(c[1] / 257) << 8) | (c[2] / 257);
                       std::memcpy(dst + i * stride, &v, 4);
                     }
                   }});
    } else {
      for (int k = 0; k < 3; ++k)
        f.push_back(field<uint8_t>(names[k], 'U', [&m, k](size_t i) { return m.rgb[i][k] / 257; }));
    }
  }
  if (m.hasGpsTime()) f.push_back(field<double>("gps_time", 'F', [&m](size_t i) { return m.gpsTime[i]; }));
  for (size_t e = 0; e < m.extra.size(); ++e) {
    const auto* values = &m.extra[e].values;
    f.push_back(field<double>(safeName(m.extra[e].name, e), 'F', [values](size_t i) { return (*values)[i]; }));
  }
  return f;
}

size_t recordSize(const std::vector<OutField>& fields) {
  size_t s = 0;
  for (const auto& f : fields) s += static_cast<size_t>(f.size);
  return s;
}

void writeRecords(const Map& m, const std::vector<OutField>& fields, formats::OutFile& out, Progress& progress) {
  const size_t step = recordSize(fields);
  const size_t chunk = std::max<size_t>(1, (4u << 20) / step);
  std::vector<uint8_t> buf(chunk * step);
  for (size_t first = 0; first < m.size(); first += chunk) {
    progress.check(static_cast<double>(first) / static_cast<double>(m.size()), "writing points");
    const size_t count = std::min(chunk, m.size() - first);
    size_t off = 0;
    for (const auto& f : fields) {
      f.fill(first, count, buf.data() + off, step);
      off += static_cast<size_t>(f.size);
    }
    out.write(buf.data(), count * step);
  }
}

const char* plyType(const OutField& f) {
  if (f.kind == 'F') return f.size == 8 ? "double" : "float";
  return f.size == 1 ? "uchar" : "ushort";
}

}  // namespace

void writePcd(const Map& map, const std::string& path, Progress& progress) {
  map.validate();
  const std::vector<OutField> fields = recordLayout(map, true);
  std::string names, sizes, types, counts;
  for (const auto& f : fields) {
    names += " " + f.name;
    sizes += " " + std::to_string(f.size);
    types += std::string(" ") + f.kind;
    counts += " 1";
  }
  const std::string n = std::to_string(map.size());
  const std::string header = "# .PCD v0.7 - Point Cloud Data file format (written by cropcloud)\nVERSION 0.7\nFIELDS" +
                             names + "\nSIZE" + sizes + "\nTYPE" + types + "\nCOUNT" + counts + "\nWIDTH " + n +
                             "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  writeAtomically(path, [&](const std::string& tmp) {
    formats::OutFile out(tmp, path);
    out.write(header);
    writeRecords(map, fields, out, progress);
    out.close();
  });
}

void writePly(const Map& map, const std::string& path, Progress& progress) {
  map.validate();
  const std::vector<OutField> fields = recordLayout(map, false);
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by cropcloud\nelement vertex " +
                       std::to_string(map.size()) + "\n";
  for (const auto& f : fields) header += std::string("property ") + plyType(f) + " " + f.name + "\n";
  header += "end_header\n";
  writeAtomically(path, [&](const std::string& tmp) {
    formats::OutFile out(tmp, path);
    out.write(header);
    writeRecords(map, fields, out, progress);
    out.close();
  });
}

}  // namespace cc
