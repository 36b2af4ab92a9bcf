// Uninitialised scratch memory for the tens of megabytes a pass over a large map writes once (internal to core).
// Fresh 4 KiB pages cost a fault each on first touch, about 12 us on the VMs cropcloud is benchmarked on, i.e.
// 3 ms per megabyte: more than the work that fills them. On Linux large arrays therefore come straight from mmap
// with transparent huge pages advised (one fault per 2 MiB); elsewhere, or when that fails, from new[].
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cc::detail {

template <class T>
class ScratchArray {
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                "ScratchArray holds plain values only");

 public:
  ScratchArray() = default;
  explicit ScratchArray(size_t n) { allocate(n); }
  ~ScratchArray() { release(); }
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  ScratchArray(ScratchArray&& o) noexcept { swap(o); }
  ScratchArray& operator=(ScratchArray&& o) noexcept {
    if (this != &o) release(), swap(o);
    return *this;
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  size_t size() const { return size_; }

  // Doubles the capacity (at least to n), keeping the first used values.
  void grow(size_t n, size_t used) {
    ScratchArray bigger(std::max(n, 2 * size_));
    if (used) std::memcpy(bigger.data_, data_, used * sizeof(T));
    *this = std::move(bigger);
  }

 private:
  static constexpr size_t kHuge = size_t(2) << 20;

  void allocate(size_t n) {
    size_ = n;
    if (n == 0) return;
#ifdef __linux__
    const size_t bytes = n * sizeof(T);
    if (bytes >= kHuge) {
      mapped_ = (bytes + kHuge - 1) / kHuge * kHuge;
      void* p = mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p != MAP_FAILED) {
#ifdef MADV_HUGEPAGE
        madvise(p, mapped_, MADV_HUGEPAGE);
#endif
        data_ = static_cast<T*>(p);
        return;
      }
      mapped_ = 0;
    }
#endif
    heap_.reset(new T[n]);
    data_ = heap_.get();
  }

  void release() {
#ifdef __linux__
    if (mapped_) munmap(data_, mapped_);
#endif
    heap_.reset();
    data_ = nullptr;
    size_ = mapped_ = 0;
  }

  void swap(ScratchArray& o) {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(mapped_, o.mapped_);
    std::swap(heap_, o.heap_);
  }

  T* data_ = nullptr;
  size_t size_ = 0, mapped_ = 0;
  std::unique_ptr<T[]> heap_;
};

}  // namespace cc::detail
