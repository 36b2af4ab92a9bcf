// The statistics of heightStatsOfValues on a plain span (internal to core): regionsHeights keeps every region's
// heights in one scratch array and takes each region's statistics in place.
#pragma once
#include <cstddef>

#include "cropcloud/heights.h"

namespace cc::detail {

// Throws Usage for percentiles outside [0, 100] or non-finite and for a non-finite pot height.
void checkHeightParams(const HeightStatsParams& params);
// n >= 1 values, params already checked; throws Processing when a value is not finite.
HeightStats heightStatsOfSpan(const float* values, size_t n, const HeightStatsParams& params);

}  // namespace cc::detail
