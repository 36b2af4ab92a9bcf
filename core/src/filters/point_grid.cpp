#include "filters/point_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "cropcloud/error.h"
#include "cropcloud/threads.h"

namespace cc::detail {

void parallelFor(size_t n, const std::function<void(size_t, size_t)>& body, size_t chunk) {
  if (n == 0) return;
  const size_t chunks = (n + chunk - 1) / chunk;
  const size_t threads = std::min<size_t>(maxThreads(), chunks);
  if (threads <= 1) {
    body(0, n);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      const size_t c = next.fetch_add(1);
      if (c >= chunks || failed.load()) return;
      try {
        body(c * chunk, std::min(n, (c + 1) * chunk));
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cc::detail
