// A test-side LAS byte builder, written from the ASPRS tables independently of core's writer, so reader tests do
// not check the reader against itself. Also used by the corrupted-file corpus generator.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace cc::test {

struct LasSpec {
  int minor = 2;
  int pointFormat = 1;
  int recordLength = 28;
  uint64_t count = 0;
  std::array<double, 3> scale{0.001, 0.001, 0.001}, offset{500000, 5000000, 0};
  std::array<double, 3> min{0, 0, 0}, max{0, 0, 0};
  bool ccddGap = false;  // LAS 1.0 point-data start signature
  struct Record {
    std::string user;
    uint16_t id;
    std::vector<uint8_t> data;
  };
  std::vector<Record> vlrs, evlrs;
  std::vector<uint8_t> points;  // count * recordLength bytes
};

template <class T>
inline void poke(std::vector<uint8_t>& b, size_t at, T v) {
  if (b.size() < at + sizeof v) b.resize(at + sizeof v);
  std::memcpy(&b[at], &v, sizeof v);
}

inline void pokeText(std::vector<uint8_t>& b, size_t at, const std::string& s) {
  for (size_t i = 0; i < s.size(); ++i) b[at + i] = static_cast<uint8_t>(s[i]);
}

inline std::vector<uint8_t> buildLas(const LasSpec& s) {
  const size_t hs = s.minor <= 2 ? 227 : s.minor == 3 ? 235 : 375;
  std::vector<uint8_t> b(hs, 0);
  pokeText(b, 0, "LASF");
  b[24] = 1;
  b[25] = static_cast<uint8_t>(s.minor);
  pokeText(b, 26, "test builder");
  poke<uint16_t>(b, 94, static_cast<uint16_t>(hs));
  b[104] = static_cast<uint8_t>(s.pointFormat);
  poke<uint16_t>(b, 105, static_cast<uint16_t>(s.recordLength));
  const bool legacyOk = s.pointFormat < 6 && s.count <= 0xFFFFFFFFu;
  poke<uint32_t>(b, 107, legacyOk ? static_cast<uint32_t>(s.count) : 0u);
  for (int k = 0; k < 3; ++k) {
    poke<double>(b, 131 + 8 * k, s.scale[k]);
    poke<double>(b, 155 + 8 * k, s.offset[k]);
    poke<double>(b, 179 + 16 * k, s.max[k]);
    poke<double>(b, 187 + 16 * k, s.min[k]);
  }
  if (s.minor >= 4) poke<uint64_t>(b, 247, s.count);
  for (const auto& v : s.vlrs) {
    const size_t at = b.size();
    b.resize(at + 54, 0);
    pokeText(b, at + 2, v.user);
    poke<uint16_t>(b, at + 18, v.id);
    poke<uint16_t>(b, at + 20, static_cast<uint16_t>(v.data.size()));
    b.insert(b.end(), v.data.begin(), v.data.end());
  }
  poke<uint32_t>(b, 100, static_cast<uint32_t>(s.vlrs.size()));
  if (s.ccddGap) b.push_back(0xCC), b.push_back(0xDD);
  poke<uint32_t>(b, 96, static_cast<uint32_t>(b.size()));
  b.insert(b.end(), s.points.begin(), s.points.end());
  if (s.minor >= 4 && !s.evlrs.empty()) {
    poke<uint64_t>(b, 235, b.size());
    poke<uint32_t>(b, 243, static_cast<uint32_t>(s.evlrs.size()));
    for (const auto& v : s.evlrs) {
      const size_t at = b.size();
      b.resize(at + 60, 0);
      pokeText(b, at + 2, v.user);
      poke<uint16_t>(b, at + 18, v.id);
      poke<uint64_t>(b, at + 20, v.data.size());
      b.insert(b.end(), v.data.begin(), v.data.end());
    }
  }
  return b;
}

// One extra-bytes descriptor (LASF_Spec record 4 entry, 192 bytes).
inline std::vector<uint8_t> extraDescriptor(const std::string& name, uint8_t type, uint8_t options, double scale = 1,
                                            double offset = 0) {
  std::vector<uint8_t> d(192, 0);
  d[2] = type;
  d[3] = options;
  pokeText(d, 4, name);
  poke<double>(d, 112, scale);
  poke<double>(d, 136, offset);
  return d;
}

// A small valid file: n points of format 1 on a UTM-sized grid, with matching header bounds.
inline LasSpec smallPf1(uint64_t n = 10) {
  LasSpec s;
  s.count = n;
  s.points.assign(n * 28, 0);
  for (uint64_t i = 0; i < n; ++i) {
    std::vector<uint8_t> r(28, 0);
    poke<int32_t>(r, 0, static_cast<int32_t>(1000 * i));
    poke<int32_t>(r, 4, static_cast<int32_t>(2000 * i));
    poke<int32_t>(r, 8, static_cast<int32_t>(10 * i));
    r[14] = 1 | (1 << 3);
    r[15] = 2;
    std::copy(r.begin(), r.end(), s.points.begin() + static_cast<long>(28 * i));
  }
  s.min = {500000, 5000000, 0};
  s.max = {500000 + (n ? n - 1 : 0) * 1.0, 5000000 + (n ? n - 1 : 0) * 2.0, (n ? n - 1 : 0) * 0.01};
  return s;
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& b) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fwrite(b.data(), 1, b.size(), f);
  std::fclose(f);
}

}  // namespace cc::test
