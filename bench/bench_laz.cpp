// Prints LAZ decode speed (points per second) on one and on two threads for the largest LAZ oracles in
// ../shared/data/laz, each decoded repeatedly until a few seconds have passed. Usage: bench_laz [laz-dir].
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cropcloud/error.h"
#include "io_laz/laz_decoder.h"

namespace {

struct Input {
  std::string path;
  cc::LazInfo info;
  cc::LazPointLayout layout;
};

uint32_t u32(const std::vector<uint8_t>& b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
}

// Header math only (the LAS reader is not needed to time the decoder).
Input load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), {});
  if (b.size() < 227) throw std::runtime_error("not a LAS file: " + path);
  Input x;
  x.path = path;
  x.layout.pointDataOffset = u32(b, 96);
  x.layout.recordLength = uint16_t(b[105] | b[106] << 8);
  x.layout.pointCount = u32(b, 107);
  if (b[25] >= 4 && x.layout.pointCount == 0) x.layout.pointCount = u32(b, 247) | uint64_t(u32(b, 251)) << 32;
  size_t at = uint16_t(b[94] | b[95] << 8);
  for (uint32_t i = 0, n = u32(b, 100); i < n && at + 54 <= b.size(); ++i) {
    const uint16_t len = uint16_t(b[at + 20] | b[at + 21] << 8);
    const uint16_t rec = uint16_t(b[at + 18] | b[at + 19] << 8);
    if (cc::isLazVlr(reinterpret_cast<const char*>(&b[at + 2]), rec))
      x.info = cc::parseLazVlr(&b[at + 54], len, path);
    at += 54 + len;
  }
  return x;
}

struct Speed {
  double wall = 0, cpu = 0;  // points per wall-clock second and per second of process CPU time
};

// The machine may be shared, so CPU time is printed beside wall time: it shows the decoder's own cost.
Speed pointsPerSecond(const Input& x, unsigned threads, double minSeconds, int& rounds) {
  cc::LazFileSource src(x.path);
  cc::LazDecodeOptions opt;
  opt.threads = threads;
  uint64_t points = 0, checksum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  double elapsed = 0;
  rounds = 0;
  do {
    cc::decodeLazPoints(src, x.info, x.layout, [&](const uint8_t* r, size_t n) {
      points += n;
      checksum += r[0];
    }, cc::noProgress(), opt);
    ++rounds;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (elapsed < minSeconds);
  if (checksum == 1) std::puts("");  // keeps the sink from being optimised away
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return {double(points) / elapsed, double(points) / cpu};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(CC_BENCH_SHARED_DIR) + "/data/laz";
  const char* names[] = {"pf3_autzen_trim", "pf7_autzen_trim", "pf6_rand_c20k", "pf1_extrabytes_mixedconifer_c10k",
                         "pf8_terrascan_c10k"};
  std::printf("LAZ decode speed (points per second); files in %s\n", dir.c_str());
  std::printf("%-34s %8s %12s %12s %8s %14s\n", "file", "points", "1 thread", "2 threads", "speedup",
              "per CPU-second");
  for (const char* name : names) {
    try {
      const Input x = load(dir + "/" + name + ".laz");
      int r1 = 0, r2 = 0;
      const Speed one = pointsPerSecond(x, 1, 2.0, r1);
      const Speed two = pointsPerSecond(x, 2, 2.0, r2);
      std::printf("%-34s %8llu %12.0f %12.0f %7.2fx %14.0f\n", name,
                  static_cast<unsigned long long>(x.layout.pointCount), one.wall, two.wall, two.wall / one.wall,
                  one.cpu);
    } catch (const std::exception& e) {
      std::printf("%-36s skipped: %s\n", name, e.what());
    }
  }
  return 0;
}
