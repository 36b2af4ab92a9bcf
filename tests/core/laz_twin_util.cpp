#include "core/laz_twin_util.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace cc::test {

namespace {
uint16_t u16(const std::vector<uint8_t>& b, size_t at) { return uint16_t(b.at(at) | (b.at(at + 1) << 8)); }
uint32_t u32(const std::vector<uint8_t>& b, size_t at) { return uint32_t(u16(b, at)) | (uint32_t(u16(b, at + 2)) << 16); }
uint64_t u64(const std::vector<uint8_t>& b, size_t at) { return uint64_t(u32(b, at)) | (uint64_t(u32(b, at + 4)) << 32); }
}  // namespace

LasHeaderFacts readHeaderFacts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  LasHeaderFacts f;
  f.bytes.assign(std::istreambuf_iterator<char>(in), {});
  const auto& b = f.bytes;
  const uint8_t minor = b.at(25);
  const uint16_t headerSize = u16(b, 94);
  f.pointOffset = u32(b, 96);
  const uint32_t vlrs = u32(b, 100);
  f.recordLength = u16(b, 105);
  f.pointCount = minor >= 4 && u32(b, 107) == 0 ? u64(b, 247) : u32(b, 107);
  size_t at = headerSize;
  for (uint32_t i = 0; i < vlrs; ++i) {
    const uint16_t record = u16(b, at + 18), length = u16(b, at + 20);
    if (std::memcmp(&b.at(at + 2), "laszip encoded", 14) == 0 && record == 22204)
      f.lazVlr.assign(b.begin() + long(at + 54), b.begin() + long(at + 54 + length));
    at += 54 + size_t(length);
  }
  return f;
}

std::vector<uint8_t> pointBlock(const LasHeaderFacts& f) {
  const size_t n = size_t(f.pointCount) * f.recordLength;
  if (f.pointOffset + n > f.bytes.size()) throw std::runtime_error("twin point block past end");
  return {f.bytes.begin() + f.pointOffset, f.bytes.begin() + long(f.pointOffset + n)};
}

}  // namespace cc::test
