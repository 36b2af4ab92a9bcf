// The one way core, its readers and writers and the GUI's views run a loop on several threads: [0, n) in chunks of
// a fixed size, handed out in order to up to threads workers (the calling thread is one of them). Chunk boundaries
// depend only on n and the chunk size, never on the thread count, so a body that writes only its own chunk's
// output (or per-chunk partial results merged in chunk order afterwards) gives the same result on any number of
// threads: the promise of threads.h.
#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <string_view>

namespace cc {

class Progress;

// How many chunks [0, n) has in chunks of `chunk` items: ceil(n / chunk) (0 when n is 0). chunk >= 1.
size_t chunkCount(size_t n, size_t chunk);

// How many workers a run over n items in chunks of `chunk` uses at most: threads (0: maxThreads(), i.e.
// setMaxThreads, CROPCLOUD_THREADS or every hardware thread), but no more than there are chunks, and at least 1.
// For sizing per-worker scratch buffers; never let a result depend on it.
unsigned chunkWorkers(size_t n, size_t chunk, unsigned threads = 0);

// body(begin, end, stop) for every chunk [begin, end) of [0, n): begin = c * chunk, end = min(n, begin + chunk).
// Chunks start in ascending order; each runs exactly once unless the run stops. When a body throws, stop turns
// true, no further chunk starts (long bodies may poll stop and return early), and once every worker has finished
// the exception of the lowest chunk that threw is rethrown. With one worker the chunks run in order on the calling
// thread. threads: as chunkWorkers. Throws Usage for chunk 0.
using ChunkBody = std::function<void(size_t begin, size_t end, const std::atomic<bool>& stop)>;
void parallelChunks(size_t n, size_t chunk, const ChunkBody& body, unsigned threads = 0);

// The options of the fuller form below.
struct ChunkRun {
  unsigned threads = 0;          // as chunkWorkers
  Progress* progress = nullptr;  // when set: checked on the calling thread before each chunk it takes, with the
                                 // share of chunks finished mapped onto [progressFrom, progressTo]; a cancel
                                 // stops the run like a body's exception (a body's own exception wins)
  std::string_view stage;        // the stage named to progress
  double progressFrom = 0, progressTo = 1;
};

// As above, and body learns which worker runs it: worker in [0, chunkWorkers(n, chunk, run.threads)), 0 being the
// calling thread. A worker runs one chunk at a time, so scratch memory indexed by worker needs no lock; which
// worker gets which chunk varies from run to run.
using WorkerChunkBody = std::function<void(unsigned worker, size_t begin, size_t end, const std::atomic<bool>& stop)>;
void parallelChunks(size_t n, size_t chunk, const ChunkRun& run, const WorkerChunkBody& body);

}  // namespace cc
