#include "cropcloud/parallel.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/progress.h"
#include "cropcloud/threads.h"

namespace cc {

size_t chunkCount(size_t n, size_t chunk) {
  if (chunk == 0) throwUsage("chunk", "a parallel loop needs chunks of at least one item");
  return n / chunk + (n % chunk != 0);
}

unsigned chunkWorkers(size_t n, size_t chunk, unsigned threads) {
  const size_t chunks = chunkCount(n, chunk);
  const unsigned limit = threads ? threads : maxThreads();
  return unsigned(std::max<size_t>(1, std::min<size_t>(limit, chunks)));
}

void parallelChunks(size_t n, size_t chunk, const ChunkBody& body, unsigned threads) {
  ChunkRun run;
  run.threads = threads;
  parallelChunks(n, chunk, run,
                 [&body](unsigned, size_t b, size_t e, const std::atomic<bool>& stop) { body(b, e, stop); });
}

void parallelChunks(size_t n, size_t chunk, const ChunkRun& run, const WorkerChunkBody& body) {
  const size_t chunks = chunkCount(n, chunk);
  if (chunks == 0) return;
  const unsigned workers = chunkWorkers(n, chunk, run.threads);
  std::atomic<size_t> next{0}, finished{0};
  std::atomic<bool> stop{false};
  std::mutex failure;
  size_t failedChunk = SIZE_MAX;  // the lowest chunk that threw; chunks for a cancel through progress
  std::exception_ptr error;
  auto fail = [&](size_t c) {
    {
      std::lock_guard<std::mutex> lock(failure);
      if (c < failedChunk) failedChunk = c, error = std::current_exception();
    }
    stop.store(true);
  };
  auto work = [&](unsigned worker) {
    while (!stop.load()) {
      if (worker == 0 && run.progress) {
        try {
          const double share = double(finished.load()) / double(chunks);
          run.progress->check(run.progressFrom + (run.progressTo - run.progressFrom) * share, run.stage);
        } catch (...) {
          fail(chunks);
          return;
        }
      }
      // Handed out in order: every chunk below a failing one has started before it, so the lowest failure is
      // the one a serial loop would have met first, among the chunks that ran.
      const size_t c = next.fetch_add(1);
      if (c >= chunks) return;
      try {
        body(worker, c * chunk, std::min(n, c * chunk + chunk), stop);
      } catch (...) {
        fail(c);
        return;
      }
      finished.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (unsigned w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(work, w);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the workers running take the chunks left, with the same result
    }
  }
  work(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cc
