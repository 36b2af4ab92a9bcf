// The length unit of a map's coordinates, read from its CRS: US and Oregon LiDAR is often in international or US
// survey feet, and a viewer that says "m" for those is silently wrong by a factor 3.28. The LAS reader records
// the GeoTIFF ProjLinearUnitsGeoKey (3076) in Map::crs; a WKT CRS names its unit itself.
#pragma once
#include <string>

namespace cc {

struct LengthUnit {
  std::string name = "metre";  // "metre", "foot", "US survey foot", or the CRS's own name
  std::string symbol = "m";    // what labels print: "m", "ft", "US ft"
  double metres = 1;           // one unit in metres
  bool fromCrs = false;        // false: the CRS said nothing, metres assumed
};

// The horizontal unit of crs (WKT 1 or 2, or the reader's "EPSG:n; ...; linear unit: NAME" description).
LengthUnit crsLengthUnit(const std::string& crs);
// The unit of EPSG unit code (9001 metre, 9002 foot, 9003 US survey foot, ...); metre when unknown.
LengthUnit lengthUnitOfEpsg(int code, bool& known);
// The tag the LAS reader appends to a GeoTIFF description for a linear unit other than the metre.
std::string linearUnitTag(const LengthUnit& u);

}  // namespace cc
