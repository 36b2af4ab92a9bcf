// The voxel grid's sort paths, chosen by the selection's size and word width; tests pick other thresholds to run
// every path on small clouds (the answer is the same either way). Words of at most splitWordBits are stored in 5
// bytes, wider ones in 8, and selections of more than oneRoundPoints then sort in two rounds of bucket ranges
// (half the words at a time).
#pragma once
#include <cstddef>

#include "cropcloud/filters.h"

namespace cc::detail {

struct VoxelGridPaths {
  size_t oneRoundPoints = size_t(1) << 21;  // the largest selection sorted in one round (memory: issue 3)
  int splitWordBits = 40;                   // the widest word stored in 5 bytes (0: always 8)
};

// voxelGrid with the given paths instead of the defaults.
Map voxelGridWith(const Map& map, const Indices& idx, const VoxelGridParams& params, const VoxelGridPaths& paths,
                  Progress& progress = noProgress());
Map voxelGridWith(const Map& map, const VoxelGridParams& params, const VoxelGridPaths& paths,
                  Progress& progress = noProgress());

}  // namespace cc::detail
