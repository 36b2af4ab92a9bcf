// Large buffers that a reader fills once (millions of coordinates) are page-faulted in 4 KiB at a time, and on a
// virtual machine those faults can cost more than the parsing itself. Where Linux offers transparent huge pages on
// request ("madvise" mode, Debian's default), asking for them before the first touch cuts the faults 512-fold.
#pragma once
#include <cstddef>
#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cc::formats {

// A hint only: does nothing for small buffers, other systems, or when the kernel declines.
inline void adviseHugePages(const void* data, size_t bytes) {
#ifdef __linux__
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

template <class Vector>
void reserveHuge(Vector& v, size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace cc::formats
