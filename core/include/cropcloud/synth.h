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
#include "cropcloud/progress.h"

namespace cc {

// Randomness: one std::mt19937_64 per scene seeded with `seed`, transformed by our own uniform/Gaussian code, so a
// seed gives the same points on every run. Noise is added to the points only; every truth value is computed from
// the noiseless geometry. Map::classification is 2 for ground-surface points and 1 for everything else.
struct SynthCommon {
  uint64_t seed = 1;
  size_t points = 0;                                   // approximate total point count; 0 = the scene's default
  Eigen::Vector3d origin{500000.0, 5000000.0, 100.0};  // UTM-like origin of the scene's local frame
  double noiseM = 0.03;  // VLP-16-like range noise (sd, metres); mostly vertical, 0.3 of it horizontally
};
// Scene defaults of SynthCommon where the seed's sensor is not a VLP-16 (noise sd in metres).
inline SynthCommon synthCommonWithNoise(double noiseM) {
  SynthCommon c;
  c.noiseM = noiseM;
  return c;
}

// ---- wheat-plots (seed 000): a Kentland-like trial -------------------------------------------------------
struct WheatPlotsParams {
  SynthCommon common;
  int rows = 14;             // plot rows (across the row direction)
  int cols = 8;              // plots per row
  double plotLengthM = 4.0;  // along the rows
  double plotWidthM = 1.5;
  double gapLengthM = 0.8;  // gap between consecutive plots of a row (alley)
  double gapWidthM = 0.4;   // gap between rows
  double angleDeg = 4.0;    // rotation of the trial (plot length axis) from +x, counter-clockwise
  double minHeightM = 0.5, maxHeightM = 1.1;
  double slopeX = 0.01, slopeY = -0.006;  // gentle ground slope (dz/dx, dz/dy)
  double groundFraction = 0.15;           // share of points that reach the ground (between plants and in gaps)
  double marginM = 1.0;                   // bare ground around the trial
  // Default size: 400,000 points (well under a second); common.points scales it (5 M for the benchmark).
};
struct PlotTruth {
  std::string id;                          // "R01C01": row-major from the trial's origin corner
  int row = 0, col = 0;                    // 1-based
  std::array<Eigen::Vector2d, 4> corners;  // original frame, counter-clockwise
  Eigen::Vector2d centre;
  double heightM = 0;     // the plot's nominal canopy top above ground (where the ears sit; single tillers vary
                          // around it by ~2 cm, as a hand measurement of the plot would read it)
  double p99HeightM = 0;  // 99th percentile (linear interpolation between order statistics) of the plot's
                          // noiseless canopy point heights above ground, as generated; ground points excluded
  // The same percentile of the canopy points as they are in the map (with the sensor noise) above the true
  // ground: what an estimator working on the map's points can at best recover. Noise widens the canopy top, so
  // it lies above p99HeightM: by 3.0 cm at noiseM 0.03 (the p99 of every point in the true box over the true
  // plane then differs from p99HeightM by 3.7 % on average), 1.5 cm / 1.8 % at 0.02, 1.0 cm / 1.1 % at 0.015.
  double p99PointsHeightM = 0;
  size_t canopyPoints = 0;  // generated canopy (non-ground) points in the plot
};
struct WheatPlotsScene {
  Map map;
  std::vector<PlotTruth> plots;
  double angleDeg = 0;
  double rowPitchM = 0, colPitchM = 0;
  std::vector<uint8_t> isGround;  // per map point: 1 if generated on the ground surface
  Eigen::Vector4d groundPlane;    // local frame of map (n.x, n.y, n.z, d) with n up: n.p + d = 0
};
// Plot (r, c), 1-based, spans [(c-1) colPitch, +plotLength] along the rows and [(r-1) rowPitch, +plotWidth]
// across them, from the trial corner at (marginM, marginM) of the scene before it is rotated by angleDeg about
// the origin; heights are vertical distances above the plane ground z = slopeX x + slopeY y.
WheatPlotsScene makeWheatPlots(const WheatPlotsParams& p = {}, Progress& progress = noProgress());

// ---- orchard (seed 002): furrows of citrus-like trees ---------------------------------------------------
struct OrchardParams {
  SynthCommon common = synthCommonWithNoise(0.02);  // seed 002's tilted 2D lidar, ~±3 cm: sd 2 cm
  int furrows = 2;
  int treesPerFurrow = 6;
  double inRowSpacingM = 5.0;
  double furrowSpacingM = 8.0;
  double meanHeightM = 2.5;  // canopy top above ground
  double minCrownRadiusM = 1.0, maxCrownRadiusM = 2.0;
  double slopeX = 0.0, slopeY = 0.0;
  double heightJitterM = 0.3;     // tree heights uniform in meanHeightM +- this
  double positionJitterM = 0.15;  // planting position error along and across the furrow
  // Default size: 200,000 points; about 40 % ground.
};
struct TreeTruth {
  int furrow = 0, tree = 0;   // 1-based
  Eigen::Vector2d centre;     // original frame
  double heightM = 0;         // canopy top above the ground under the tree centre (z_ref)
  double crownDiameterM = 0;  // 2 x the crown's horizontal radius
};
struct OrchardScene {
  Map map;
  std::vector<TreeTruth> trees;
  double groundZ = 0;  // original frame z of the (flat unless sloped) ground at the scene origin
  std::vector<uint8_t> isGround;
};
// Furrow f runs along +x at y = margin + (f-1) furrowSpacingM; crowns are spheroids (horizontal radius r,
// canopy top at heightM) sampled on a ~5 cm leaf layer as a lidar sees them from the alleys, a few points
// inside, a short trunk; the ground under the crowns is partly occluded.
OrchardScene makeOrchard(const OrchardParams& p = {}, Progress& progress = noProgress());

// ---- lettuce-pots (seed 001): potted lettuces in strips on a greenhouse floor ----------------------------
struct LettucePotsParams {
  SynthCommon common = synthCommonWithNoise(0.004);  // seed 001 scans at ~1 m from a slide rail: sd 4 mm
  int strips = 3;
  int potsPerStrip = 6;
  double potSpacingM = 0.30;  // centre to centre along a strip (some neighbours touch)
  double stripSpacingM = 0.60;
  double potHeightM = 0.12;
  double potRadiusM = 0.08;
  double minPlantHeightM = 0.10, maxPlantHeightM = 0.25;  // above the pot rim
  double minCrownWidthM = 0.20, maxCrownWidthM = 0.34;
  // Default size: 150,000 points.
};
struct LettuceTruth {
  int id = 0;              // 1-based, strip-major
  Eigen::Vector2d centre;  // original frame
  double heightM = 0;      // above the pot rim: Zmax - Zfloor - potHeight (noiseless generated plant points)
  double crownWidthM = 0;  // maximum crown width: farthest pair in XY of the noiseless generated plant points
};
struct LettucePotsScene {
  Map map;
  std::vector<LettuceTruth> plants;
  double floorZ = 0;  // original frame
  double potHeightM = 0;
  std::vector<uint8_t> isGround;  // floor points
};
// Strip s runs along +x at y = margin + (s-1) stripSpacingM; a pot is a cylinder wall with a rim and a soil
// surface 2 cm below it; the plant is a lobed rosette dome above the rim. The floor is flat at floorZ.
LettucePotsScene makeLettucePots(const LettucePotsParams& p = {}, Progress& progress = noProgress());

// ---- pasture (seed 000): a 30 ft square sward inside a mowed perimeter, growing week by week -------------
struct PastureParams {
  SynthCommon common;
  int week = 1;                  // 1.. ; the sward grows each week
  double sideM = 9.144;          // 30 ft
  double perimeterWidthM = 1.5;  // mowed band around the sward
  double baseHeightM = 0.05;     // mean sward height in week 1
  double growthPerWeekM = 0.04;
  double tiltDeg = 1.5;        // the field is tilted by this much (ground plane not horizontal)
  double mowedHeightM = 0.02;  // the mowed band's grass stands 0..this above the soil (mean half of it)
  // Default size: 200,000 points.
};
struct PastureScene {
  Map map;
  std::array<Eigen::Vector2d, 4> region;  // the sward polygon, original frame, counter-clockwise
  double meanHeightM = 0;                 // mean of the sward points' noiseless heights above the soil (truth)
  double p99HeightM = 0;                  // 99th percentile of the sward's generated heights above ground (soil)
  Eigen::Vector4d groundPlane;            // local frame of map
  std::vector<uint8_t> isGround;          // the mowed perimeter band's points (what seed 000 fits its plane to)
  int week = 1;
};
// The sward is the square [P, P+side]^2 of the scene (P = perimeterWidthM) inside the band [0, side+2P]^2; point
// heights follow a Gamma(2) law around a patchy mean baseHeightM + growthPerWeekM (week - 1), the shape of
// seed 000's table 4.3 (p99 / p50 ~ 3.9). The soil plane dips by tiltDeg towards azimuth 30 degrees.
PastureScene makePasture(const PastureParams& p = {}, Progress& progress = noProgress());

// ---- cabbage-strip (seed 003): four rows on ridged soil where one plane fails ---------------------------
struct CabbageStripParams {
  SynthCommon common = synthCommonWithNoise(0.012);  // seed 003's SICK LMS111: 12 mm statistical error
  int rows = 4;
  double rowLengthM = 12.0;
  double rowSpacingM = 0.75;        // ridge to ridge
  double ridgeHeightM = 0.06;       // ridge crest above the furrow bottom
  double plantingDistanceM = 0.40;  // nominal along-row spacing
  double minPlantHeightM = 0.08, maxPlantHeightM = 0.20;
  double plantRadiusM = 0.10;     // nominal; each plant's radius is 0.9-2.2 x this, so some neighbours touch
  double positionJitterM = 0.03;  // planting error along the row (sd)
  double missingFraction = 0.05;  // share of planting positions left empty
  // Default size: 250,000 points. Ridges are sinusoidal: crest on each row's centre line.
};
struct CabbageStripScene {
  Map map;
  std::vector<uint8_t> isPlant;         // per point truth label: 1 plant, 0 soil
  std::vector<Eigen::Vector2d> plants;  // plant positions, original frame
  std::vector<int> plantRow;            // 1-based row of each plant
  std::vector<double> plantRadiusM;     // each plant's dome radius (XY)
  std::vector<double> plantHeightM;     // each dome's top above the soil at the plant's centre
  // The noiseless soil surface, so labels and ground models can be checked against it:
  // z = sceneOrigin.z + slopeX (x - sceneOrigin.x) + ridgeHeightM (1 + cos(2 pi (y - firstRowY) / rowSpacingM)) / 2
  Eigen::Vector3d sceneOrigin = Eigen::Vector3d::Zero();  // original frame
  double firstRowY = 0;                                   // original frame y of row 1's crest line
  double ridgeHeightM = 0, rowSpacingM = 0, slopeX = 0;
  double soilZ(double x, double y) const;  // original frame in, original frame out
};
// Rows run along +x; plants are half-spheroid domes (outer leaves lifted 15 % of the height off the soil).
CabbageStripScene makeCabbageStrip(const CabbageStripParams& p = {}, Progress& progress = noProgress());

// ---- maize-rows (seed 004): early maize, 41 plants per row ---------------------------------------------
struct MaizeRowsParams {
  SynthCommon common = synthCommonWithNoise(0.01);  // seed 004's 2D lidar on a small robot: sd 1 cm
  int rows = 2;
  int plantsPerRow = 41;
  double plantSpacingM = 0.15;  // nominal in-row spacing
  double spacingSdM = 0.015;    // Gaussian jitter of positions along the row
  double rowSpacingM = 0.75;
  double minHeightM = 0.12, maxHeightM = 0.23;
  double groundRoughnessM = 0.012;  // amplitude of the uneven ground (smooth bumps)
  // Default size: 60,000 points, about 15 % on the plants.
};
struct MaizeRowsScene {
  Map map;
  std::vector<Eigen::Vector3d> plants;  // stem base positions (x, y, ground z), original frame
  std::vector<double> heightsM;         // top of the plant (whorl tip) above the ground at its stem
  std::vector<int> plantRow;
  std::vector<uint8_t> isGround;
};
// Row r runs along +x at y = margin + (r-1) rowSpacingM; consecutive plants are N(plantSpacingM, spacingSdM)
// apart. A plant is a thin stem, a rolled whorl up to its height and 3-5 arching leaves (alternate, mostly across
// the row, so a plant's point centroid stays within ~1.5 cm of its stem), seen as a lidar tilted
// 30 degrees down from the alley sees it: scan lines ~1 cm apart, faces turned to the sensor.
MaizeRowsScene makeMaizeRows(const MaizeRowsParams& p = {}, Progress& progress = noProgress());

// Names accepted by the CLI: wheat-plots, orchard, lettuce-pots, pasture, cabbage-strip, maize-rows.
std::vector<std::string> synthSceneNames();

// Truth tables (CSV with a header row, original frame, metres), written through writeAtomically:
//   wheat-plots   plot_id,row,col,center_x,center_y,height,p99_height,x1,y1,x2,y2,x3,y3,x4,y4,p99_points_height
//                 (height = heightM, p99_height = p99HeightM, p99_points_height = p99PointsHeightM: what the p99
//                 of the map's points estimates, the truth of the plot height bar)
//   orchard       furrow,tree,x,y,height,crown_diameter
//   lettuce-pots  plant_id,x,y,height,crown_width
//   pasture       week,mean_height,p99_height,x1,y1,x2,y2,x3,y3,x4,y4
//   cabbage-strip plant_id,row,x,y
//   maize-rows    plant_id,row,x,y,z,height
void writeSynthTruthCsv(const WheatPlotsScene& s, const std::string& path);
void writeSynthTruthCsv(const OrchardScene& s, const std::string& path);
void writeSynthTruthCsv(const LettucePotsScene& s, const std::string& path);
void writeSynthTruthCsv(const PastureScene& s, const std::string& path);
void writeSynthTruthCsv(const CabbageStripScene& s, const std::string& path);
void writeSynthTruthCsv(const MaizeRowsScene& s, const std::string& path);

}  // namespace cc
