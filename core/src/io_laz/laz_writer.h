// Writing a Map as LAZ: the LAS writer builds the header (compression bit set), the VLRs (with the LASzip
// VLR) and each raw record; this streams the records through the chunk encoder, chunk batch by batch, and
// finishes with the chunk table, all through writeAtomically.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "io_laz/laz_encoder.h"

namespace cc {

// Fills the raw LAS record of point index (info.recordLength() bytes).
using LazRecordFiller = std::function<void(size_t index, uint8_t* record)>;

void writeLazFile(const Map& map, const std::string& path, const std::vector<uint8_t>& header,
                  const std::vector<uint8_t>& vlrs, const LazInfo& info, const LazRecordFiller& fill,
                  Progress& progress, const LazWriteOptions& opt = {});

}  // namespace cc
