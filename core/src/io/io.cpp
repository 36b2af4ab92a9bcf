#include "cropcloud/io.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "cropcloud/error.h"
#include "cropcloud/units.h"

namespace cc {

std::string fileExtension(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const auto dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return {};
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {
bool isAsciiExtension(const std::string& ext) {
  return ext == "xyz" || ext == "txt" || ext == "csv" || ext == "asc" || ext == "pts";
}
}  // namespace

Map readMap(const std::string& path, Progress& progress) { return readMap(path, ReadOptions{}, progress); }

Map readMap(const std::string& path, const ReadOptions& options, Progress& progress) {
  if (!options.units.empty()) declaredLengthUnit(options.units);  // a typo is refused before the file is read
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throwInput(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throwInput(path, "is a folder, not a point-cloud file");
  const std::string ext = fileExtension(path);
  Map m;
  if (ext == "las" || ext == "laz")
    m = readLas(path, progress);
  else if (ext == "pcd")
    m = readPcd(path, progress);
  else if (ext == "ply")
    m = readPly(path, progress);
  else if (isAsciiExtension(ext))
    m = readAscii(path, progress);
  else
    throwInput(path, "unknown file type '." + ext + "'", "supported: .las .laz .pcd .ply .xyz .txt .csv .asc .pts");
  m.sourcePath = path;
  m.validate();
  applyDeclaredUnit(m, options.units);
  return m;
}

WriteReport writeMap(const Map& map, const std::string& path, const WriteOptions& opt, Progress& progress) {
  map.validate();
  const std::string ext = fileExtension(path);
  WriteReport report;
  if (ext == "las" || ext == "laz") {  // writeLas compresses when the extension is .laz
    report.las = true;
    report.quantization = writeLas(map, path, opt, progress);
  } else if (ext == "pcd")
    writePcd(map, path, progress);
  else if (ext == "ply")
    writePly(map, path, progress);
  else if (isAsciiExtension(ext))
    writeCsv(map, path, progress);
  else
    throwUsage(path, "unknown output type '." + ext + "'", "use .las .pcd .ply .csv .xyz .txt");
  return report;
}

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void atomicRename(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throwProcessing(path, "could not move the written file into place: " + ec.message());
}

void removeQuietly(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

}  // namespace cc
