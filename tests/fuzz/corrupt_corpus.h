// The corrupted-file corpus: truncated and lying LAS files and broken ASCII tables, each of which a reader must
// refuse with a one-line Input error naming the file. Shared by the core test, the CLI test (exit code 2) and the
// fuzzers (as seeds). Built on tests/core/las_builder.h, independent of core's writer.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace cc::test {

struct CorruptCase {
  std::string fileName;  // e.g. "las_zero_scale.las"
  std::vector<uint8_t> bytes;
  std::string expectFragment;  // a piece of the message the reader should give (names the broken rule)
};
// GoogleTest prints parameters with this (otherwise CTest shows the case's raw bytes in every test name).
inline void PrintTo(const CorruptCase& c, std::ostream* os) { *os << c.fileName; }

// Every corrupted LAS variant, one per validation rule.
std::vector<CorruptCase> corruptLasCases();
// Broken ASCII point tables (non-numeric, ragged rows, only NaN coordinates, empty).
std::vector<CorruptCase> corruptAsciiCases();
// Writes all cases into dir (created if missing); returns the paths written.
std::vector<std::string> writeCorruptCorpus(const std::string& dir);
// A few valid small files (LAS of several formats, ASCII) for the fuzzers to mutate from.
std::vector<CorruptCase> validSeeds();

}  // namespace cc::test
