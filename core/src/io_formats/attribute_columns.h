// Turning named per-point columns (an ASCII header, PCD fields, PLY properties) into Map attributes. Shared by the
// ASCII reader and the PCL-backed PCD/PLY readers so a column means the same thing in every format. Header-only
// and free of PCL, because the ASCII fuzz target compiles ascii_reader.cpp on its own.
#pragma once
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cropcloud/map.h"

namespace cc::formats {

enum class Role { X, Y, Z, Intensity, Classification, ReturnNumber, NumberOfReturns, GpsTime, Red, Green, Blue, Extra };

inline std::string lowerCase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// Case-insensitive; CloudCompare's "scalar_" prefix and "//" header marker are ignored.
inline Role roleForName(std::string_view raw) {
  std::string n = lowerCase(raw);
  if (n.rfind("//", 0) == 0) n.erase(0, 2);
  if (n.rfind("scalar_", 0) == 0) n.erase(0, 7);
  if (n == "x" || n == "easting") return Role::X;
  if (n == "y" || n == "northing") return Role::Y;
  if (n == "z" || n == "elevation") return Role::Z;
  if (n == "intensity" || n == "i" || n == "int") return Role::Intensity;
  if (n == "classification" || n == "class" || n == "label") return Role::Classification;
  if (n == "return_number" || n == "returnnumber") return Role::ReturnNumber;
  if (n == "number_of_returns" || n == "numberofreturns") return Role::NumberOfReturns;
  if (n == "gps_time" || n == "gpstime" || n == "time") return Role::GpsTime;
  if (n == "r" || n == "red") return Role::Red;
  if (n == "g" || n == "green") return Role::Green;
  if (n == "b" || n == "blue") return Role::Blue;
  return Role::Extra;
}

// One column of values for the points that were kept (NaN/Inf rows already removed).
struct Column {
  std::string name;
  Role role = Role::Extra;
  std::vector<double> values;
  int storedBits = 0;  // 8 or 16 when the file declares an unsigned integer type of that width; 0 if unknown
};

inline bool allIntegersIn(const std::vector<double>& v, double lo, double hi) {
  for (double x : v)
    if (!(x >= lo && x <= hi) || x != std::floor(x)) return false;
  return true;
}

template <class T>
inline std::vector<T> narrowed(const std::vector<double>& v) {
  std::vector<T> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = static_cast<T>(v[i]);
  return out;
}

// Colour depth: declared 8-bit, or all integers 0..255 with no declared width, is scaled by 257 (255 -> 65535, and
// >> 8 gives the 8-bit value back, whichever of the two LAS conventions a reader uses); integers up to 65535 are
// kept as 16-bit; values all within 0..1 are taken as normalised. Returns false when the channels fit none of these.
inline bool colourTo16Bit(const Column& r, const Column& g, const Column& b,
                          std::vector<std::array<uint16_t, 3>>& out) {
  const Column* ch[3] = {&r, &g, &b};
  double scale = 0;
  const bool declared8 = r.storedBits == 8 && g.storedBits == 8 && b.storedBits == 8;
  const bool declared16 = r.storedBits == 16 && g.storedBits == 16 && b.storedBits == 16;
  auto all = [&](auto pred) { return pred(r.values) && pred(g.values) && pred(b.values); };
  if (declared8 || (!declared16 && all([](const auto& v) { return allIntegersIn(v, 0, 255); })))
    scale = 257;
  else if (all([](const auto& v) { return allIntegersIn(v, 0, 65535); }))
    scale = 1;
  else if (all([](const auto& v) {
             return std::all_of(v.begin(), v.end(), [](double x) { return x >= 0 && x <= 1; });
           }))
    scale = 65535;
  else
    return false;
  const size_t n = r.values.size();
  out.resize(n);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) out[i][k] = static_cast<uint16_t>(std::lround(ch[k]->values[i] * scale));
  return true;
}

// Moves the columns into m. A column whose values do not fit its attribute (a fractional "intensity", a class of
// 300) is kept under its own name in Map::extra rather than rounded or clipped.
inline void storeColumns(Map& m, std::vector<Column>&& cols) {
  auto asExtra = [&m](Column& c) { m.extra.push_back({c.name, std::move(c.values)}); };
  Column* rgb[3] = {nullptr, nullptr, nullptr};
  for (auto& c : cols) {
    switch (c.role) {
      case Role::Intensity:
        if (m.intensity.empty() && allIntegersIn(c.values, 0, 65535))
          m.intensity = narrowed<uint16_t>(c.values);
        else
          asExtra(c);
        break;
      case Role::Classification:
        if (m.classification.empty() && allIntegersIn(c.values, 0, 255))
          m.classification = narrowed<uint8_t>(c.values);
        else
          asExtra(c);
        break;
      case Role::ReturnNumber:
        if (m.returnNumber.empty() && allIntegersIn(c.values, 0, 255))
          m.returnNumber = narrowed<uint8_t>(c.values);
        else
          asExtra(c);
        break;
      case Role::NumberOfReturns:
        if (m.numberOfReturns.empty() && allIntegersIn(c.values, 0, 255))
          m.numberOfReturns = narrowed<uint8_t>(c.values);
        else
          asExtra(c);
        break;
      case Role::GpsTime:
        if (m.gpsTime.empty())
          m.gpsTime = std::move(c.values);
        else
          asExtra(c);
        break;
      case Role::Red:
      case Role::Green:
      case Role::Blue: {
        Column*& slot = rgb[static_cast<int>(c.role) - static_cast<int>(Role::Red)];
        if (slot == nullptr)
          slot = &c;
        else
          asExtra(c);
        break;
      }
      default: asExtra(c);
    }
  }
  const bool colour = rgb[0] && rgb[1] && rgb[2] && m.rgb.empty() && colourTo16Bit(*rgb[0], *rgb[1], *rgb[2], m.rgb);
  if (!colour)
    for (Column* c : rgb)
      if (c) asExtra(*c);
  // A number of returns without return numbers cannot be reported by Map::attributeNames; keep it visible.
  if (m.returnNumber.empty() && !m.numberOfReturns.empty()) {
    std::vector<double> v(m.numberOfReturns.begin(), m.numberOfReturns.end());
    m.numberOfReturns.clear();
    m.extra.push_back({"number_of_returns", std::move(v)});
  }
}

}  // namespace cc::formats
