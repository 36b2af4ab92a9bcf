// Synthetic scenes with ground truth (deterministic for a seed), for tests, benchmarks and the demo map.
// Each scene mimics one seed's acquisition: wheat plots (000), orchard (002), lettuce pots (001), pasture (000),
// cabbage strip on ridges (003), early maize rows (004). Coordinates of maps and truths are in the original frame
// (origin + local scene coordinates); Map::offset is chosen as for a loaded file.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cropcloud/map.h"

namespace cc {

struct SynthCommon {
  uint64_t seed = 1;
  size_t points = 0;  // approximate total point count; 0 = the scene's default
  Eigen::Vector3d origin{500000.0, 5000000.0, 100.0};  // UTM-like origin of the scene's local frame
  double noiseM = 0.03;  // VLP-16-like range noise (sd, metres)
};

// ---- wheat-plots (seed 000): a Kentland-like trial -------------------------------------------------------
struct WheatPlotsParams {
  SynthCommon common;
  int rows = 14;           // plot rows (across the row direction)
  int cols = 8;            // plots per row
  double plotLengthM = 4.0;  // along the rows
  double plotWidthM = 1.5;
  double gapLengthM = 0.8;   // gap between consecutive plots of a row (alley)
  double gapWidthM = 0.4;    // gap between rows
  double angleDeg = 4.0;     // rotation of the trial (plot length axis) from +x, counter-clockwise
  double minHeightM = 0.5, maxHeightM = 1.1;
  double slopeX = 0.01, slopeY = -0.006;  // gentle ground slope (dz/dx, dz/dy)
  double groundFraction = 0.15;  // share of points that reach the ground (between plants and in gaps)
};
struct PlotTruth {
  std::string id;  // "R01C01": row-major from the trial's origin corner
  int row = 0, col = 0;  // 1-based
  std::array<Eigen::Vector2d, 4> corners;  // original frame, counter-clockwise
  Eigen::Vector2d centre;
  double heightM = 0;  // canopy top height above ground
  double p99HeightM = 0;  // 99th percentile of the plot's canopy point heights above ground (as generated)
};
struct WheatPlotsScene {
  Map map;
  std::vector<PlotTruth> plots;
  double angleDeg = 0;
  double rowPitchM = 0, colPitchM = 0;
  std::vector<uint8_t> isGround;  // per map point: 1 if generated on the ground surface
  Eigen::Vector4d groundPlane;     // local frame of map (n.x, n.y, n.z, d) with n up: n.p + d = 0
};
WheatPlotsScene makeWheatPlots(const WheatPlotsParams& p = {});

// ---- orchard (seed 002): furrows of citrus-like trees ---------------------------------------------------
struct OrchardParams {
  SynthCommon common;
  int furrows = 2;
  int treesPerFurrow = 6;
  double inRowSpacingM = 5.0;
  double furrowSpacingM = 8.0;
  double meanHeightM = 2.5;      // canopy top above ground
  double minCrownRadiusM = 1.0, maxCrownRadiusM = 2.0;
  double slopeX = 0.0, slopeY = 0.0;
};
struct TreeTruth {
  int furrow = 0, tree = 0;  // 1-based
  Eigen::Vector2d centre;    // original frame
  double heightM = 0;        // canopy top above ground (z_ref)
  double crownDiameterM = 0;
};
struct OrchardScene {
  Map map;
  std::vector<TreeTruth> trees;
  double groundZ = 0;  // original frame z of the (flat unless sloped) ground at the scene origin
  std::vector<uint8_t> isGround;
};
OrchardScene makeOrchard(const OrchardParams& p = {});

// ---- lettuce-pots (seed 001): potted lettuces in strips on a greenhouse floor ----------------------------
struct LettucePotsParams {
  SynthCommon common;
  int strips = 3;
  int potsPerStrip = 6;
  double potSpacingM = 0.30;    // centre to centre along a strip (some neighbours touch)
  double stripSpacingM = 0.60;
  double potHeightM = 0.12;
  double potRadiusM = 0.08;
  double minPlantHeightM = 0.10, maxPlantHeightM = 0.25;  // above the pot rim
  double minCrownWidthM = 0.20, maxCrownWidthM = 0.34;
};
struct LettuceTruth {
  int id = 0;  // 1-based, strip-major
  Eigen::Vector2d centre;     // original frame
  double heightM = 0;         // above the pot rim: Zmax - Zfloor - potHeight
  double crownWidthM = 0;     // maximum crown width (farthest pair in XY)
};
struct LettucePotsScene {
  Map map;
  std::vector<LettuceTruth> plants;
  double floorZ = 0;  // original frame
  double potHeightM = 0;
  std::vector<uint8_t> isGround;  // floor points
};
LettucePotsScene makeLettucePots(const LettucePotsParams& p = {});

// ---- pasture (seed 000): a 30 ft square sward inside a mowed perimeter, growing week by week -------------
struct PastureParams {
  SynthCommon common;
  int week = 1;                 // 1.. ; the sward grows each week
  double sideM = 9.144;         // 30 ft
  double perimeterWidthM = 1.5; // mowed band around the sward
  double baseHeightM = 0.05;    // mean sward height in week 1
  double growthPerWeekM = 0.04;
  double tiltDeg = 1.5;         // the field is tilted by this much (ground plane not horizontal)
};
struct PastureScene {
  Map map;
  std::array<Eigen::Vector2d, 4> region;  // the sward polygon, original frame, counter-clockwise
  double meanHeightM = 0;       // mean sward height (truth)
  double p99HeightM = 0;        // 99th percentile of the sward's generated heights above ground
  Eigen::Vector4d groundPlane;  // local frame of map
  std::vector<uint8_t> isGround;
};
PastureScene makePasture(const PastureParams& p = {});

// ---- cabbage-strip (seed 003): four rows on ridged soil where one plane fails ---------------------------
struct CabbageStripParams {
  SynthCommon common;
  int rows = 4;
  double rowLengthM = 12.0;
  double rowSpacingM = 0.75;       // ridge to ridge
  double ridgeHeightM = 0.06;      // ridge crest above the furrow bottom
  double plantingDistanceM = 0.40; // nominal along-row spacing
  double minPlantHeightM = 0.08, maxPlantHeightM = 0.20;
  double plantRadiusM = 0.10;
};
struct CabbageStripScene {
  Map map;
  std::vector<uint8_t> isPlant;          // per point truth label: 1 plant, 0 soil
  std::vector<Eigen::Vector2d> plants;   // plant positions, original frame
  std::vector<int> plantRow;             // 1-based row of each plant
};
CabbageStripScene makeCabbageStrip(const CabbageStripParams& p = {});

// ---- maize-rows (seed 004): early maize, 41 plants per row ---------------------------------------------
struct MaizeRowsParams {
  SynthCommon common;
  int rows = 2;
  int plantsPerRow = 41;
  double plantSpacingM = 0.15;   // nominal in-row spacing
  double spacingSdM = 0.015;     // Gaussian jitter of positions along the row
  double rowSpacingM = 0.75;
  double minHeightM = 0.12, maxHeightM = 0.23;
};
struct MaizeRowsScene {
  Map map;
  std::vector<Eigen::Vector3d> plants;  // stem base positions (x, y, ground z), original frame
  std::vector<double> heightsM;
  std::vector<int> plantRow;
  std::vector<uint8_t> isGround;
};
MaizeRowsScene makeMaizeRows(const MaizeRowsParams& p = {});

// Names accepted by the CLI: wheat-plots, orchard, lettuce-pots, pasture, cabbage-strip, maize-rows.
std::vector<std::string> synthSceneNames();

}  // namespace cc
