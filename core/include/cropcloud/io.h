// Reading and writing maps. The format is chosen from the file extension (readers also sniff the content: a LAZ
// file is recognised by its LASzip VLR and decoded by io_laz). Every writer writes a temporary file beside the
// target and renames it, so a failure never leaves a half file under the target name.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct ReadOptions {
  // The unit of a file that cannot say its own (units.h: "mm", "cm", "m", "ft", "us-ft"; "" = none declared):
  // the map is converted to metres on read. A CRS that names another unit is refused (Error(Input)).
  std::string units;
};

struct WriteOptions {
  int lasMinorVersion = 2;  // LAS 1.2 (point formats 0-3) or 1.4 (6-8); 1.4 is chosen automatically if needed
  double lasScale = 0;      // map units per LAS integer on every axis; 0 = lasQuantizationFor's choice
};

// How a LAS/LAZ writer turns coordinates into integers: original = X * scale + offset per axis.
struct LasQuantization {
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  enum class Origin { Source, Chosen, Requested };
  Origin origin = Origin::Chosen;  // Source: the LAS file's own grid; Chosen: from the points; Requested: the option
  double medianSpacing = 0;        // Chosen: the map's median point spacing the scale was derived from
  uint64_t mergedPoints = 0;       // distinct points that share a LAS coordinate (the int32 range left no finer scale)
  std::string note;                // what a caller should tell the user ("" when nothing is lost)
};
// The LAS grid writeLas uses for map:
// - the map's own LAS grid (Map::lasScale/lasOffset: read from LAS, kept through crop, voxel and recentre) when every
//   point fits its int32 range; a scale that no longer fits keeps the scale with the map's offset as LAS offset;
// - otherwise (PLY, PCD, ASCII, synthetic maps) a scale from the 1-2-5 series: the coarsest that keeps the
//   quantisation error (half a step on each axis, sqrt(3)/2 steps in 3D) below 1 % of the median point spacing,
//   never coarser than 1 mm, refined until no two distinct points share a LAS coordinate; the offset is the
//   map's. A scale finer than the int32 range allows is not used: the finest that fits is, and note and
//   mergedPoints say what that costs. Coordinates that do not fit even at 1 mm are refused (Error(Processing)).
// opt.lasScale > 0 forces that scale (with the map's offset).
LasQuantization lasQuantizationFor(const Map& map, const WriteOptions& opt = {});
// "0.0001 m" / "0.001 ft", per axis when they differ.
std::string describeLasScale(const LasQuantization& q, const std::string& unitSymbol = "m");

// What writeMap wrote: for LAS/LAZ outputs, the grid it used.
struct WriteReport {
  bool las = false;
  LasQuantization quantization;
};

// Reads any supported format: .las, .laz, .pcd, .ply, .xyz/.txt/.csv/.asc/.pts.
Map readMap(const std::string& path, Progress& progress = noProgress());
Map readMap(const std::string& path, const ReadOptions& options, Progress& progress = noProgress());
WriteReport writeMap(const Map& map, const std::string& path, const WriteOptions& opt = {},
                     Progress& progress = noProgress());

// What copyLasRecords may change while copying: which records, and the header's offsets.
struct LasCopyOptions {
  // Keep only the records whose original-frame x, y lie in [min, max] (inclusive), every height; unset: all.
  bool crop = false;
  Eigen::Vector2d cropMin = Eigen::Vector2d::Zero(), cropMax = Eigen::Vector2d::Zero();
  // Subtracted from the header's offsets (a recentre): the integers stay, original' = original - shift exactly
  // up to the double sum in the header.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
};
// LAS/LAZ -> LAS/LAZ (by out's extension) without a Map: every point record is kept byte for byte (same point
// format, record length, scale, offset, extra bytes, VLRs and EVLRs); counts and bounds are recomputed. Returns
// the number of points written.
uint64_t copyLasRecords(const std::string& in, const std::string& out, Progress& progress = noProgress());
uint64_t copyLasRecords(const std::string& in, const std::string& out, const LasCopyOptions& options,
                        Progress& progress = noProgress());
// The original-frame bounds of the records copyLasRecords would keep (the crop applied), from one pass over them;
// valid = false when none is kept.
Bounds lasRecordBounds(const std::string& in, const LasCopyOptions& options, Progress& progress = noProgress());

// Lower-case extension without the dot ("las"), or "" when there is none.
std::string fileExtension(const std::string& path);

// Individual formats (the dispatchers above call these).
Map readLas(const std::string& path, Progress& progress = noProgress());
LasQuantization writeLas(const Map& map, const std::string& path, const WriteOptions& opt = {},
                         Progress& progress = noProgress());
// PCD (ascii, binary, binary_compressed) and PLY (ascii, binary either endian) are parsed by PCL; float or double
// x/y/z, packed rgb or red/green/blue, intensity, label/classification; other scalar fields go to Map::extra.
// PCD/PLY writers are binary and use double x/y/z when floats could not hold 1 mm (|coordinate| >= 16384).
Map readPcd(const std::string& path, Progress& progress = noProgress());
void writePcd(const Map& map, const std::string& path, Progress& progress = noProgress());
Map readPly(const std::string& path, Progress& progress = noProgress());
void writePly(const Map& map, const std::string& path, Progress& progress = noProgress());
// XYZ/TXT/CSV/ASC/PTS, separator sniffed, columns by header name; without a header 3 columns = x y z,
// 4 = + intensity, 6 = + r g b, 7 = + intensity r g b (full rules in core/src/io_formats/ascii_reader.cpp).
Map readAscii(const std::string& path, Progress& progress = noProgress());
void writeCsv(const Map& map, const std::string& path, Progress& progress = noProgress());

// Writes through path + ".tmp-XXXX" and renames on success; on any exception the temporary is removed.
// The callback receives the temporary path.
template <class F>
void writeAtomically(const std::string& path, F&& writeTo);
void atomicRename(const std::string& tmp, const std::string& path);
std::string temporaryPathFor(const std::string& path);
void removeQuietly(const std::string& path);

template <class F>
void writeAtomically(const std::string& path, F&& writeTo) {
  const std::string tmp = temporaryPathFor(path);
  try {
    writeTo(tmp);
    atomicRename(tmp, path);
  } catch (...) {
    removeQuietly(tmp);
    throw;
  }
}

}  // namespace cc
