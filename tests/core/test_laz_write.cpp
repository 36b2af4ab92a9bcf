// LAZ writing: records compressed by our writer must decode to exactly the same records. Synthetic records
// (known content, every point format we write, several scanner channels, GPS jumps, extra bytes) need no
// shared data; the oracles' twin records are round-tripped too when ../shared is present.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/laz_twin_util.h"
#include "core/test_util.h"
#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/laz_decoder.h"
#include "io_laz/laz_encoder.h"

namespace cc {
namespace {

std::vector<uint8_t> roundTrip(const std::vector<uint8_t>& recs, uint8_t pf, uint16_t rl, uint32_t chunk,
                               LazInfo* used = nullptr) {
  LazWriteOptions wo;
  wo.chunkSize = chunk;
  const LazInfo info = lazInfoForPointFormat(pf, rl, wo);
  // Through the VLR bytes, as a reader would see it.
  const std::vector<uint8_t> vlr = lazVlrPayload(info);
  const LazInfo parsed = parseLazVlr(vlr.data(), vlr.size(), "written.laz");
  if (used) *used = parsed;
  const uint64_t n = recs.size() / rl;
  const uint64_t offset = 375;  // any point-data offset; the table pointer is absolute
  std::vector<uint8_t> file(offset, 0xAB);
  const std::vector<uint8_t> section = encodeLazPoints(recs.data(), n, parsed, offset, wo);
  file.insert(file.end(), section.begin(), section.end());
  LazMemorySource src(file.data(), file.size(), "written.laz");
  std::vector<uint8_t> out;
  decodeLazPoints(src, parsed, {offset, n, rl}, [&](const uint8_t* r, size_t c) { out.insert(out.end(), r, r + c * rl); });
  return out;
}

// Plausible but varied records: coordinates walking like a scan line, returns 1..n, several scanner
// channels (point14), GPS times that repeat, step, and jump by more than 32 bits, RGB/NIR and extra bytes.
std::vector<uint8_t> synthRecords(uint8_t pf, uint16_t rl, size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> recs(n * rl);
  int32_t x = 500000000, y = -7000, z = 1234;
  double t = 1.0e8;
  const bool p14 = pf >= 6;
  for (size_t i = 0; i < n; ++i) {
    uint8_t* r = &recs[i * rl];
    const int mode = int(rng() % 16);
    if (mode != 0) {  // mode 0 repeats the previous point exactly
      x += int32_t(rng() % 200) - 50;
      y += int32_t(rng() % 9) - 4;
      z += int32_t(rng() % 41) - 20;
      if (mode == 1) x = int32_t(rng());  // a wild jump
    }
    laz::storeU32(r, uint32_t(x));
    laz::storeU32(r + 4, uint32_t(y));
    laz::storeU32(r + 8, uint32_t(z));
    laz::storeU16(r + 12, uint16_t(mode == 2 ? rng() : 300 + rng() % 20));
    const uint8_t returns = uint8_t(1 + rng() % (p14 ? 15 : 7)), ret = uint8_t(1 + rng() % returns);
    if (p14) {
      r[14] = uint8_t(ret | (returns << 4));
      const uint8_t channel = uint8_t((i / 37) % 4 == 3 ? rng() % 4 : (i / 37) % 2);
      r[15] = uint8_t((rng() % 16) | (channel << 4) | ((rng() % 2) << 6) | ((rng() % 8 == 0) << 7));
      r[16] = uint8_t(rng() % 8 ? 2 : rng());
      r[17] = uint8_t(rng() % 4);
      laz::storeU16(r + 18, uint16_t(int16_t(int(rng() % 3000) - 1500)));
      laz::storeU16(r + 20, uint16_t(rng() % 32 ? 17 : rng()));
    } else {
      r[14] = uint8_t(ret | (returns << 3) | ((rng() % 2) << 6) | ((rng() % 8 == 0) << 7));
      r[15] = uint8_t(rng() % 8 ? 2 : rng());
      r[16] = uint8_t(int8_t(int(rng() % 60) - 30));
      r[17] = uint8_t(rng() % 4);
      laz::storeU16(r + 18, uint16_t(rng() % 32 ? 17 : rng()));
    }
    size_t at = p14 ? 22 : 20;
    if (p14 || pf == 1 || pf == 3) {
      const int g = int(rng() % 10);
      if (g < 3) t += 1e-5;
      else if (g < 5) t += 3e-5;
      else if (g == 5) t += 1.0e6;  // differences beyond 32 bits of the double's integer pattern
      else if (g == 6) t -= 0.5;
      uint64_t bits;
      std::memcpy(&bits, &t, 8);
      laz::storeU64(r + at, bits);
      at += 8;
    }
    if (pf == 2 || pf == 3 || pf == 7 || pf == 8) {
      const bool grey = rng() % 4 == 0;
      const uint16_t red = uint16_t(rng() % 3 ? 40000 + rng() % 300 : rng());
      laz::storeU16(r + at, red);
      laz::storeU16(r + at + 2, grey ? red : uint16_t(red + rng() % 700));
      laz::storeU16(r + at + 4, grey ? red : uint16_t(rng()));
      at += 6;
    }
    if (pf == 8) {
      laz::storeU16(r + at, uint16_t(rng() % 2 ? 1000 : rng()));
      at += 2;
    }
    for (; at < rl; ++at) r[at] = uint8_t(rng() % 3 ? i : rng());
  }
  return recs;
}

struct Format {
  uint8_t pf;
  uint16_t rl;
};

TEST(LazWrite, SyntheticRecordsRoundTripInEveryFormat) {
  for (const Format f : {Format{0, 20}, Format{1, 28}, Format{2, 26}, Format{3, 34}, Format{3, 41}, Format{6, 30},
                         Format{7, 36}, Format{8, 38}, Format{8, 45}, Format{1, 36}}) {
    const std::vector<uint8_t> all = synthRecords(f.pf, f.rl, 20011, 5u + f.pf);
    for (uint32_t chunk : {1u, 7u, 5000u, 50000u}) {
      // Tiny chunks pay the model set-up per chunk, so they get a shorter run.
      const std::vector<uint8_t> recs(all.begin(), chunk < 100 ? all.begin() + 301 * f.rl : all.end());
      LazInfo info;
      const std::vector<uint8_t> back = roundTrip(recs, f.pf, f.rl, chunk, &info);
      ASSERT_EQ(back.size(), recs.size());
      size_t diff = 0;
      while (diff < back.size() && back[diff] == recs[diff]) ++diff;
      EXPECT_EQ(diff, back.size()) << "pf " << int(f.pf) << " rl " << f.rl << " chunk " << chunk << ": record "
                                   << diff / f.rl << " byte " << diff % f.rl;
      EXPECT_EQ(info.compressor, f.pf >= 6 ? 3 : 2);
    }
  }
}

TEST(LazWrite, RefusesFormatsItCannotWrite) {
  EXPECT_THROW(lazInfoForPointFormat(11, 80), Error);
  EXPECT_THROW(lazInfoForPointFormat(9, 58), Error);  // shorter than format 9's 59 bytes
  EXPECT_THROW(lazInfoForPointFormat(3, 30), Error);  // shorter than format 3's 34 bytes
}

// Wave packet descriptors as a full-waveform scanner writes them: packets back to back (offset + size), a
// few repeats, jumps and moves past 4 GB, sizes and return points that mostly stay.
void putWavePackets(std::vector<uint8_t>& recs, uint16_t rl, size_t at, uint32_t seed) {
  std::mt19937 rng(seed);
  uint64_t offset = 60;
  uint32_t size = 256;
  float ret = 1234.5f;
  for (size_t i = 0; i * rl < recs.size(); ++i) {
    uint8_t* w = &recs[i * rl + at];
    const int kind = int(rng() % 10);
    if (kind == 0) offset += 0;
    else if (kind == 1) offset += rng() % 100000;
    else if (kind == 2) offset += uint64_t(5) << 32;
    else offset += size;
    if (rng() % 8 == 0) size = 128 + rng() % 512;
    if (rng() % 4 == 0) ret = float(rng() % 5000) * 0.25f;
    w[0] = uint8_t(rng() % 16 ? 1 : 2);
    laz::storeU64(w + 1, offset);
    laz::storeU32(w + 9, size);
    float xyz[4] = {ret, float(rng() % 100) * 1e-4f, -1e-4f, float(rng() % 3) * 0.5f};
    std::memcpy(w + 13, xyz, 16);
  }
}

TEST(LazWrite, WavePacketFormatsRoundTrip) {
  // Formats 4, 5, 9, 10 are 1, 3, 6, 8 plus a 29-byte wave packet (and here 2 extra bytes after it).
  for (const Format f : {Format{4, 59}, Format{5, 65}, Format{9, 61}, Format{10, 69}}) {
    static const uint8_t basePf[] = {0, 0, 0, 0, 1, 3, 0, 0, 0, 6, 8};
    static const uint16_t baseLen[] = {0, 0, 0, 0, 28, 34, 0, 0, 0, 30, 38};
    std::vector<uint8_t> recs = synthRecords(basePf[f.pf], f.rl, 12007, 17u + f.pf);
    putWavePackets(recs, f.rl, baseLen[f.pf], f.pf);
    for (uint32_t chunk : {5000u, 50000u}) {
      LazInfo info;
      const std::vector<uint8_t> back = roundTrip(recs, f.pf, f.rl, chunk, &info);
      size_t diff = 0;
      while (diff < back.size() && diff < recs.size() && back[diff] == recs[diff]) ++diff;
      EXPECT_EQ(diff, recs.size()) << "pf " << int(f.pf) << " chunk " << chunk << ": record " << diff / f.rl
                                   << " byte " << diff % f.rl;
      const LazItemType wave = f.pf < 6 ? LazItemType::Wavepacket13 : LazItemType::Wavepacket14;
      ASSERT_GE(info.items.size(), 2u);
      EXPECT_EQ(info.items[info.items.size() - 2].type, wave) << int(f.pf);
      EXPECT_EQ(info.items[info.items.size() - 2].version, f.pf < 6 ? 1 : 3);
    }
  }
}

TEST(LazWrite, OracleRecordsRoundTrip) {
  CC_REQUIRE_SHARED(dir, "laz");
  for (const char* name : {"pf1_extrabytes_mixedconifer_c10k", "pf3_autzen_trim", "pf6_rand_c20k", "pf7_autzen_trim",
                           "pf8_terrascan", "pf3_extrabytes"}) {
    const test::LasHeaderFacts twin = test::readHeaderFacts(dir + "/" + name + ".las");
    const std::vector<uint8_t> recs = test::pointBlock(twin);
    const uint8_t pf = twin.bytes[104] & 0x3F;
    EXPECT_TRUE(roundTrip(recs, pf, twin.recordLength, 50000) == recs) << name;
  }
}

}  // namespace
}  // namespace cc
