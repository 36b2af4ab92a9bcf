// The length unit of a map's coordinates, read from its CRS: US and Oregon LiDAR is often in international or US
// survey feet, and a viewer that says "m" for those is silently wrong by a factor 3.28. The LAS reader records
// the GeoTIFF ProjLinearUnitsGeoKey (3076) in Map::crs; a WKT CRS names its unit itself.
// Files that cannot say their unit (PLY, PCD, ASCII, LAS without a CRS unit) are read in the unit the user
// declares (--units, the project's map unit): converted to metres on read, so every parameter and table is in
// metres; a scan in millimetres read as metres gave 4,111 "plants" for one plant (issue 14).
// The map's scale (its median point spacing) decides the digits tables print and the GUI's unit question.
#pragma once
#include <string>
#include <vector>

#include "cropcloud/map.h"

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

// ---- declared units (files that cannot say theirs) ---------------------------------------------------------------
// The names --units and the project accept, in the order menus list them.
const std::vector<std::string>& declarableUnitNames();  // "mm", "cm", "m", "ft", "us-ft"
// The unit of a declarable name; throws Error(Usage) naming option for anything else.
LengthUnit declaredLengthUnit(const std::string& name, const std::string& option = "--units");

// How a map's unit was known (Map::unitSource): "crs", "declared" or "assumed".
struct MapUnitInfo {
  LengthUnit fileUnit;     // the unit of the file's coordinates
  std::string source;      // "crs": the CRS names it; "declared": the user did; "assumed": nobody did (metres)
  std::string heldSymbol;  // the unit the map holds its coordinates in now: "m", or the CRS's ("ft")
};
MapUnitInfo mapUnitInfo(const Map& map);

// Applies a declared unit to a map just read (readMap does this; exposed for tests and the GUI):
// - empty name: nothing declared; unitSource becomes "crs" when the CRS names a unit, else "assumed";
// - the CRS names a unit: a declared unit that contradicts it is refused (Error(Input) naming the file), one that
//   agrees changes nothing (the map stays in its CRS's unit, as when nothing is declared);
// - otherwise points, offset and the LAS scale and offset are multiplied by the unit's metres (the offset in
//   double, so the original coordinates keep their precision) and unitSource becomes "declared".
void applyDeclaredUnit(Map& map, const std::string& unitName);

// ---- the map's scale ---------------------------------------------------------------------------------------------
// Median 3D distance from a point to its nearest distinct neighbour, in map units; +inf with fewer than two
// distinct points. Maps of more than maxPoints points are measured on a slab across the longest axis holding about
// maxPoints of them (the slab's two faces bias only the points within one spacing of them).
double medianPointSpacing(const Map& map, size_t maxPoints = size_t{1} << 19);

// The GUI's question (documented in docs/formats.md): a map whose unit nobody stated looks like millimetres when,
// read as metres, it is a 3D object rather than a survey (height at least a fifth of its width) and either its
// median point spacing is 2 cm or more (close-range scanners of plants and plots sample far finer; a millimetre
// scanner's 0.05-2 mm read as metres gives 5 cm-2 m) or it is 50 m tall or more (no crop or tree map is). A map
// with a CRS unit or a declared unit never does.
bool looksLikeMillimetres(const Map& map, double medianSpacing);

// Decimals tables print (CSV writers of the CLI and core, the GUI's tables). The defaults are a field map's (1 mm
// coordinates, 0.1 mm lengths); each decade by which the map's scale is finer than 1 mm adds one decimal to every
// kind, so a seedling scan with 0.1 mm detail gets 0.1 mm coordinates and 10 um lengths, and field maps keep the
// bytes their tables always had.
struct TableDigits {
  int coordinate = 3;  // x, y, z, ground levels
  int length = 4;      // heights, widths, distances
  int area = 5;        // m2
  int volume = 6;      // m3
};
// scaleM: the map's scale in its units (medianPointSpacing, or a LAS scale); not finite or <= 0: the defaults.
TableDigits tableDigits(double scaleM);

}  // namespace cc
