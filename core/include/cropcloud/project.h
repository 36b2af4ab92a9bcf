// cc::Project: what a user edits — the map(s), the z-ref of seed 002, tree centres grouped into furrows, the plot
// grid, selections, annotations and parameters. The desktop app is an editor of a Project; `cropcloud-cli run`
// recomputes its tables headless. Saved as `.cropcloud` JSON with a "schema_version"; coordinates in the
// ORIGINAL frame (local + offset) so a project survives re-reading the map with another offset.
#pragma once
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/selection.h"

namespace cc {

// The reference level of seed 002: points below it are ground, tree heights are measured from it.
struct ZRef {
  enum class Mode { None, Level, Points, Ground };
  Mode mode = Mode::None;
  double levelZ = 0;                    // Mode::Level: elevation in the original frame, metres
  std::vector<Eigen::Vector3d> points;  // Mode::Points: picked ground points, original frame
  std::string groundMethod;             // Mode::Ground: a name accepted by fitGroundByName
};

// One tree centre as clicked in seed 002's tool: centre and canopy radius (the cylinder from z_ref up).
struct TreeMark {
  int furrow = 1;             // 1-based furrow number (Space starts the next one)
  Eigen::Vector2d centre{0, 0};  // original frame
  double radiusM = 1.0;       // canopy radius dragged by the user
  std::string note;           // the user's free note on this tree (Annotate tool, issue 5 tool 5)
  bool flagged = false;       // the user's flag on this tree
};

// A user's region (box or lasso) as a closed polygon in the original frame.
struct SelectionShape {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;
  SelectionRoutine routine;  // what the user ran on it (nothing by default); `cropcloud-cli run` recomputes it
};

// A marker (one vertex) or polygon with a label ("lodging") and a free note.
struct Annotation {
  std::string kind = "marker";  // "marker" or "polygon"
  std::string label, note;
  std::vector<Eigen::Vector2d> vertices;  // original frame
};

// A note and a flag a user sets on one plot (keyed by its plot id, "R03C07") or tree from its table row.
struct ItemNote {
  std::string note;
  bool flagged = false;
  bool empty() const { return note.empty() && !flagged; }
};

struct Project {
  // 2 added map_units, 3 field_ground; a file is written with the lowest version that holds what it says (1 without
  // units), since a reader of version 1 would take a millimetre map for metres, one of version 2 would measure above
  // another ground.
  static constexpr int kSchemaVersion = 3;
  std::vector<std::string> mapPaths;  // absolute paths of the maps; the first one is shown
  // The unit each map was declared in (units.h: "mm", "cm", "m", "ft", "us-ft"; "" = none; parallel to mapPaths,
  // empty = none declared): the GUI's answer to "which unit is this file in?", read the same way by `run`.
  std::vector<std::string> mapUnits;
  // Growth over time (issue 6): each map's ISO date (parallel to mapPaths, "" = not set; empty = none set) and the
  // pasture region whose perimeter band gives each date's ground (seed 000), original frame; empty = none.
  std::vector<std::string> mapDates;
  std::vector<Eigen::Vector2d> growthRegion;
  // Seed 000's hand measurements (table 4.3's first row): the mean sward height measured by hand on each map's date,
  // metres, parallel to mapPaths; NaN = not measured, empty = none entered. Growth is compared with it (table 4.5).
  std::vector<double> mapHandHeightsM;
  // Each map's rigid alignment onto the first map (ICP, register.h; original frame, x' = R x + t), parallel to
  // mapPaths; identity = used as flown, empty = none aligned. Growth measures every map moved by its transform.
  std::vector<Eigen::Matrix4d> mapTransforms;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // the map's offset when the project was saved (informative)
  ZRef zref;
  // The ground heights are measured above when no z-ref is set (a name accepted by fitGroundByName): the field's
  // model for plots, trees and selections (project_tables.h).
  std::string fieldGround = "auto";
  std::vector<TreeMark> trees;  // in creation order; numbering within a furrow follows this order
  int activeFurrow = 1;         // furrow that new trees join
  std::string plotGridJson;     // the PlotGrid as JSON text ("" = none), owned by core/plots
  std::vector<SelectionShape> selections;
  std::vector<Annotation> annotations;
  std::map<std::string, ItemNote> plotNotes;  // by plot id; only non-empty notes are kept
  std::map<std::string, double> parameters;  // named numeric parameters of the routines
};

// Serialises to the versioned JSON text, and back. fromJson throws Error(Input) naming sourceName on malformed
// text, a missing or newer schema_version, or non-finite numbers.
std::string projectToJson(const Project& project);
Project projectFromJson(const std::string& text, const std::string& sourceName);
// File forms; save writes atomically.
void saveProject(const Project& project, const std::string& path);
Project loadProject(const std::string& path);

// 1-based number of each tree within its furrow, in creation order (seed 002 numbers trees along the furrow).
std::vector<int> treeNumbers(const std::vector<TreeMark>& trees);

// The z-ref as a ground model in the LOCAL frame of map (groundFromLevel / groundFromPicks of ground.h: horizontal
// through 1 or 2 points, least squares through 3 or more; collinear picks throw Error(Processing)). Mode::Ground
// and Mode::None cannot be turned into a model here (throws Error(Usage)): fit those with fitGroundByName.
GroundModel zrefPlane(const ZRef& zref, const Map& map);

}  // namespace cc
