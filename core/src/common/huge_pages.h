// Fresh arrays of tens of megabytes (decoded coordinates, sort buffers, a down-sampled map) are paged in 4 KiB at a
// time on first write, and on a virtual machine those faults can cost more than the work done on the array: on
// the 2-core VM of issue 3, ~4 ms per MB in 4 KiB pages against ~0.3 ms per MB in 2 MiB pages. These helpers ask
// Linux for transparent huge pages ("madvise" mode, Debian's default) on such arrays before they are first
// written. Advice only: a no-op for small arrays, on other systems, when THP is off, or for memory already touched.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cc::detail {

inline void adviseHugePages(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t huge = uintptr_t(2) << 20;
  const uintptr_t a = (uintptr_t(p) + huge - 1) & ~(huge - 1), b = (uintptr_t(p) + bytes) & ~(huge - 1);
  if (b > a) ::madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

// The whole capacity of a vector (reserved, not yet written).
template <class T>
void adviseHugePages(const std::vector<T>& v) {
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

// Reserves room for n elements, advised before anything is written into the new block.
template <class Vector>
void reserveHuge(Vector& v, size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

// An uninitialised array of n trivially constructible T.
template <class T>
std::unique_ptr<T[]> freshArray(size_t n) {
  std::unique_ptr<T[]> a(new T[n]);
  adviseHugePages(a.get(), n * sizeof(T));
  return a;
}

}  // namespace cc::detail
