// Fresh arrays of tens of megabytes (sort buffers, a down-sampled map) can cost more in first-touch page faults
// than in the work done on them: on the 2-core VM of issue 3, touching new memory took ~4 ms per MB in 4 KiB pages
// and ~0.3 ms per MB in 2 MiB pages. These helpers ask Linux for transparent huge pages on such arrays before they
// are first written (advice only: a no-op where THP is off, on other systems, or for memory already touched).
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
  const uintptr_t huge = uintptr_t(2) << 20;
  if (bytes < 2 * huge) return;
  const uintptr_t a = (uintptr_t(p) + huge - 1) & ~(huge - 1), b = (uintptr_t(p) + bytes) & ~(huge - 1);
  if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

// An uninitialised array of n trivially constructible T.
template <class T>
std::unique_ptr<T[]> freshArray(size_t n) {
  std::unique_ptr<T[]> a(new T[n]);
  adviseHugePages(a.get(), n * sizeof(T));
  return a;
}

// Reserves room for n elements in an empty vector, advised before anything is written into it.
template <class T>
void reserveFresh(std::vector<T>& v, size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
}

}  // namespace cc::detail
