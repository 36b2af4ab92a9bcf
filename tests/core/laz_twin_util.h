// Test-side reading of LAS/LAZ headers with plain offset math (independent of the code under test), to
// compare decoded LAZ point records with an uncompressed twin's.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cc::test {

struct LasHeaderFacts {
  std::vector<uint8_t> bytes;  // the whole file
  uint32_t pointOffset = 0;
  uint16_t recordLength = 0;
  uint64_t pointCount = 0;
  std::vector<uint8_t> lazVlr;  // payload of the LASzip VLR, empty when there is none
};

LasHeaderFacts readHeaderFacts(const std::string& path);
// The twin's point block: count * record length bytes from the point offset.
std::vector<uint8_t> pointBlock(const LasHeaderFacts& f);

}  // namespace cc::test
