// cropcloud-cli: the cropcloud core run headless. Each subcommand lives in cli/<name>.cpp.
#include <CLI/CLI.hpp>

#include "cli/common.h"
#include "cropcloud/threads.h"

int main(int argc, char** argv) {
  CLI::App app{"cropcloud-cli: LiDAR maps of fields, plots and trees, headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cropcloud-cli " CROPCLOUD_VERSION);  // the CMake project version
  unsigned threads = 0;
  app.add_option("--threads", threads,
                 "Threads for the parallel routines (default: CROPCLOUD_THREADS or every hardware thread); "
                 "results are identical for any count")
      ->check(CLI::Range(1, 1024));
  app.fallthrough();  // --threads may also follow the subcommand's name
  cc::cli::Runner run;
  cc::cli::addInfo(app, run);
  cc::cli::addConvert(app, run);
  cc::cli::addSynth(app, run);
  cc::cli::addGround(app, run);
  cc::cli::addPlots(app, run);
  cc::cli::addHeights(app, run);
  cc::cli::addPlants(app, run);
  cc::cli::addTrees(app, run);
  cc::cli::addEvaluate(app, run);
  cc::cli::addRun(app, run);
  cc::cli::addAlign(app, run);
  cc::cli::addAssemble(app, run);
  cc::cli::addGrowth(app, run);
  cc::cli::addFilter(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cc::cli::kUsage;
  }
  if (threads) cc::setMaxThreads(threads);
  return cc::cli::guarded(run);
}
