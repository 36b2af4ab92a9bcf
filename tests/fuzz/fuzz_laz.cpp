// libFuzzer target for the LAZ codec: the first byte picks a point format's LASzip items (point10 v2 or
// point14 v3 family), the next two give a point count (its top bit switches point10 formats to compressor 1
// with version 1 items), and the rest is taken as the point-data section (chunk-table pointer, chunks, chunk
// table; a pointer of -1 without a table takes the sequential path). The only acceptable failure is a cc::Error.
#include <cstddef>
#include <cstdint>

#include "cropcloud/error.h"
#include "io_laz/laz_decoder.h"
#include "io_laz/laz_encoder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  static const uint8_t formats[] = {0, 1, 2, 3, 6, 7, 8};
  const uint8_t pf = formats[data[0] % 7];
  const uint16_t extra = uint16_t((data[0] >> 3) % 4);  // 0-3 extra bytes: BYTE / BYTE14 items
  static const uint16_t base[] = {20, 28, 26, 34, 0, 0, 30, 36, 38};
  try {
    cc::LazWriteOptions wo;
    wo.chunkSize = 1u + (data[0] >> 5) * 50u;
    cc::LazInfo info = cc::lazInfoForPointFormat(pf, uint16_t(base[pf] + extra), wo);
    const uint64_t count = uint64_t(data[1]) | uint64_t(data[2] & 0x7F) << 8;
    if ((data[2] & 0x80) && pf <= 3) {
      info.compressor = 1;
      for (auto& it : info.items) it.version = 1;
    }
    cc::LazMemorySource src(data + 3, size - 3, "fuzz.laz");
    cc::LazDecodeOptions opt;
    opt.threads = 1;
    cc::decodeLazPoints(src, info, {0, count, uint16_t(info.recordLength())}, [](const uint8_t*, size_t) {},
                        cc::noProgress(), opt);
  } catch (const cc::Error&) {
  }
  return 0;
}
