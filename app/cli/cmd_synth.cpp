// cropcloud-cli synth SCENE: writes a deterministic synthetic scene (map + truth CSV) for tests, benchmarks and
// the demo; the scenes mimic the five seeds' acquisitions (see cropcloud/synth.h).
#include "cropcloud/synth.h"

#include <iostream>
#include <memory>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc::cli {
namespace {

struct SynthOpts {
  std::string scene, out, truth;
  uint64_t seed = 1;
  size_t points = 0;
  std::vector<double> origin;
  double noise = -1;
  WheatPlotsParams wheat;
  OrchardParams orchard;
  PastureParams pasture;
};

// Options that only one scene understands: refuse them elsewhere rather than silently ignore them.
void refuseForeign(CLI::App* cmd, const std::string& scene, const std::string& owner,
                   std::initializer_list<const char*> names) {
  if (scene == owner) return;
  for (const char* n : names)
    if (cmd->count(n) > 0) throwUsage(n, "only applies to the " + owner + " scene");
}

template <class Scene>
void writeOutputs(const Scene& s, const SynthOpts& o, Progress& progress) {
  if (!o.out.empty()) writeMap(s.map, o.out, {}, progress);
  if (!o.truth.empty()) writeSynthTruthCsv(s, o.truth);
  std::cerr << o.scene << ": " << s.map.size() << " points";
  if (!o.out.empty()) std::cerr << " -> " << o.out;
  if (!o.truth.empty()) std::cerr << ", truth -> " << o.truth;
  std::cerr << "\n";
}

int runSynth(CLI::App* cmd, SynthOpts o) {
  if (o.out.empty() && o.truth.empty())
    throwUsage("synth", "nothing to write", "give --out MAP and/or --truth TRUTH.csv");
  refuseForeign(cmd, o.scene, "wheat-plots",
                {"--rows", "--cols", "--angle", "--plot-length", "--plot-width", "--alley", "--row-gap", "--min-height",
                 "--max-height"});
  refuseForeign(cmd, o.scene, "orchard", {"--furrows", "--trees"});
  refuseForeign(cmd, o.scene, "pasture", {"--week"});
  auto common = [&](SynthCommon c) {
    c.seed = o.seed;
    c.points = o.points;
    if (!o.origin.empty()) c.origin = {o.origin[0], o.origin[1], o.origin[2]};
    if (o.noise >= 0) c.noiseM = o.noise;
    return c;
  };
  StderrProgress progress;
  if (o.scene == "wheat-plots") {
    o.wheat.common = common(o.wheat.common);
    writeOutputs(makeWheatPlots(o.wheat, progress), o, progress);
  } else if (o.scene == "orchard") {
    o.orchard.common = common(o.orchard.common);
    writeOutputs(makeOrchard(o.orchard, progress), o, progress);
  } else if (o.scene == "lettuce-pots") {
    LettucePotsParams p;
    p.common = common(p.common);
    writeOutputs(makeLettucePots(p, progress), o, progress);
  } else if (o.scene == "pasture") {
    o.pasture.common = common(o.pasture.common);
    writeOutputs(makePasture(o.pasture, progress), o, progress);
  } else if (o.scene == "cabbage-strip") {
    CabbageStripParams p;
    p.common = common(p.common);
    writeOutputs(makeCabbageStrip(p, progress), o, progress);
  } else if (o.scene == "maize-rows") {
    MaizeRowsParams p;
    p.common = common(p.common);
    writeOutputs(makeMaizeRows(p, progress), o, progress);
  } else {
    throwUsage("SCENE", "unknown scene '" + o.scene + "'");
  }
  return kOk;
}

}  // namespace

void addSynth(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("synth", "Write a synthetic scene with ground truth (deterministic for a seed)");
  auto o = std::make_shared<SynthOpts>();
  cmd->add_option("SCENE", o->scene, "Scene to generate")->required()->check(CLI::IsMember(synthSceneNames()));
  cmd->add_option("--seed", o->seed, "Random seed (same seed, same scene)")->capture_default_str();
  cmd->add_option("--points", o->points, "Approximate total point count (0 = the scene's default)");
  cmd->add_option("--out", o->out, "Map to write (.las .pcd .ply .csv .xyz)");
  cmd->add_option("--truth", o->truth, "Truth CSV to write");
  cmd->add_option("--origin", o->origin, "Original-frame origin X Y Z of the scene (default 500000 5000000 100)")
      ->expected(3);
  cmd->add_option("--noise", o->noise, "Sensor noise sd in metres (default: the scene's sensor)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--rows", o->wheat.rows, "wheat-plots: plot rows")->capture_default_str();
  cmd->add_option("--cols", o->wheat.cols, "wheat-plots: plots per row")->capture_default_str();
  cmd->add_option("--angle", o->wheat.angleDeg, "wheat-plots: trial rotation, degrees CCW from +x")
      ->capture_default_str();
  cmd->add_option("--plot-length", o->wheat.plotLengthM, "wheat-plots: plot size along the rows, m")
      ->capture_default_str();
  cmd->add_option("--plot-width", o->wheat.plotWidthM, "wheat-plots: plot size across the rows, m")
      ->capture_default_str();
  cmd->add_option("--alley", o->wheat.gapLengthM, "wheat-plots: gap between consecutive plots of a row, m")
      ->capture_default_str();
  cmd->add_option("--row-gap", o->wheat.gapWidthM, "wheat-plots: gap between rows of plots, m")
      ->capture_default_str();
  cmd->add_option("--min-height", o->wheat.minHeightM,
                  "wheat-plots: each plot's canopy top is drawn uniformly between this and --max-height, m")
      ->capture_default_str();
  cmd->add_option("--max-height", o->wheat.maxHeightM, "wheat-plots: see --min-height, m")->capture_default_str();
  cmd->add_option("--furrows", o->orchard.furrows, "orchard: number of furrows")->capture_default_str();
  cmd->add_option("--trees", o->orchard.treesPerFurrow, "orchard: trees per furrow")->capture_default_str();
  cmd->add_option("--week", o->pasture.week, "pasture: week of growth (1 = first flight)")->capture_default_str();
  cmd->callback([&run, cmd, o] { run = [cmd, o] { return runSynth(cmd, *o); }; });
}

}  // namespace cc::cli
