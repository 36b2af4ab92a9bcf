// cropcloud-cli growth MAP1 MAP2 ... (--region REGION.geojson [--perimeter-width W] | --grid GRID.json)
//   [--dates D1,D2,...] [--ground METHOD | --zref Z | --zref-points CSV] [--hand H1,H2,... --comparison CMP.csv]
//   --table OUT.csv
// Growth over time (issue 6, seed 000's pasture): the same regions measured on several dated maps of one field,
// the long table of heights and growth between consecutive maps, and optionally seed 000's comparison with hand
// measurements (table 4.5). Maps are read one at a time, in the order given.
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cli/ground_args.h"
#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/growth.h"
#include "cropcloud/plots.h"

namespace cc::cli {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the file");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void printSummary(const GrowthTable& t) {
  size_t stat = 0;
  for (size_t s = 0; s < t.statistics.size(); ++s)
    if (t.statistics[s] == "p99") stat = s;
  const size_t shown = std::min<size_t>(t.regionIds.size(), 20);
  for (size_t r = 0; r < shown; ++r) {
    std::cout << t.regionIds[r] << " " << t.statistics[stat] << ":";
    for (size_t d = 0; d < t.dates.size(); ++d) std::cout << " " << t.dates[d] << " " << num(t.height(d, r, stat));
    std::cout << " m\n";
  }
  if (shown < t.regionIds.size()) std::cout << "... " << t.regionIds.size() - shown << " more regions\n";
}

}  // namespace

void addGrowth(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("growth", "Heights and growth of the same regions over several dated maps (seed 000)");
  struct Opts {
    std::vector<std::string> maps;
    std::string region, grid, dates, table, hand, comparison, units;
    GroundArgs ground{"auto"};
    std::string percentiles = "50,75,90,95,97.5,99,99.5";
    double perimeterWidth = PastureGrowthParams{}.perimeterWidthM;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAPS", o->maps, "Maps of the same field, in date order (two or more)")->required();
  auto* regionOpt = cmd->add_option("--region", o->region,
                                    "GeoJSON of the sward polygon(s), original frame: seed 000's pasture method");
  auto* gridOpt = cmd->add_option("--grid", o->grid, "Plot grid JSON (from plots --grid-out): per-plot series");
  regionOpt->excludes(gridOpt);
  cmd->add_option("--perimeter-width", o->perimeterWidth,
                  "Width of the mowed band outside the region that gives each date's ground plane, m")
      ->capture_default_str();
  cmd->add_option("--dates", o->dates, "One ISO date per map (YYYY-MM-DD,...); default: the LAS header dates");
  addGroundArgs(*cmd, o->ground, "--grid: field ground model fitted on each map (a z-ref applies to every map)");
  cmd->add_option("--percentiles", o->percentiles, "Comma-separated percentiles in [0, 100]")->capture_default_str();
  cmd->add_option("--hand", o->hand, "Hand-measured mean height per map, m (seed 000 table 4.3's first row)");
  cmd->add_option("--comparison", o->comparison, "With --hand: percent difference per statistic (seed 000 table 4.5)");
  cmd->add_option("--table", o->table, "Output CSV: region_id,map,date,statistic,height,growth")->required();
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, cmd, o] {
    run = [cmd, o]() -> int {
      if (o->region.empty() && o->grid.empty())
        throwUsage("--region/--grid", "give --region REGION.geojson (pasture) or --grid GRID.json (plots)");
      if (!o->grid.empty() && cmd->count("--perimeter-width") > 0)
        throwUsage("--perimeter-width", "only applies with --region (the pasture method)");
      if (o->hand.empty() != o->comparison.empty())
        throwUsage("--hand/--comparison", "give both --hand H1,H2,... and --comparison OUT.csv, or neither");
      GrowthRequest req;
      req.mapPaths = o->maps;
      if (!o->units.empty()) req.mapUnits.assign(o->maps.size(), o->units);
      if (!o->dates.empty()) req.dates = splitList(o->dates);
      const std::vector<double> pct = parseNumberList(o->percentiles, "--percentiles");
      std::vector<double> hand;
      if (!o->hand.empty()) {
        hand = parseNumberList(o->hand, "--hand");
        if (hand.size() != o->maps.size())
          throwUsage("--hand", std::to_string(hand.size()) + " hand measurements for " +
                                   std::to_string(o->maps.size()) + " maps");
      }
      // Dates and counts are checked before any file is read, so a typo does not cost a map's reading time.
      resolveGrowthDates(req);
      if (!o->region.empty()) {
        req.regions = readGeoJsonRegions(o->region);
        if (req.regions.empty()) throwInput(o->region, "the GeoJSON holds no polygon");
        req.pasture.perimeterWidthM = o->perimeterWidth;
        req.pasture.percentiles = pct;
      } else {
        req.gridJson = readText(o->grid);
        plotGridFromJson(req.gridJson, o->grid);  // names the file in the error
        req.groundMethod = o->ground.method;
        req.plotPercentiles = pct;
      }
      if (o->ground.zrefGiven()) req.zref = zrefOf(o->ground);  // heights above it on every map
      StderrProgress progress;
      const GrowthTable t = computeGrowth(req, progress);
      writeTextFile(o->table, growthTableCsv(t));
      std::cerr << "wrote " << t.regionIds.size() << " regions x " << t.maps.size() << " maps x "
                << t.statistics.size() << " statistics to " << o->table << "\n";
      if (!hand.empty()) {
        const std::vector<HandComparison> all = compareAllWithHand(t, hand);
        writeTextFile(o->comparison, handComparisonCsv(t, all));
        for (const HandComparison& c : all)
          if (c.statistic == "p99")
            std::cout << c.regionId << ": p99 growth differs from the hand measurements by "
                      << num(c.meanAbsPercentDifference, 2) << " % on average\n";
      }
      printSummary(t);
      return kOk;
    };
  });
}

}  // namespace cc::cli
