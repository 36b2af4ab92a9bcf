// The small parallel-for used by the filters and ground models (fixed chunks, so no result depends on the number
// of threads).
#pragma once
#include <cstddef>
#include <functional>

namespace cc::detail {

// Runs body(begin, end) over [0, n) in fixed chunks on up to maxThreads() threads. Chunks do not depend
// on the thread count; bodies must write only to their own range.
void parallelFor(size_t n, const std::function<void(size_t, size_t)>& body, size_t chunk = 16384);

}  // namespace cc::detail
