#include "cli/common.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <exception>
#include <iostream>

#include "cropcloud/error.h"

namespace cc::cli {

StderrProgress::StderrProgress() : tty_(::isatty(STDERR_FILENO) == 1) {}

StderrProgress::~StderrProgress() {
  if (tty_ && lastPermille_ >= 0) std::fputs("\r\033[K", stderr);
}

void StderrProgress::report(double fraction, std::string_view stage) {
  if (!tty_) return;
  const int permille = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0);
  if (permille / 5 == lastPermille_ / 5 && stage == lastStage_) return;
  lastPermille_ = permille;
  lastStage_ = std::string(stage);
  constexpr int width = 30;
  const int filled = permille * width / 1000;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r\033[K[%s] %5.1f%% %s", bar.c_str(), permille / 10.0, lastStage_.c_str());
  std::fflush(stderr);
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    std::cerr << "cropcloud-cli: " << e.what() << "\n";
    switch (e.kind()) {
      case ErrorKind::Input: return kBadInput;
      case ErrorKind::Usage: return kUsage;
      default: return kFailed;
    }
  } catch (const std::bad_alloc&) {
    std::cerr << "cropcloud-cli: out of memory\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "cropcloud-cli: " << e.what() << "\n";
    return kFailed;
  }
}

void addUnitsOption(CLI::App& cmd, std::string& units) {
  cmd.add_option("--units", units,
                 "Unit of maps that cannot say theirs (PLY, PCD, ASCII, LAS without a CRS unit): mm, cm, m, ft, "
                 "us-ft. The map is converted to metres on read; parameters, tables and written maps are then in "
                 "metres. A file whose CRS names another unit is refused")
      ->check(CLI::IsMember(declarableUnitNames()));
}

Map readMapIn(const std::string& path, const std::string& units, Progress& progress) {
  ReadOptions o;
  o.units = units;
  Map map = readMap(path, o, progress);
  // The GUI asks; the CLI cannot, so it says so before measuring (a millimetre plant read as metres is a metre-tall
  // object sampled every few "centimetres": thousands of "plants", a 20 m scale bar). The shape is checked first:
  // the spacing costs a neighbour search.
  if (units.empty() && map.unitSource == "assumed" && map.crs.empty()) {
    const Bounds b = localBounds(map);
    const Eigen::Vector3d e = b.valid ? Eigen::Vector3d(b.max - b.min) : Eigen::Vector3d::Zero();
    if (b.valid && e.minCoeff() >= 0.2 * e.maxCoeff() && looksLikeMillimetres(map, medianPointSpacing(map)))
      std::cerr << "warning: " << path << " does not say its unit and looks like millimetres read as metres ("
                << e.x() << " x " << e.y() << " x " << e.z()
                << " m): give --units mm if it is in millimetres, or --units m to read it as metres\n";
  }
  return map;
}

WriteReport writeMapOut(const Map& map, const std::string& path, Progress& progress) {
  const WriteReport r = writeMap(map, path, {}, progress);
  if (r.las && !r.quantization.note.empty()) std::cerr << "warning: " << path << ": " << r.quantization.note << "\n";
  return r;
}

std::string exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace cc::cli
