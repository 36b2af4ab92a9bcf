// Internals of Euclidean clustering shared by its layouts: per-point scratch arrays and the sparse column layout
// over a direct column table (euclidean_columns.cpp).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "common/huge_pages.h"

namespace cc::detail {

// Per-point scratch on huge pages where the kernel grants them: on a virtual machine first touches of 4 KiB
// pages cost as much as the clustering.
template <class T>
inline std::vector<T> clusterScratch(size_t n, T value = T()) {
  std::vector<T> v;
  detail::reserveHuge(v, n);
  v.resize(n, value);
  return v;
}

// Union-find root of every selection position by the column-table layout; empty when the table would be too
// large for the selection (the caller then uses the radix-sorted columns).
std::vector<uint32_t> rootsByColumnTable(const Map& map, const Indices& idx, double tol, const Eigen::Vector3f& lo,
                                         const Eigen::Vector3f& hi, Progress& progress);

}  // namespace cc::detail
