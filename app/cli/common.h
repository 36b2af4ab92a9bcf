// Shared plumbing of the cropcloud-cli subcommands: exit codes, error reporting, the stderr progress bar.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "cropcloud/progress.h"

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
