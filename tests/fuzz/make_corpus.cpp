// Writes the fuzzers' starting corpus: valid seeds and every corrupted case, LAS and ASCII in separate folders.
#include <cstdio>
#include <filesystem>

#include "core/las_builder.h"
#include "fuzz/corrupt_corpus.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_corpus DIR\n");
    return 1;
  }
  const std::filesystem::path dir = argv[1];
  for (const char* sub : {"las", "ascii"}) std::filesystem::create_directories(dir / sub);
  auto put = [&](const cc::test::CorruptCase& c) {
    const bool las = c.fileName.size() > 4 && c.fileName.substr(c.fileName.size() - 4) == ".las";
    cc::test::writeBytes((dir / (las ? "las" : "ascii") / c.fileName).string(), c.bytes);
  };
  for (const auto& c : cc::test::validSeeds()) put(c);
  for (const auto& c : cc::test::corruptLasCases()) put(c);
  for (const auto& c : cc::test::corruptAsciiCases()) put(c);
  return 0;
}
