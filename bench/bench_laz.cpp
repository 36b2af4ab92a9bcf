// Prints LAZ decode speed (points per second) on one and on two threads for the largest LAZ oracles in
// ../shared/data/laz, each decoded repeatedly until a few seconds have passed. Also writes and reads back a 5-million-point
// map as LAZ in both codec families. Usage: bench_laz [laz-dir] [round-trip points] [scratch dir].
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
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

// A field-like map with every attribute the LAS writer keeps, UTM-sized offset.
cc::Map syntheticMap(size_t n) {
  cc::Map m;
  m.offset = {500000.0, 5000000.0, 200.0};
  m.points.reserve(n);
  uint32_t s = 12345;
  const auto next = [&s] { return s = s * 1664525u + 1013904223u; };
  for (size_t i = 0; i < n; ++i) {
    m.points.emplace_back(float(i % 2000) * 0.01f, float(i / 2000) * 0.01f, float(next() % 2000) * 0.001f);
    m.intensity.push_back(uint16_t(next() % 1000));
    m.classification.push_back(next() % 4 ? 1 : 2);
    m.numberOfReturns.push_back(2);
    m.returnNumber.push_back(uint8_t(1 + i % 2));
    m.rgb.push_back({uint16_t(next() % 65536), uint16_t(next() % 65536), uint16_t(next() % 65536)});
    m.gpsTime.push_back(1.0e5 + double(i) * 1e-5);
  }
  m.format = "synth";
  return m;
}

// Writes a map as LAZ in LAS 1.2 (point10 codecs) and 1.4 (point14 codecs), reads it back, checks it is
// lossless against the same map through plain LAS, and prints the speeds.
void roundTrip(size_t n, const std::string& dir) {
  const cc::Map m = syntheticMap(n);
  for (int minor : {2, 4}) {
    cc::WriteOptions wo;
    wo.lasMinorVersion = minor;
    const std::string laz = dir + "/bench_laz_roundtrip.laz", las = dir + "/bench_laz_roundtrip.las";
    auto t0 = std::chrono::steady_clock::now();
    cc::writeMap(m, laz, wo);
    const double write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    const cc::Map back = cc::readMap(laz);
    const double read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cc::writeMap(m, las, wo);
    const cc::Map plain = cc::readMap(las);
    const bool same = back.points == plain.points && back.offset == plain.offset && back.rgb == plain.rgb &&
                      back.intensity == plain.intensity && back.gpsTime == plain.gpsTime &&
                      back.classification == plain.classification && back.returnNumber == plain.returnNumber;
    std::FILE* f = std::fopen(laz.c_str(), "rb");
    std::fseek(f, 0, SEEK_END);
    const long lazBytes = std::ftell(f);
    std::fclose(f);
    std::printf("LAS 1.%d LAZ round trip of %zu points: write %.0f pts/s, read %.0f pts/s, %.2f bytes/point, %s\n",
                minor, n, double(n) / write, double(n) / read, double(lazBytes) / double(n),
                same ? "lossless" : "DIFFERS");
    std::remove(laz.c_str());
    std::remove(las.c_str());
  }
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
  const size_t n = argc > 2 ? size_t(std::stoull(argv[2])) : 5000000;
  try {
    roundTrip(n, argc > 3 ? argv[3] : ".");
  } catch (const std::exception& e) {
    std::printf("round trip failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
