// Internal knob of the voxel grid for tests: selections larger than this many points are sorted in two rounds of
// bucket ranges (half the sort words at a time). Tests lower it to run the rounds on small clouds; the answer is
// the same either way.
#pragma once
#include <cstddef>

namespace cc::detail {

// Sets the largest selection sorted in one round; returns the previous value.
size_t setVoxelOneRoundPoints(size_t points);

}  // namespace cc::detail
