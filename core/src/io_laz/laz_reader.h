// Opening a LAZ file as a Map: the LAS header is parsed by io_las, the LASzip VLR found among its VLRs, and the
// decoded records handed chunk by chunk to the LAS record decoder (appendLasRecords), so compressed and
// decompressed copies of the whole file never coexist.
#pragma once
#include <string>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "io_las/las_format.h"

namespace cc {

// Reads the points of a compressed LAS file whose header h was parsed from src.
Map readLazPoints(las::Source& src, const las::Header& h, const std::string& path, Progress& progress);

}  // namespace cc
