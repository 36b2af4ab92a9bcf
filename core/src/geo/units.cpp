#include "cropcloud/units.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "cropcloud/error.h"

namespace cc {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// A unit by the factor to metres a CRS gives it (WKT names vary: "foot", "Foot_US", "US survey foot").
LengthUnit byFactor(const std::string& name, double metres) {
  LengthUnit u;
  u.fromCrs = true;
  u.metres = metres;
  if (std::abs(metres - 1) < 1e-9) return u.name = "metre", u.symbol = "m", u;
  if (std::abs(metres - 0.3048) < 1e-9) return u.name = "foot", u.symbol = "ft", u;
  if (std::abs(metres - 1200.0 / 3937.0) < 1e-9) return u.name = "US survey foot", u.symbol = "US ft", u;
  u.name = name;
  u.symbol = name;
  return u;
}

bool isAngular(const std::string& name) {
  const std::string n = lower(name);
  for (const char* a : {"degree", "radian", "grad", "gon", "arc", "second", "minute", "microradian"})
    if (n.find(a) != std::string::npos) return true;
  return false;
}

}  // namespace

LengthUnit lengthUnitOfEpsg(int code, bool& known) {
  known = true;
  switch (code) {
    case 9001: return byFactor("metre", 1);
    case 9002: return byFactor("foot", 0.3048);
    case 9003: return byFactor("US survey foot", 1200.0 / 3937.0);
    case 9005: return byFactor("Clarke's foot", 0.3047972654);
    case 9036: return byFactor("kilometre", 1000);
    default: known = false; return {};
  }
}

std::string linearUnitTag(const LengthUnit& u) { return "linear unit: " + u.name; }

const std::vector<std::string>& declarableUnitNames() {
  static const std::vector<std::string> names = {"mm", "cm", "m", "ft", "us-ft"};
  return names;
}

LengthUnit declaredLengthUnit(const std::string& name, const std::string& option) {
  LengthUnit u;
  bool known = true;
  if (name == "mm") u.name = "millimetre", u.symbol = "mm", u.metres = 0.001;
  else if (name == "cm") u.name = "centimetre", u.symbol = "cm", u.metres = 0.01;
  else if (name == "m") u.name = "metre", u.symbol = "m", u.metres = 1;
  else if (name == "ft") u = lengthUnitOfEpsg(9002, known);
  else if (name == "us-ft") u = lengthUnitOfEpsg(9003, known);
  else throwUsage(option, "'" + name + "' is not a unit", "give mm, cm, m, ft or us-ft");
  u.fromCrs = false;
  return u;
}

LengthUnit crsLengthUnit(const std::string& crs) {
  // The reader's tag for GeoTIFF keys.
  if (const size_t t = crs.find("linear unit: "); t != std::string::npos) {
    const std::string name = crs.substr(t + 13);
    for (int code : {9001, 9002, 9003, 9005, 9036}) {
      bool known = false;
      const LengthUnit u = lengthUnitOfEpsg(code, known);
      if (known && name.rfind(u.name, 0) == 0) return u;
    }
  }
  // WKT: the first UNIT / LENGTHUNIT that is not an angle is the horizontal one (a PROJCS's GEOGCS carries the
  // degree; a compound CRS lists the horizontal part first).
  for (size_t at = 0; (at = crs.find("UNIT[", at)) != std::string::npos; at += 5) {
    if (at >= 5 && crs.compare(at - 5, 5, "ANGLE") == 0) continue;
    const size_t q0 = crs.find('"', at), q1 = q0 == std::string::npos ? q0 : crs.find('"', q0 + 1);
    if (q1 == std::string::npos) break;
    const std::string name = crs.substr(q0 + 1, q1 - q0 - 1);
    if (isAngular(name)) continue;
    const size_t comma = crs.find(',', q1);
    if (comma == std::string::npos) break;
    char* end = nullptr;
    const double f = std::strtod(crs.c_str() + comma + 1, &end);
    if (end == crs.c_str() + comma + 1 || !(f > 0) || !std::isfinite(f)) continue;
    return byFactor(name, f);
  }
  return {};
}

}  // namespace cc
