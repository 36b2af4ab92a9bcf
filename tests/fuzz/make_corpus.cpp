// Writes the fuzzers' starting corpus: valid seeds and every corrupted case, LAS and ASCII in separate folders.
#include <cstdio>
#include <filesystem>

#include <random>

#include "core/las_builder.h"
#include "fuzz/corrupt_corpus.h"
#include "io_laz/laz_encoder.h"

namespace {

// fuzz_laz inputs: selector byte, 16-bit count, point-data section. Each format is seeded with a valid section,
// the same without its chunk table (pointer -1), and that one cut inside its last chunk.
void writeLazSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::mt19937 rng(5);
  const struct {
    uint8_t pf, extra;
  } formats[] = {{1, 0}, {3, 2}, {7, 1}, {8, 0}};
  static const uint8_t order[] = {0, 1, 2, 3, 6, 7, 8};  // fuzz_laz's format table
  static const uint16_t base[] = {20, 28, 26, 34, 0, 0, 30, 36, 38};
  for (const auto& f : formats) {
    // The selector with this format, these extra bytes and chunk size 51 (bits 5-7 = 1).
    uint8_t selector = 32;
    while (order[selector % 7] != f.pf || (selector >> 3) % 4 != f.extra) ++selector;
    const uint16_t rl = uint16_t(base[f.pf] + f.extra);
    const uint16_t n = 120;
    std::vector<uint8_t> records(size_t(n) * rl);
    for (auto& b : records) b = uint8_t(rng() % 8 ? rng() % 4 : rng());
    cc::LazWriteOptions wo;
    wo.chunkSize = 51;  // what selector bits 5-7 = 1 give fuzz_laz
    const cc::LazInfo info = cc::lazInfoForPointFormat(f.pf, rl, wo);
    const std::vector<uint8_t> section = cc::encodeLazPoints(records.data(), n, info, 0, wo);
    std::vector<uint8_t> input = {selector, uint8_t(n & 0xFF), uint8_t(n >> 8)};
    input.insert(input.end(), section.begin(), section.end());
    const std::string name = "pf" + std::to_string(f.pf);
    cc::test::writeBytes((dir / (name + "_valid.lazsection")).string(), input);
    uint64_t table = 0;
    for (int i = 7; i >= 0; --i) table = table << 8 | input[3 + size_t(i)];
    std::vector<uint8_t> noTable(input.begin(), input.begin() + long(3 + table));
    for (int i = 0; i < 8; ++i) noTable[3 + size_t(i)] = 0xFF;
    cc::test::writeBytes((dir / (name + "_no_table.lazsection")).string(), noTable);
    noTable.resize(noTable.size() - 40);
    cc::test::writeBytes((dir / (name + "_no_table_cut.lazsection")).string(), noTable);
  }
}

}  // namespace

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
  writeLazSeeds(dir / "laz");
  return 0;
}
