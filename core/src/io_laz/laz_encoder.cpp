#include "io_laz/laz_encoder.h"

#include <algorithm>

#include "cropcloud/parallel.h"
#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/int_codec.h"
#include "io_laz/item_encoders.h"

namespace cc {

LazInfo lazInfoForPointFormat(uint8_t pf, uint16_t rl, const LazWriteOptions& opt) {
  static const uint16_t baseSize[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  if (pf > 10)
    throwUsage("point format", "LAZ writing supports LAS point formats 0-10, not " + std::to_string(pf));
  if (rl < baseSize[pf])
    throwUsage("record length", "record length " + std::to_string(rl) + " is shorter than point format " +
                                    std::to_string(pf) + " needs (" + std::to_string(baseSize[pf]) + ")");
  if (opt.chunkSize == 0 || opt.chunkSize == LazInfo::kVariableChunks)
    throwUsage("chunk size", "LAZ chunk size must be between 1 and 4294967294");
  LazInfo info;
  info.versionMajor = 3;
  info.versionMinor = 4;
  info.chunkSize = opt.chunkSize;
  const auto add = [&](LazItemType t, uint16_t size, uint16_t version) { info.items.push_back({t, size, version}); };
  if (pf <= 5) {
    info.compressor = 2;
    add(LazItemType::Point10, 20, 2);
    if (pf != 0 && pf != 2) add(LazItemType::GpsTime11, 8, 2);
    if (pf == 2 || pf == 3 || pf == 5) add(LazItemType::Rgb12, 6, 2);
    if (pf >= 4) add(LazItemType::Wavepacket13, 29, 1);
    if (rl > baseSize[pf]) add(LazItemType::Byte, uint16_t(rl - baseSize[pf]), 2);
  } else {
    info.compressor = 3;
    add(LazItemType::Point14, 30, 3);
    if (pf == 7) add(LazItemType::Rgb14, 6, 3);
    if (pf == 8 || pf == 10) add(LazItemType::RgbNir14, 8, 3);
    if (pf >= 9) add(LazItemType::Wavepacket14, 29, 3);
    if (rl > baseSize[pf]) add(LazItemType::Byte14, uint16_t(rl - baseSize[pf]), 3);
  }
  return info;
}

std::vector<uint8_t> lazVlrPayload(const LazInfo& info) {
  std::vector<uint8_t> v(34 + 6 * info.items.size());
  laz::storeU16(&v[0], info.compressor);
  laz::storeU16(&v[2], info.coder);
  v[4] = info.versionMajor;
  v[5] = info.versionMinor;
  laz::storeU16(&v[6], info.versionRevision);
  laz::storeU32(&v[8], info.options);
  laz::storeU32(&v[12], info.chunkSize);
  laz::storeU64(&v[16], uint64_t(info.specialEvlrCount));
  laz::storeU64(&v[24], uint64_t(info.specialEvlrOffset));
  laz::storeU16(&v[32], uint16_t(info.items.size()));
  for (size_t i = 0; i < info.items.size(); ++i) {
    uint8_t* p = &v[34 + 6 * i];
    laz::storeU16(p, uint16_t(info.items[i].type));
    laz::storeU16(p + 2, info.items[i].size);
    laz::storeU16(p + 4, info.items[i].version);
  }
  return v;
}

namespace {

// One chunk: the raw first record, then (compressor 2) one stream for all items, or (compressor 3) the
// point count, every layer's byte count and the layers.
std::vector<uint8_t> encodeChunk(const LazInfo& info, const uint8_t* recs, uint64_t n, size_t rl) {
  std::vector<uint8_t> out(recs, recs + rl);
  std::vector<uint8_t> stream;
  laz::ArithEncoder shared(stream);
  std::vector<std::unique_ptr<laz::ItemWriter>> writers;
  unsigned context = 0;
  size_t off = 0;
  for (const auto& it : info.items) {
    writers.push_back(laz::makeItemWriter(it, shared));
    writers.back()->start(recs + off, context);
    off += it.size;
  }
  for (uint64_t p = 1; p < n; ++p) {
    off = 0;
    for (size_t i = 0; i < writers.size(); ++i) {
      writers[i]->next(recs + p * rl + off, context);
      off += info.items[i].size;
    }
  }
  // Streams are flushed even for a lone point: some readers start every decoder of a chunk, which reads
  // four bytes.
  if (info.compressor != 3) {
    shared.finish();
    out.insert(out.end(), stream.begin(), stream.end());
    return out;
  }
  std::vector<std::vector<uint8_t>> layers;
  for (auto& w : writers) w->finishLayers(layers);
  uint8_t b[4];
  laz::storeU32(b, uint32_t(n));
  out.insert(out.end(), b, b + 4);
  for (const auto& l : layers) {
    laz::storeU32(b, uint32_t(l.size()));
    out.insert(out.end(), b, b + 4);
  }
  for (const auto& l : layers) out.insert(out.end(), l.begin(), l.end());
  return out;
}

}  // namespace

std::vector<std::vector<uint8_t>> encodeLazChunks(const uint8_t* records, uint64_t count, const LazInfo& info,
                                                  const LazWriteOptions& opt) {
  const size_t rl = info.recordLength();
  const uint64_t chunkSize = info.chunkSize;
  const uint64_t chunks = (count + chunkSize - 1) / chunkSize;
  std::vector<std::vector<uint8_t>> done(static_cast<size_t>(chunks));
  parallelChunks(
      size_t(chunks), 1,
      [&](size_t c, size_t, const std::atomic<bool>&) {
        const uint64_t begin = c * chunkSize, n = std::min(chunkSize, count - begin);
        done[c] = encodeChunk(info, records + begin * rl, n, rl);
      },
      opt.threads);
  return done;
}

std::vector<uint8_t> lazChunkTable(const std::vector<uint64_t>& chunkBytes) {
  if (chunkBytes.size() > 0xFFFFFFFFull) throwUsage("chunk size", "too many LAZ chunks for the chunk table");
  std::vector<uint8_t> out(8);
  laz::storeU32(out.data(), 0);
  laz::storeU32(out.data() + 4, uint32_t(chunkBytes.size()));
  if (chunkBytes.empty()) return out;
  std::vector<uint8_t> coded;
  laz::ArithEncoder enc(coded);
  laz::IntEncoder ic(32, 2);
  uint32_t prev = 0;
  for (uint64_t s : chunkBytes) {
    if (s > 0xFFFFFFFFull) throwUsage("chunk size", "a LAZ chunk exceeds 4 GB; use smaller chunks");
    ic.encode(enc, int32_t(prev), int32_t(uint32_t(s)), 1);
    prev = uint32_t(s);
  }
  enc.finish();
  out.insert(out.end(), coded.begin(), coded.end());
  return out;
}

std::vector<uint8_t> encodeLazPoints(const uint8_t* records, uint64_t count, const LazInfo& info,
                                     uint64_t pointDataOffset, const LazWriteOptions& opt) {
  std::vector<uint8_t> out(8);
  std::vector<uint64_t> sizes;
  for (const auto& c : encodeLazChunks(records, count, info, opt)) {
    sizes.push_back(c.size());
    out.insert(out.end(), c.begin(), c.end());
  }
  laz::storeU64(out.data(), pointDataOffset + out.size());
  const std::vector<uint8_t> table = lazChunkTable(sizes);
  out.insert(out.end(), table.begin(), table.end());
  return out;
}

}  // namespace cc
