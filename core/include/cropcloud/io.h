// Reading and writing maps. The format is chosen from the file extension (readers also sniff the content: a LAZ
// file is recognised by its LASzip VLR and refused with a hint). Every writer writes a temporary file beside the
// target and renames it, so a failure never leaves a half file under the target name.
#pragma once
#include <cstdint>
#include <string>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

struct WriteOptions {
  int lasMinorVersion = 2;    // LAS 1.2 (point formats 0-3) or 1.4 (6-8); 1.4 is chosen automatically if needed
  double lasScale = 0.001;    // metres per LAS integer unit (1 mm)
};

// Reads any supported format: .las, .laz (refused), .pcd, .ply, .xyz/.txt/.csv/.asc/.pts.
Map readMap(const std::string& path, Progress& progress = noProgress());
void writeMap(const Map& map, const std::string& path, const WriteOptions& opt = {},
              Progress& progress = noProgress());

// LAS/LAZ -> LAS/LAZ (by out's extension) without a Map: every point record is kept byte for byte (same point
// format, record length, scale, offset, extra bytes, VLRs and EVLRs); counts and bounds are recomputed. Returns
// the number of points written.
uint64_t copyLasRecords(const std::string& in, const std::string& out, Progress& progress = noProgress());

// Lower-case extension without the dot ("las"), or "" when there is none.
std::string fileExtension(const std::string& path);

// Individual formats (the dispatchers above call these).
Map readLas(const std::string& path, Progress& progress = noProgress());
void writeLas(const Map& map, const std::string& path, const WriteOptions& opt = {},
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
