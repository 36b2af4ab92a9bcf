// Where the soil is, for every subcommand that measures heights (plants, heights, plots, trees, growth): a fitted
// ground model (--ground METHOD), or the user's z-ref as seed 002 takes it, a level (--zref Z, original frame) or
// a least-squares plane through picked soil points (--zref-points CSV with x,y,z). Scans without soil (segmented
// plants) have no ground to fit: a fitted model that cannot be the soil is refused (groundForHeights in core), and
// the refusal says to give one of the z-ref options instead.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "cropcloud/project.h"

namespace cc::cli {

struct GroundArgs {
  explicit GroundArgs(std::string defaultMethod = "auto") : method(std::move(defaultMethod)) {}
  std::string method;  // the model fitted when no z-ref is given
  double zref = 0;
  std::string zrefPoints;
  CLI::Option* zrefOption = nullptr;
  CLI::Option* zrefPointsOption = nullptr;
  CLI::Option* methodOption = nullptr;

  bool level() const { return zrefOption && zrefOption->count() > 0; }
  bool picks() const { return zrefPointsOption && zrefPointsOption->count() > 0; }
  bool zrefGiven() const { return level() || picks(); }
};

// Adds --ground (default a.method), --zref and --zref-points, mutually exclusive.
void addGroundArgs(CLI::App& cmd, GroundArgs& a, const std::string& groundHelp);
// The z-ref the options describe, as a project holds it (original frame): Level, Points (the CSV read and checked
// here, naming the file and row), else Ground with the method.
ZRef zrefOf(const GroundArgs& a);
// The ground the heights of `context` are measured above (core's groundForHeights on idx, every point when empty);
// its notes go to stderr.
GroundModel groundForHeights(const Map& m, const GroundArgs& a, const std::string& context, Progress& progress,
                             const Indices& idx = {});

}  // namespace cc::cli
