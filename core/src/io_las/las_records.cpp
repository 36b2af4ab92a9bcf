// Decoding raw LAS point records into a cc::Map. One tight loop over the records of a block; the format's layout
// is resolved once per block, so there is no per-point dispatch beyond predictable branches.
#include <cmath>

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

}  // namespace

void beginMap(const Header& h, Map& m, size_t expectedPoints) {
  m.format = "las";
  m.lasVersionMajor = h.versionMajor;
  m.lasVersionMinor = h.versionMinor;
  m.lasPointFormat = h.layout.pointFormat;
  m.crs = h.crs;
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
}

void appendRecords(const uint8_t* records, size_t count, const Header& h, Map& m) {
  if (count == 0) return;
  const RecordLayout& L = h.layout;
  const size_t rl = h.recordLength;
  if (m.points.empty()) m.offset = chooseMapOffset(records, h);

  const size_t n0 = m.points.size();
  const size_t n = n0 + count;
  m.points.resize(n);
  m.intensity.resize(n);
  m.classification.resize(n);
  m.returnNumber.resize(n);
  m.numberOfReturns.resize(n);
  const bool hasRgb = L.rgbOffset >= 0, hasGps = L.gpsOffset >= 0;
  if (hasRgb) m.rgb.resize(n);
  if (hasGps) m.gpsTime.resize(n);
  for (auto& f : m.extra) f.values.resize(n);

  const double sx = h.scale[0], sy = h.scale[1], sz = h.scale[2];
  // (X * scale + offset) - mapOffset in double, in that order: folding the offsets first would round
  // UTM-sized values differently from the original-frame coordinate a user sees.
  const double hx = h.offset[0], hy = h.offset[1], hz = h.offset[2];
  const double mx = m.offset[0], my = m.offset[1], mz = m.offset[2];
  size_t w = n0;
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* r = records + i * rl;
    const double x = (get<int32_t>(r) * sx + hx) - mx;
    const double y = (get<int32_t>(r + 4) * sy + hy) - my;
    const double z = (get<int32_t>(r + 8) * sz + hz) - mz;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++m.droppedInvalid;
      continue;
    }
    m.points[w] = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    m.intensity[w] = get<uint16_t>(r + 12);
    const uint8_t flags = r[14];
    if (L.extended) {
      m.returnNumber[w] = flags & 0x0F;
      m.numberOfReturns[w] = flags >> 4;
      m.classification[w] = r[16];
    } else {
      m.returnNumber[w] = flags & 0x07;
      m.numberOfReturns[w] = (flags >> 3) & 0x07;
      m.classification[w] = r[15] & 0x1F;
    }
    if (hasGps) m.gpsTime[w] = get<double>(r + L.gpsOffset);
    if (hasRgb) {
      const uint8_t* c = r + L.rgbOffset;
      m.rgb[w] = {get<uint16_t>(c), get<uint16_t>(c + 2), get<uint16_t>(c + 4)};
    }
    for (size_t e = 0; e < L.extra.size(); ++e) {
      const ExtraField& f = L.extra[e];
      m.extra[e].values[w] = extraValue(r + f.offsetInRecord, f.dataType) * f.scale + f.offset;
    }
    ++w;
  }
  if (w != n) {
    m.points.resize(w);
    m.intensity.resize(w);
    m.classification.resize(w);
    m.returnNumber.resize(w);
    m.numberOfReturns.resize(w);
    if (hasRgb) m.rgb.resize(w);
    if (hasGps) m.gpsTime.resize(w);
    for (auto& f : m.extra) f.values.resize(w);
  }
}

}  // namespace cc::las
