// CSV writer: a header row "x,y,z,..." then one row per point, coordinates in the original frame. Each coordinate
// is printed with the fewest decimals (3 to 9) that read back to exactly the float cropcloud holds, so LAS-born
// millimetre data prints as 500123.456 and nothing is lost at UTM sizes; other values use the shortest text that
// round-trips (std::to_chars). The columns are named as readAscii() recognises them, so a CSV reads back whole.
#include <charconv>
#include <string>
#include <vector>

#include "cropcloud/io.h"
#include "io_formats/file_out.h"

namespace cc {
namespace {

constexpr size_t kMaxField = 64;

char* putCoordinate(char* p, float local, double offset) {
  const double v = static_cast<double>(local) + offset;
  for (int decimals = 3; decimals <= 9; ++decimals) {
    const auto r = std::to_chars(p, p + kMaxField, v, std::chars_format::fixed, decimals);
    if (r.ec != std::errc()) break;
    double back = 0;
    std::from_chars(p, r.ptr, back);
    if (static_cast<float>(back - offset) == local) return r.ptr;
  }
  return std::to_chars(p, p + kMaxField, v).ptr;
}

char* putDouble(char* p, double v) {
  return std::to_chars(p, p + kMaxField, v).ptr;
}
char* putInt(char* p, unsigned v) {
  return std::to_chars(p, p + kMaxField, v).ptr;
}

std::string columnName(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = '_';
  return s;
}

}  // namespace

void writeCsv(const Map& m, const std::string& path, Progress& progress) {
  m.validate();
  bool rgb8 = true;
  for (const auto& c : m.rgb) rgb8 = rgb8 && c[0] % 257 == 0 && c[1] % 257 == 0 && c[2] % 257 == 0;
  const unsigned rgbDivisor = rgb8 ? 257 : 1;

  std::string header = "x,y,z";
  if (m.hasIntensity()) header += ",intensity";
  if (m.hasClassification()) header += ",classification";
  if (m.hasReturns()) header += ",return_number";
  if (!m.numberOfReturns.empty()) header += ",number_of_returns";
  if (m.hasRgb()) header += ",red,green,blue";
  if (m.hasGpsTime()) header += ",gps_time";
  for (const auto& e : m.extra) header += "," + columnName(e.name);
  header += "\n";

  const size_t maxLine = (12 + m.extra.size()) * (kMaxField + 1);
  writeAtomically(path, [&](const std::string& tmp) {
    formats::OutFile out(tmp, path);
    out.write(header);
    std::vector<char> buf((1 << 20) + maxLine);
    char* p = buf.data();
    for (size_t i = 0; i < m.size(); ++i) {
      if ((i & 0xFFFF) == 0) progress.check(static_cast<double>(i) / static_cast<double>(m.size()), "writing points");
      for (int k = 0; k < 3; ++k) {
        if (k) *p++ = ',';
        p = putCoordinate(p, m.points[i][k], m.offset[k]);
      }
      if (m.hasIntensity()) *p++ = ',', p = putInt(p, m.intensity[i]);
      if (m.hasClassification()) *p++ = ',', p = putInt(p, m.classification[i]);
      if (m.hasReturns()) *p++ = ',', p = putInt(p, m.returnNumber[i]);
      if (!m.numberOfReturns.empty()) *p++ = ',', p = putInt(p, m.numberOfReturns[i]);
      if (m.hasRgb())
        for (int k = 0; k < 3; ++k) *p++ = ',', p = putInt(p, m.rgb[i][k] / rgbDivisor);
      if (m.hasGpsTime()) *p++ = ',', p = putDouble(p, m.gpsTime[i]);
      for (const auto& e : m.extra) *p++ = ',', p = putDouble(p, e.values[i]);
      *p++ = '\n';
      if (static_cast<size_t>(p - buf.data()) >= (1u << 20)) {
        out.write(buf.data(), static_cast<size_t>(p - buf.data()));
        p = buf.data();
      }
    }
    out.write(buf.data(), static_cast<size_t>(p - buf.data()));
    out.close();
  });
}

}  // namespace cc
