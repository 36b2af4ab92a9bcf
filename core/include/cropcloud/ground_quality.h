// How well a fitted ground model can be the soil under the plants, and the refusal of one that cannot (DESIGN.md
// "sanity before numbers"). Every ground model reports the same figures: its tilt, the share of the points it
// took as ground, their residual, the share of the map's footprint where it found soil. Heights above a ground
// that is a plant's own lower surface (segmented plant scans: soil removed), a plane tilted up a pot's wall, or a
// model that took every point as ground are plausible-looking and wrong; callers that turn a ground into heights
// refuse those instead (`requireSoilGround`), naming the model and what to give instead.
#pragma once
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "cropcloud/project.h"

namespace cc {

struct GroundQuality {
  std::string method;
  size_t points = 0, groundPoints = 0;
  double groundShare = 0;     // groundPoints / points fitted
  double tiltDeg = 0;         // plane: its normal from vertical; grid: the best plane through the soil-bearing nodes
  double residualM = 0;       // RMS of the ground points' heights (map units)
  double footprintShare = 0;  // share of the footprint's cells (the map's XY extent in ~50 x 50 cells, those that
                              // hold points) that hold ground points: where soil was found
  double steepShare = 0;      // grid: the same for the model's own nodes (0 for a plane)
  double reliefM = 0;         // p95 - p5 of the ground points' distance to their best plane (map units)
  double belowShare = 0;      // share of the points more than 3 residuals below the model: soil is the lowest surface
  double heightP99M = 0;      // p99 of all points' heights above the model (map units)
  // Whether the scan has a soil surface at all, whatever the model: the share of the local model's soil-bearing
  // DTM nodes (the scan's lowest surface, cells of 2 point spacings) that rise more than 1:1 (and more than its
  // noise) to the node 3 cells on. Soil, hilly terrain included, does not (at most 1.7 % on the synthetic fields
  // at any density and noise, 0 on the real ALS files); the lower surfaces of leaves and crowns of a scan without
  // soil do (9-33 %).
  double lowestSurfaceSteepShare = 0;
  // Whether the scan has a soil surface around its plants, whatever the model: the share of its outline (the convex
  // hull of 16 x 16 blocks holding points) that holds no point, each block read on cells of 8 of its own point
  // spacings. Soil fills the gaps between and around the plants (at most 0.3 % empty on the synthetic fields, 14 %
  // on the real ALS tiles, whose water and other unsampled patches hold no point); the leaves of a segmented plant
  // leave much of their outline empty (32-75 % on 120 generated maize plants), and so do the shadows of a terrestrial
  // scan from one station (80 % on a generated maize field, whose soil is flat: see minEmptyOutlineRelief).
  double outlineEmptyShare = 0;
  // The verdict: empty when the model can be the soil under the plants, else what is wrong with it.
  std::string problem;
};

// Thresholds of the verdict (see ground_quality.cpp for why each value).
struct GroundSanityParams {
  double maxTiltDeg = 30;          // a plane tilted more is not a field's or a pot floor's soil
  double maxGroundShare = 0.98;    // every point ground: nothing stands above it to measure
  double minFootprintShare = 0.2;  // soil in fewer of the footprint's cells: no soil under or around the plants
                                   // (dense forests: 35-75 %; one plane on hilly terrain: 3-13 %)
  double maxSteepShare = 0.05;     // a lowest surface or grid rising 1:1 at more of its nodes is no soil (fields
                                   // <= 1.7 %, real ALS 0, scans without soil 9-33 %)
  double maxBelowShare = 0.1;      // more points 3 residuals below it: not the lowest surface (soil planes <= 4 %)
  double maxOutlineEmptyShare = 0.25;  // more of the scan's outline empty: no soil between and around the plants
                                       // (soil scans <= 14 %, 120 segmented maize plants >= 32 %) ...
  double minEmptyOutlineRelief = 0.02; // ... when the ground's relief about its plane is over this share of the
                                       // scan's width: it climbs the leaves (those plants >= 0.09). A single-station
                                       // terrestrial scan of a maize field leaves 46 % of its outline in the
                                       // plants' shadows, and its soil is flat (0.0007)
  double maxGridTiltDeg = 60;      // a terrain model tilted more on the whole lies on a wall or an upright plant
};

// Figures of g fitted to the points idx of map, and the verdict under params.
// lowestSurface: the scan's plain lowest surface when the caller has it (else fitted here: the local model without
// its close-range settling, which smooths away the steps of leaves the check looks for).
GroundQuality assessGround(const Map& map, const Indices& idx, const GroundModel& g,
                           const GroundSanityParams& params = {}, Progress& progress = noProgress(),
                           const GroundModel* lowestSurface = nullptr);

// Throws Processing (exit 3 in the CLI, a dialog in the GUI) when q has a problem: names the model and context
// ("plant heights", "plot heights", ...) and says what to give instead (--zref, --zref-points, another method).
void requireSoilGround(const GroundQuality& q, const std::string& context);

// The named ground model (fitGroundByName) fitted on idx and checked: what every caller that measures heights above
// a fitted ground uses. context names what the heights are for in the refusal ("plant heights").
GroundModel fitSoilGround(const Map& map, const Indices& idx, const std::string& method, const std::string& context,
                          Progress& progress = noProgress(), const GroundSanityParams& params = {});

// The one ground policy for heights (CLI, desktop app, `run`): the z-ref when it is a level or picked points (the
// user's word for where the soil is: no check but degenerate picks), else the z-ref's named model (Mode::Ground), else
// fallbackMethod, fitted with fitSoilGround. notes receives what the user should know about a z-ref (most points
// below it, or far from the map), never a refusal.
GroundModel groundForHeights(const Map& map, const Indices& idx, const ZRef& zref, const std::string& fallbackMethod,
                             const std::string& context, std::vector<std::string>* notes = nullptr,
                             Progress& progress = noProgress());

// The figures as a JSON object text (ground --json's "quality").
std::string groundQualityJson(const GroundQuality& q);

}  // namespace cc
