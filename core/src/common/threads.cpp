#include "cropcloud/threads.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>

namespace cc {
namespace {

std::atomic<unsigned> chosen{0};

unsigned fromEnvironmentOrHardware() {
  if (const char* env = std::getenv("CROPCLOUD_THREADS")) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    // A malformed value is ignored rather than fatal: the variable only tunes speed, never results.
    if (end != env && *end == '\0' && v > 0 && v <= 1024) return unsigned(v);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

unsigned maxThreads() {
  const unsigned n = chosen.load(std::memory_order_relaxed);
  if (n) return n;
  static const unsigned fallback = fromEnvironmentOrHardware();
  return fallback;
}

void setMaxThreads(unsigned n) { chosen.store(n, std::memory_order_relaxed); }

}  // namespace cc
