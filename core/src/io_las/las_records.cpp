// Decoding raw LAS point records into a cc::Map. One tight loop over the records of a block; the format's layout
// is resolved once per block, so there is no per-point dispatch beyond predictable branches.

#include <cmath>
#include <cstdint>

#include "common/huge_pages.h"
#include "io_las/las_bytes.h"
#include "io_las/las_format.h"

namespace cc::las {
namespace {

double extraValue(const uint8_t* p, int type) {
  switch (type) {
    case 1: return p[0];
    case 2: return static_cast<int8_t>(p[0]);
    case 3: return get<uint16_t>(p);
    case 4: return get<int16_t>(p);
    case 5: return get<uint32_t>(p);
    case 6: return get<int32_t>(p);
    case 7: return static_cast<double>(get<uint64_t>(p));
    case 8: return static_cast<double>(get<int64_t>(p));
    case 9: return get<float>(p);
    default: return get<double>(p);
  }
}

bool boundsUsable(const Header& h) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(h.min[k]) || !std::isfinite(h.max[k]) || h.min[k] > h.max[k]) return false;
  return true;
}

Eigen::Vector3d originalOf(const uint8_t* r, const Header& h) {
  return {get<int32_t>(r) * h.scale[0] + h.offset[0], get<int32_t>(r + 4) * h.scale[1] + h.offset[1],
          get<int32_t>(r + 8) * h.scale[2] + h.offset[2]};
}

// Header bounds are trusted unless the first point lies clearly outside them (a writer that left them zero):
// then that point's floor is the offset, so a UTM map never lands in floats far from its offset.
Eigen::Vector3d chooseMapOffset(const uint8_t* first, const Header& h) {
  const Eigen::Vector3d p = originalOf(first, h);
  if (boundsUsable(h)) {
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const double tol = 1.0 + 1e-3 * (h.max[k] - h.min[k]);
      inside = inside && p[k] >= h.min[k] - tol && p[k] <= h.max[k] + tol;
    }
    if (inside || !p.allFinite()) return chooseOffset({h.min[0], h.min[1], h.min[2]});
  }
  return chooseOffset(p);
}

using detail::adviseHugePages;  // common/huge_pages.h: decoded columns are written once, tens of MB each

}  // namespace

void beginMap(const Header& h, Map& m, size_t expectedPoints) {
  m.format = "las";
  m.lasVersionMajor = h.versionMajor;
  m.lasVersionMinor = h.versionMinor;
  m.lasPointFormat = h.layout.pointFormat;
  m.crs = h.crs;
  m.lasScale = {h.scale[0], h.scale[1], h.scale[2]};
  m.lasOffset = {h.offset[0], h.offset[1], h.offset[2]};
  m.extra.clear();
  for (const auto& f : h.layout.extra) m.extra.push_back(ScalarField{f.name, {}});
  m.points.reserve(expectedPoints);
  m.intensity.reserve(expectedPoints);
  m.classification.reserve(expectedPoints);
  m.returnNumber.reserve(expectedPoints);
  m.numberOfReturns.reserve(expectedPoints);
  if (h.layout.rgbOffset >= 0) m.rgb.reserve(expectedPoints);
  if (h.layout.gpsOffset >= 0) m.gpsTime.reserve(expectedPoints);
  for (auto& f : m.extra) f.values.reserve(expectedPoints);
  adviseHugePages(m.points);
  adviseHugePages(m.intensity);
  adviseHugePages(m.classification);
  adviseHugePages(m.returnNumber);
  adviseHugePages(m.numberOfReturns);
  adviseHugePages(m.rgb);
  adviseHugePages(m.gpsTime);
  for (const auto& f : m.extra) adviseHugePages(f.values);
}

namespace {

// One instantiation per (extended, GPS, RGB) combination so the per-point loop has no format branches. Values are
// appended with push_back into reserved vectors: resizing first would zero (and page in) the memory twice.
template <bool Extended, bool HasGps, bool HasRgb>
void decode(const uint8_t* records, size_t count, const Header& h, Map& m) {
  const RecordLayout& L = h.layout;
  const size_t rl = h.recordLength;
  const double sx = h.scale[0], sy = h.scale[1], sz = h.scale[2];
  // (X * scale + offset) - mapOffset in double, in that order: folding the offsets first would round
  // UTM-sized values differently from the original-frame coordinate a user sees.
  const double hx = h.offset[0], hy = h.offset[1], hz = h.offset[2];
  const double mx = m.offset[0], my = m.offset[1], mz = m.offset[2];
  const size_t nExtra = L.extra.size();
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* r = records + i * rl;
    const double x = (get<int32_t>(r) * sx + hx) - mx;
    const double y = (get<int32_t>(r + 4) * sy + hy) - my;
    const double z = (get<int32_t>(r + 8) * sz + hz) - mz;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++m.droppedInvalid;
      continue;
    }
    m.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    m.intensity.push_back(get<uint16_t>(r + 12));
    const uint8_t flags = r[14];
    if constexpr (Extended) {
      m.returnNumber.push_back(flags & 0x0F);
      m.numberOfReturns.push_back(flags >> 4);
      m.classification.push_back(r[16]);
    } else {
      m.returnNumber.push_back(flags & 0x07);
      m.numberOfReturns.push_back((flags >> 3) & 0x07);
      m.classification.push_back(r[15] & 0x1F);
    }
    if constexpr (HasGps) m.gpsTime.push_back(get<double>(r + L.gpsOffset));
    if constexpr (HasRgb) {
      const uint8_t* c = r + L.rgbOffset;
      m.rgb.push_back({get<uint16_t>(c), get<uint16_t>(c + 2), get<uint16_t>(c + 4)});
    }
    for (size_t e = 0; e < nExtra; ++e) {
      const ExtraField& f = L.extra[e];
      m.extra[e].values.push_back(extraValue(r + f.offsetInRecord, f.dataType) * f.scale + f.offset);
    }
  }
}

template <bool Extended>
void decodeFormat(const uint8_t* records, size_t count, const Header& h, Map& m) {
  const bool gps = h.layout.gpsOffset >= 0, rgb = h.layout.rgbOffset >= 0;
  if (gps && rgb)
    decode<Extended, true, true>(records, count, h, m);
  else if (gps)
    decode<Extended, true, false>(records, count, h, m);
  else if (rgb)
    decode<Extended, false, true>(records, count, h, m);
  else
    decode<Extended, false, false>(records, count, h, m);
}

}  // namespace

void appendRecords(const uint8_t* records, size_t count, const Header& h, Map& m) {
  if (count == 0) return;
  if (m.points.empty()) m.offset = chooseMapOffset(records, h);
  // Past what beginMap reserved (a LAZ decoder may not know the count up front) the vectors simply grow.
  if (h.layout.extended)
    decodeFormat<true>(records, count, h, m);
  else
    decodeFormat<false>(records, count, h, m);
}

}  // namespace cc::las
