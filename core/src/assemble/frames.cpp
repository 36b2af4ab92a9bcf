// Reading frames: a folder of frame files, one file split by a frame column, or seed 002's 2D range/angle scans.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "assemble/csv_rows.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

namespace fs = std::filesystem;

bool isFrameFile(const fs::path& p) {
  static const char* kinds[] = {"pcd", "ply", "las", "csv", "xyz", "txt", "asc", "pts"};
  const std::string e = fileExtension(p.string());
  return std::find_if(std::begin(kinds), std::end(kinds), [&](const char* k) { return e == k; }) != std::end(kinds);
}

void checkTiming(const FrameTiming& t) {
  if (!std::isfinite(t.frameRateHz) || t.frameRateHz < 0)
    throwUsage("--frame-rate", "the frame rate must be a positive number of frames per second");
  if (!std::isfinite(t.startTimeS)) throwUsage("--start-time", "the start time must be a number");
  for (double v : t.frameTimesS)
    if (!std::isfinite(v)) throwUsage("--frame-times", "a frame time is NaN or infinite");
}

// The time of frame k from the timing rules, NaN when none applies.
double frameTime(const FrameTiming& t, size_t k, const std::string& who) {
  if (!t.frameTimesS.empty()) {
    if (k >= t.frameTimesS.size())
      throwInput(who, "is frame " + std::to_string(k) + " but only " + std::to_string(t.frameTimesS.size()) +
                          " frame times were given");
    return t.frameTimesS[k];
  }
  if (t.frameRateHz > 0) return t.startTimeS + double(k) / t.frameRateHz;
  return NAN;
}

void finishFrame(Frame& f, const FrameTiming& t) {
  if (!t.usePointTimes) f.points.gpsTime.clear();
  if (f.points.hasGpsTime()) {
    for (double v : f.points.gpsTime)
      if (!std::isfinite(v)) throwInput(f.name, "a point has a NaN or infinite time");
  } else if (!std::isfinite(f.timeS)) {
    throwInput(f.name, "the frame has no time: its points carry none and no frame timing was given",
               "give --frame-rate (and --start-time) or --frame-times, or frames with a time column");
  }
}

}  // namespace

std::vector<Frame> loadFrames(const std::string& path, const FrameTiming& timing, Progress& progress) {
  checkTiming(timing);
  std::vector<Frame> frames;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.' && isFrameFile(e.path())) files.push_back(e.path());
    if (ec) throwInput(path, "cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty()) throwInput(path, "the folder holds no frame files (.pcd .ply .las .csv .xyz .txt)");
    if (!timing.frameTimesS.empty() && timing.frameTimesS.size() != files.size())
      throwInput(path, "the folder holds " + std::to_string(files.size()) + " frames but " +
                           std::to_string(timing.frameTimesS.size()) + " frame times were given");
    for (size_t k = 0; k < files.size(); ++k) {
      progress.check(double(k) / double(files.size()), "reading frames");
      Frame f;
      f.name = files[k].string();
      f.points = readMap(f.name);
      f.timeS = frameTime(timing, k, f.name);
      finishFrame(f, timing);
      frames.push_back(std::move(f));
    }
    return frames;
  }
  Map all = readMap(path, progress);
  auto col = std::find_if(all.extra.begin(), all.extra.end(), [&](const ScalarField& s) {
    std::string a = s.name, b = timing.frameColumn;
    for (char& c : a) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (char& c : b) c = char(std::tolower(static_cast<unsigned char>(c)));
    return a == b;
  });
  if (col == all.extra.end()) {
    Frame f;
    f.name = path;
    f.points = std::move(all);
    f.timeS = frameTime(timing, 0, path);
    if (f.points.hasGpsTime() && timing.usePointTimes) f.timeS = NAN;
    finishFrame(f, timing);
    frames.push_back(std::move(f));
    return frames;
  }
  // Split by the frame column, frames in increasing frame number, points in file order within each.
  const std::vector<double> ids = col->values;
  all.extra.erase(col);
  std::map<long long, Indices> groups;
  for (uint32_t i = 0; i < ids.size(); ++i) {
    const double v = ids[i];
    if (!std::isfinite(v) || v < 0 || v != std::floor(v) || v > 1e12)
      throwInput(path, "point " + std::to_string(i + 1) + " has frame number " + std::to_string(v) +
                           "; frame numbers must be whole numbers from 0");
    groups[static_cast<long long>(v)].push_back(i);
  }
  for (const auto& [k, idx] : groups) {
    Frame f;
    f.name = path + " frame " + std::to_string(k);
    f.points = all.subset(idx);
    f.timeS = frameTime(timing, size_t(k), f.name);
    finishFrame(f, timing);
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<Frame> readScans2dCsv(const std::string& path, const Scan2dParams& p, const FrameTiming& timing,
                                  Progress& progress) {
  checkTiming(timing);
  if (!std::isfinite(p.angleStartDeg) || !std::isfinite(p.angleIncrementDeg) || p.angleIncrementDeg == 0)
    throwUsage("--angle-increment", "the beam angles need a finite start and a non-zero increment", "seed 002: -120 and 0.25");
  if (!(p.minRangeM >= 0) || !(p.maxRangeM > p.minRangeM))
    throwUsage("--max-range", "the range limits must satisfy 0 <= min < max");
  auto rows = detail::readCsvRows(path);
  if (!rows.empty() && detail::csvIsHeader(rows[0])) rows.erase(rows.begin());
  if (rows.empty()) throwInput(path, "the file holds no scans");
  const bool timed = timing.frameRateHz <= 0 && timing.frameTimesS.empty();
  const size_t first = 1;
  if (rows[0].fields.size() <= first) throwInput(path, "line " + std::to_string(rows[0].line) + " holds no ranges");
  const size_t beams = rows[0].fields.size() - first;
  std::vector<Frame> frames;
  constexpr double kDeg = M_PI / 180;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (k % 256 == 0) progress.check(double(k) / double(rows.size()), "reading scans");
    const auto& row = rows[k];
    if (row.fields.size() != beams + first)
      throwInput(path, "line " + std::to_string(row.line) + " has " + std::to_string(row.fields.size()) +
                           " fields, the first scan " + std::to_string(beams + first));
    Frame f;
    f.name = path + " scan " + std::to_string(k) + " (line " + std::to_string(row.line) + ")";
    f.timeS = timed ? detail::csvNumber(path, row, 0) : frameTime(timing, k, f.name);
    if (!std::isfinite(f.timeS)) throwInput(path, "line " + std::to_string(row.line) + ": the scan's time is NaN");
    for (size_t i = 0; i < beams; ++i) {
      const double r = detail::csvNumber(path, row, first + i);
      if (!std::isfinite(r) || r < p.minRangeM || r > p.maxRangeM || r == 0) continue;
      const double h = (p.angleStartDeg + double(i) * p.angleIncrementDeg) * kDeg;
      f.points.points.emplace_back(float(r * std::sin(h)), float(r * std::cos(h)), 0.0f);
    }
    f.points.sourcePath = path;
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace cc
