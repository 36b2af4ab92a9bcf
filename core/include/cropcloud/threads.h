// How many threads the core's parallel routines may use. Every parallel routine splits its work into pieces that
// do not depend on the thread count (parallelChunks, cropcloud/parallel.h) and combines them in a fixed order, so
// results are identical for any limit; the limit exists for batch jobs sharing a machine and for the tests that
// prove that identity.
#pragma once

namespace cc {

// The limit in force: set by setMaxThreads, else the environment variable CROPCLOUD_THREADS (a positive
// integer), else the machine's hardware threads. Always >= 1.
unsigned maxThreads();
// 0 restores the default (CROPCLOUD_THREADS or the hardware count).
void setMaxThreads(unsigned n);

}  // namespace cc
