// File I/O of the plot module, apart from the pure JSON code so the latter links without the map readers.
#include <fstream>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/plots.h"

namespace cc {

PlotGrid readPlotGrid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the plot grid file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return plotGridFromJson(ss.str(), path);
}

void writePlotGrid(const PlotGrid& grid, const std::string& path) { writeTextFile(path, plotGridToJson(grid) + "\n"); }

void writeTextFile(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throwInput(path, "cannot create the file", "check the folder exists and is writable");
    out << text;
    out.flush();
    if (!out) throwInput(path, "write failed", "is the disk full?");
  });
}

}  // namespace cc
