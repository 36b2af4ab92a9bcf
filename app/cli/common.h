// Shared plumbing of the cropcloud-cli subcommands: exit codes, error reporting, the stderr progress bar.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "cropcloud/io.h"
#include "cropcloud/progress.h"
#include "cropcloud/units.h"

namespace cc::cli {

enum ExitCode { kOk = 0, kUsage = 1, kBadInput = 2, kFailed = 3 };

// Draws a one-line bar on stderr when stderr is a terminal; silent otherwise.
class StderrProgress : public Progress {
 public:
  StderrProgress();
  ~StderrProgress() override;
  void report(double fraction, std::string_view stage) override;

 private:
  bool tty_;
  int lastPermille_ = -1;
  std::string lastStage_;
};

// Runs body, mapping cc::Error and other exceptions to one line on stderr and an exit code.
int guarded(const std::function<int()>& body);

// --units UNIT on a subcommand that reads maps: the unit of files that cannot say theirs (units.h); maps are then
// converted to metres on read, and every parameter and table of the subcommand is in metres.
void addUnitsOption(CLI::App& cmd, std::string& units);
// readMap with the declared unit ("" = none): the one way subcommands read maps.
Map readMapIn(const std::string& path, const std::string& units, Progress& progress);
// writeMap, telling on stderr what a LAS output could not keep (LasQuantization::note).
WriteReport writeMapOut(const Map& map, const std::string& path, Progress& progress);
// A number as the shortest text that reads back to the same double (coordinates, shifts: they must round-trip).
std::string exact(double v);

// Every subcommand registers itself here: add options to the subcommand and set `run`.
using Runner = std::function<int()>;
void addInfo(CLI::App& app, Runner& run);
void addConvert(CLI::App& app, Runner& run);
void addSynth(CLI::App& app, Runner& run);
void addGround(CLI::App& app, Runner& run);
void addPlots(CLI::App& app, Runner& run);
void addHeights(CLI::App& app, Runner& run);
void addPlants(CLI::App& app, Runner& run);
void addTrees(CLI::App& app, Runner& run);
void addEvaluate(CLI::App& app, Runner& run);
void addRun(CLI::App& app, Runner& run);
void addAlign(CLI::App& app, Runner& run);
void addAssemble(CLI::App& app, Runner& run);
void addGrowth(CLI::App& app, Runner& run);
void addFilter(CLI::App& app, Runner& run);

}  // namespace cc::cli
