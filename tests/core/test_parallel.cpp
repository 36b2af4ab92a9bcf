// parallelChunks (cropcloud/parallel.h): chunk boundaries fixed by (n, chunk) whatever the thread count, every
// chunk run once, the lowest failing chunk's exception rethrown after the run stops, the stop flag seen by
// running chunks, progress and cancel on the calling thread only, worker indices within chunkWorkers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/parallel.h"
#include "cropcloud/progress.h"

namespace cc {
namespace {

struct Range {
  size_t begin = 0, end = 0;
  int calls = 0;
};

// Every chunk's [begin, end) and how often it ran, indexed by begin / chunk.
std::vector<Range> chunksSeen(size_t n, size_t chunk, unsigned threads) {
  std::vector<Range> seen((n + chunk - 1) / chunk + 1);
  std::mutex m;
  parallelChunks(
      n, chunk,
      [&](size_t b, size_t e, const std::atomic<bool>&) {
        std::lock_guard<std::mutex> lock(m);
        Range& r = seen.at(b / chunk);
        r.begin = b, r.end = e, ++r.calls;
      },
      threads);
  return seen;
}

TEST(ParallelChunks, BoundariesDependOnlyOnTheSizeAndTheChunk) {
  for (const auto& [n, chunk] : {std::pair<size_t, size_t>{1000, 7}, {1001, 1}, {5, 64}, {4096, 1024}}) {
    // By hand: c * chunk up to the next multiple or n.
    const size_t chunks = (n + chunk - 1) / chunk;
    EXPECT_EQ(chunkCount(n, chunk), chunks);
    for (unsigned threads : {1u, 2u, 7u}) {
      const std::vector<Range> seen = chunksSeen(n, chunk, threads);
      for (size_t c = 0; c < chunks; ++c) {
        ASSERT_EQ(seen[c].calls, 1) << "n " << n << " chunk " << c << " on " << threads << " threads";
        EXPECT_EQ(seen[c].begin, c * chunk);
        EXPECT_EQ(seen[c].end, std::min(n, (c + 1) * chunk));
      }
      EXPECT_EQ(seen[chunks].calls, 0);
    }
  }
}

TEST(ParallelChunks, NothingRunsForNoItemsAndAZeroChunkIsRefused) {
  int calls = 0;
  parallelChunks(
      0, 16, [&](size_t, size_t, const std::atomic<bool>&) { ++calls; }, 4);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(chunkCount(0, 16), 0u);
  try {
    parallelChunks(10, 0, [&](size_t, size_t, const std::atomic<bool>&) { ++calls; });
    FAIL() << "a zero chunk was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  EXPECT_EQ(calls, 0);
}

TEST(ParallelChunks, WorkersAreCappedByTheChunksAndTheLimit) {
  EXPECT_EQ(chunkWorkers(100, 10, 3), 3u);
  EXPECT_EQ(chunkWorkers(100, 50, 8), 2u);
  EXPECT_EQ(chunkWorkers(0, 10, 8), 1u);
  for (unsigned threads : {1u, 2u, 7u}) {
    const unsigned workers = chunkWorkers(70, 1, threads);
    std::vector<std::atomic<int>> busy(workers);
    std::atomic<bool> overlap{false}, outside{false}, callerIsNotZero{false};
    const std::thread::id caller = std::this_thread::get_id();
    parallelChunks(70, 1, {threads}, [&](unsigned w, size_t, size_t, const std::atomic<bool>&) {
      if (w >= workers) {
        outside = true;
        return;
      }
      if (busy[w]++ != 0) overlap = true;  // one chunk at a time per worker: scratch by worker needs no lock
      if ((w == 0) != (std::this_thread::get_id() == caller)) callerIsNotZero = true;
      --busy[w];
    });
    EXPECT_FALSE(outside) << threads;
    EXPECT_FALSE(overlap) << threads;
    EXPECT_FALSE(callerIsNotZero) << threads;
  }
}

// Chunks 2 and 5 throw: chunk 2 always starts before chunk 5 (chunks start in order) and never looks at stop,
// so its exception is the one rethrown on any thread count.
TEST(ParallelChunks, TheLowestFailingChunksExceptionIsRethrown) {
  for (unsigned threads : {1u, 2u, 7u}) {
    try {
      parallelChunks(
          10 * 9, 9,
          [](size_t b, size_t, const std::atomic<bool>&) {
            if (b / 9 == 5) throw std::runtime_error("chunk 5");
            if (b / 9 == 2) throw std::runtime_error("chunk 2");
          },
          threads);
      FAIL() << "no exception on " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk 2") << threads << " threads";
    }
  }
}

TEST(ParallelChunks, OneThreadRunsTheChunksInOrderAndStopsAtTheFirstFailure) {
  std::vector<size_t> ran;
  EXPECT_THROW(parallelChunks(
                   100, 10,
                   [&](size_t b, size_t, const std::atomic<bool>&) {
                     ran.push_back(b);
                     if (b == 30) throw std::runtime_error("chunk 3");
                   },
                   1),
               std::runtime_error);
  EXPECT_EQ(ran, (std::vector<size_t>{0, 10, 20, 30}));
}

// Chunk 0 throws; every other chunk waits for the stop flag before it returns, so once chunk 0 has failed no
// chunk may start: at most one chunk per worker ever runs, and each waiting chunk saw stop turn true. A broken
// flag would leave the waiters spinning: they give up after many rounds and the test fails instead of hanging.
TEST(ParallelChunks, AnExceptionSetsTheStopFlagAndNoFurtherChunkStarts) {
  for (unsigned threads : {2u, 7u}) {
    std::atomic<int> started{0}, sawStop{0}, gaveUp{0};
    try {
      parallelChunks(
          1000, 1,
          [&](size_t b, size_t, const std::atomic<bool>& stop) {
            ++started;
            if (b == 0) throw std::runtime_error("chunk 0");
            if (gaveUp.load()) return;  // the flag is broken: fail soon rather than wait in every chunk
            for (long spin = 0; !stop.load(); ++spin)
              if (spin > 100000000L) {
                ++gaveUp;
                return;
              } else {
                std::this_thread::yield();
              }
            ++sawStop;
          },
          threads);
      FAIL() << "no exception on " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk 0");
    }
    EXPECT_EQ(gaveUp.load(), 0) << threads << " threads";
    EXPECT_LE(started.load(), int(threads)) << threads << " threads";
    EXPECT_EQ(sawStop.load(), started.load() - 1) << threads << " threads";
  }
}

// Cancels on the fourth check; records which thread reported.
class CancelAfter : public Progress {
 public:
  explicit CancelAfter(int checks) : left_(checks) {}
  void report(double fraction, std::string_view stage) override {
    if (std::this_thread::get_id() != caller_) offThread_ = true;
    fractions.push_back(fraction);
    EXPECT_EQ(stage, "chunks");
  }
  bool cancelled() const override { return --left_ < 0; }
  std::vector<double> fractions;
  bool offThread_ = false;

 private:
  mutable int left_;
  std::thread::id caller_ = std::this_thread::get_id();
};

TEST(ParallelChunks, ProgressIsCheckedOnTheCallingThreadAndACancelStopsTheRun) {
  CancelAfter progress(3);
  std::vector<size_t> ran;
  ChunkRun run{1, &progress, "chunks", 0.5, 1.0};
  try {
    parallelChunks(40, 10, run, [&](unsigned, size_t b, size_t, const std::atomic<bool>&) { ran.push_back(b); });
    FAIL() << "the cancel was not thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
  }
  EXPECT_EQ(ran, (std::vector<size_t>{0, 10, 20}));
  EXPECT_EQ(progress.fractions, (std::vector<double>{0.5, 0.625, 0.75, 0.875}));

  CancelAfter calm(1 << 30);
  ChunkRun many{7, &calm, "chunks", 0, 1};
  std::atomic<int> count{0};
  parallelChunks(5000, 1, many, [&](unsigned, size_t, size_t, const std::atomic<bool>&) { ++count; });
  EXPECT_EQ(count.load(), 5000);
  EXPECT_FALSE(calm.offThread_);
  EXPECT_FALSE(calm.fractions.empty());
  EXPECT_TRUE(std::is_sorted(calm.fractions.begin(), calm.fractions.end()));
}

}  // namespace
}  // namespace cc
