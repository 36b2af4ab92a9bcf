// Running a routine on a fixed number of parts, one thread each (internal to core). Callers split their work so
// that every part writes only its own output and merge the parts in part order, which keeps results independent
// of how many parts ran.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

#include "cropcloud/threads.h"

namespace cc::detail {

// requested (0 = maxThreads(): --threads, CROPCLOUD_THREADS or every core) capped so that each part gets at
// least minPerPart items of n.
inline unsigned partCount(unsigned requested, size_t n, size_t minPerPart) {
  const unsigned cores = requested > 0 ? requested : maxThreads();
  const size_t byWork = std::max<size_t>(1, n / std::max<size_t>(1, minPerPart));
  return unsigned(std::min<size_t>(cores, byWork));
}

// Calls body(part, stop) for every part in [0, parts): part 0 on the calling thread (so it may report progress),
// the others on their own threads. stop turns true once a part has thrown, so long bodies can give up early; the
// exception of the lowest failing part is rethrown after every thread has joined.
inline void runParts(unsigned parts, const std::function<void(unsigned, const std::atomic<bool>&)>& body) {
  if (parts <= 1) {
    std::atomic<bool> never{false};
    body(0, never);
    return;
  }
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> errors(parts);
  auto run = [&](unsigned part) {
    try {
      body(part, stop);
    } catch (...) {
      errors[part] = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned p = 1; p < parts; ++p) pool.emplace_back(run, p);
  } catch (...) {  // no thread to be had: let the started parts stop, then report
    stop = true;
    for (auto& t : pool) t.join();
    throw;
  }
  run(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace cc::detail
