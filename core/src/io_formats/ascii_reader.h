// The ASCII point-table reader's in-memory entry (private to core). readAscii() maps the file and calls it; the
// libFuzzer target calls it on raw bytes, which is why ascii_reader.cpp includes no PCL and needs only
// core/src/common. The accepted layouts are described at cc::readAscii in ascii_reader.cpp.
#pragma once
#include <cstddef>
#include <string>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc::formats {

// Parses size bytes at data as an XYZ/TXT/CSV/ASC/PTS table. name is the file named in errors; format is stored in
// Map::format ("xyz", "csv", ...). Throws cc::Error (Input) with "line N: ..." for malformed content.
Map parseAscii(const char* data, size_t size, const std::string& name, const std::string& format,
               Progress& progress = noProgress());

}  // namespace cc::formats
