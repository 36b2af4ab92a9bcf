// Internal knobs of the voxel grid for tests, which turn them to run every path on small clouds; the answer is the
// same either way. Words of at most the split bits (40) are stored in 5 bytes; wider ones in 8, and selections
// of more than the one-round points then sort in two rounds of bucket ranges (half the words at a time).
#pragma once
#include <cstddef>

namespace cc::detail {

// Sets the largest selection sorted in one round; returns the previous value.
size_t setVoxelOneRoundPoints(size_t points);
// Sets the widest word stored in 5 bytes (0: always 8); returns the previous value.
int setVoxelSplitWordBits(int bits);

}  // namespace cc::detail
