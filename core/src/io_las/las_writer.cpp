// cc::writeLas: LAS 1.2 (point formats 0-3) or 1.4 (6-7) on the grid lasQuantizationFor chooses (the source
// LAS's own, or one fine enough for the points), integers relative to an offset near the map's, so UTM-sized maps
// keep that scale. Extra fields become double extra bytes.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/units.h"
#include "io_las/las_bytes.h"
#include "io_las/las_format.h"
#include "io_laz/laz_writer.h"

namespace cc {
namespace {

using las::put;

// An OGC WKT definition starts with an upper-case keyword and a bracket: PROJCS[, GEOGCS[, COMPD_CS[, PROJCRS[...
bool looksLikeWkt(const std::string& s) {
  const auto open = s.find('[');
  if (open == std::string::npos || open == 0 || open > 24) return false;
  return std::all_of(s.begin(), s.begin() + static_cast<long>(open),
                     [](unsigned char c) { return std::isupper(c) || c == '_'; });
}

// "EPSG:32633..." -> 32633 (what the reader makes of GeoTIFF keys), 0 otherwise.
int epsgCode(const std::string& s) {
  if (s.rfind("EPSG:", 0) != 0) return 0;
  long code = 0;
  size_t i = 5;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && code < 100000; ++i)
    code = code * 10 + (s[i] - '0');
  return i > 5 && code > 0 && code < 32767 ? static_cast<int>(code) : 0;
}

void putText(uint8_t* p, size_t n, const std::string& s) {
  std::copy_n(s.data(), std::min(n, s.size()), p);
}

void appendVlr(std::vector<uint8_t>& out, const std::string& user, uint16_t id, const std::string& description,
               const std::vector<uint8_t>& payload) {
  uint8_t h[54] = {};
  putText(h + 2, 16, user);
  put<uint16_t>(h + 18, id);
  put<uint16_t>(h + 20, static_cast<uint16_t>(payload.size()));
  putText(h + 22, 32, description);
  out.insert(out.end(), h, h + sizeof h);
  out.insert(out.end(), payload.begin(), payload.end());
}

// The GeoKey directory for an EPSG code, with ProjLinearUnitsGeoKey (3076) when the map's unit is not the metre
// (the reader's "linear unit:" tag), so a feet map stays in feet after a rewrite.
std::vector<uint8_t> geoKeys(int code, const std::string& crs) {
  const bool geographic = code >= 4000 && code < 5000;  // EPSG's geographic 2D CRS codes
  std::vector<uint16_t> keys = {1, 1, 0, 2,  // directory header, 2 keys
                                1024, 0, 1, static_cast<uint16_t>(geographic ? 2 : 1),  // GTModelTypeGeoKey
                                static_cast<uint16_t>(geographic ? 2048 : 3072), 0, 1, static_cast<uint16_t>(code)};
  const LengthUnit unit = crsLengthUnit(crs);
  for (int u : {9002, 9003, 9005, 9036}) {
    bool known = false;
    if (geographic || !unit.fromCrs || lengthUnitOfEpsg(u, known).name != unit.name) continue;
    keys.insert(keys.end(), {3076, 0, 1, static_cast<uint16_t>(u)});
    keys[3] = 3;
    break;
  }
  std::vector<uint8_t> out(keys.size() * sizeof(uint16_t));
  std::memcpy(out.data(), keys.data(), out.size());
  return out;
}

struct Layout {
  bool v14 = false;
  int pointFormat = 0;
  size_t base = 0, recordLength = 0;
  int gpsOffset = -1, rgbOffset = -1;
};

Layout chooseLayout(const Map& m, const WriteOptions& opt) {
  uint8_t maxClass = 0, maxReturn = 0;
  for (uint8_t c : m.classification) maxClass = std::max(maxClass, c);
  for (uint8_t r : m.returnNumber) maxReturn = std::max(maxReturn, r);
  for (uint8_t r : m.numberOfReturns) maxReturn = std::max(maxReturn, r);
  Layout L;
  L.v14 = opt.lasMinorVersion == 4 || maxClass > 31 || maxReturn > 7 || m.size() > std::numeric_limits<uint32_t>::max();
  L.pointFormat = L.v14 ? (m.hasRgb() ? 7 : 6) : (m.hasGpsTime() ? 1 : 0) | (m.hasRgb() ? 2 : 0);
  const las::RecordLayout rec = las::recordLayout(L.pointFormat, 65535, "");
  L.base = rec.minimumLength;
  L.gpsOffset = rec.gpsOffset;
  L.rgbOffset = rec.rgbOffset;
  L.recordLength = L.base + 8 * m.extra.size();
  return L;
}

struct Quantized {
  std::array<int32_t, 3> lo{}, hi{};
  std::array<uint64_t, 15> byReturn{};
};

// local + (map offset - LAS offset), over the LAS scale: the integer of one coordinate.
struct Grid {
  Eigen::Vector3d scale, shift;
};

int32_t quantize(float local, const Grid& g, int k, const std::string& path) {
  const double q = std::nearbyint((static_cast<double>(local) + g.shift[k]) / g.scale[k]);
  if (!std::isfinite(q) || std::fabs(q) > std::numeric_limits<int32_t>::max())
    throwProcessing(path,
                    "a coordinate " + std::to_string(local) +
                        " from the map offset does not fit a LAS "
                        "integer at scale " +
                        std::to_string(g.scale[k]),
                    "write with a coarser LAS scale");
  return static_cast<int32_t>(q);
}

Quantized scan(const Map& m, const Grid& g, const std::string& path) {
  Quantized q;
  q.lo.fill(std::numeric_limits<int32_t>::max());
  q.hi.fill(std::numeric_limits<int32_t>::min());
  for (const auto& p : m.points)
    for (int k = 0; k < 3; ++k) {
      const int32_t v = quantize(p[k], g, k, path);
      q.lo[k] = std::min(q.lo[k], v);
      q.hi[k] = std::max(q.hi[k], v);
    }
  if (m.empty()) q.lo.fill(0), q.hi.fill(0);
  for (size_t i = 0; i < m.size(); ++i) {
    const int r = m.hasReturns() ? m.returnNumber[i] : 1;
    if (r >= 1 && r <= 15) ++q.byReturn[static_cast<size_t>(r - 1)];
  }
  return q;
}

std::vector<uint8_t> buildHeader(const Map& m, const Layout& L, const Quantized& q, const LasQuantization& grid,
                                 uint32_t vlrBytes,
                                 uint32_t vlrCount, uint16_t globalEncoding) {
  const size_t headerSize = L.v14 ? 375 : 227;
  std::vector<uint8_t> h(headerSize, 0);
  std::copy_n("LASF", 4, h.begin());
  put<uint16_t>(&h[6], globalEncoding);
  h[24] = 1;
  h[25] = L.v14 ? 4 : 2;
  putText(&h[26], 32, "cropcloud");
  putText(&h[58], 32, "cropcloud 0.1.0");
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  put<uint16_t>(&h[90], static_cast<uint16_t>(utc.tm_yday + 1));
  put<uint16_t>(&h[92], static_cast<uint16_t>(utc.tm_year + 1900));
  put<uint16_t>(&h[94], static_cast<uint16_t>(headerSize));
  put<uint32_t>(&h[96], static_cast<uint32_t>(headerSize) + vlrBytes);
  put<uint32_t>(&h[100], vlrCount);
  h[104] = static_cast<uint8_t>(L.pointFormat);
  put<uint16_t>(&h[105], static_cast<uint16_t>(L.recordLength));
  // Point formats 6-10 must leave the legacy counts zero (LAS 1.4 R15, "Legacy Number of Point Records").
  if (!L.v14) {
    put<uint32_t>(&h[107], static_cast<uint32_t>(m.size()));
    for (int r = 0; r < 5; ++r) put<uint32_t>(&h[111 + 4 * r], static_cast<uint32_t>(q.byReturn[r]));
  }
  for (int k = 0; k < 3; ++k) {
    put<double>(&h[131 + 8 * k], grid.scale[k]);
    put<double>(&h[155 + 8 * k], grid.offset[k]);
    put<double>(&h[179 + 16 * k], q.hi[k] * grid.scale[k] + grid.offset[k]);
    put<double>(&h[187 + 16 * k], q.lo[k] * grid.scale[k] + grid.offset[k]);
  }
  if (L.v14) {
    put<uint64_t>(&h[247], m.size());
    for (int r = 0; r < 15; ++r) put<uint64_t>(&h[255 + 8 * r], q.byReturn[r]);
  }
  return h;
}

void encodeRecord(const Map& m, size_t i, const Layout& L, const Grid& g, const std::string& path, uint8_t* r) {
  std::fill(r, r + L.recordLength, 0);
  const auto& p = m.points[i];
  for (int k = 0; k < 3; ++k) put<int32_t>(r + 4 * k, quantize(p[k], g, k, path));
  put<uint16_t>(r + 12, m.hasIntensity() ? m.intensity[i] : 0);
  const int ret = m.hasReturns() ? m.returnNumber[i] : 1;
  const int num = m.numberOfReturns.empty() ? (m.hasReturns() ? ret : 1) : m.numberOfReturns[i];
  const uint8_t cls = m.hasClassification() ? m.classification[i] : 0;
  if (L.v14) {
    r[14] = static_cast<uint8_t>(std::min(ret, 15) | std::min(num, 15) << 4);
    r[16] = cls;
  } else {
    r[14] = static_cast<uint8_t>((ret & 7) | (num & 7) << 3);
    r[15] = cls & 0x1F;
  }
  if (L.gpsOffset >= 0 && m.hasGpsTime()) put<double>(r + L.gpsOffset, m.gpsTime[i]);
  if (L.rgbOffset >= 0)
    for (int c = 0; c < 3; ++c) put<uint16_t>(r + L.rgbOffset + 2 * c, m.rgb[i][static_cast<size_t>(c)]);
  for (size_t e = 0; e < m.extra.size(); ++e) put<double>(r + L.base + 8 * e, m.extra[e].values[i]);
}

std::vector<uint8_t> extraBytesDescriptors(const Map& m) {
  std::vector<uint8_t> out(192 * m.extra.size(), 0);
  for (size_t e = 0; e < m.extra.size(); ++e) {
    uint8_t* d = &out[192 * e];
    d[2] = 10;  // double
    putText(d + 4, 32, m.extra[e].name);
    putText(d + 160, 32, "written by cropcloud");
  }
  return out;
}

}  // namespace

LasQuantization writeLas(const Map& map, const std::string& path, const WriteOptions& opt, Progress& progress) {
  map.validate();
  if (opt.lasMinorVersion != 2 && opt.lasMinorVersion != 4)
    throwUsage("LAS version", "1." + std::to_string(opt.lasMinorVersion) + " cannot be written", "use 1.2 or 1.4");
  if (!map.offset.allFinite()) throwProcessing(path, "the map offset is not finite");
  const Layout L = chooseLayout(map, opt);
  if (L.recordLength > 65535)
    throwUsage(path, std::to_string(map.extra.size()) + " extra fields do not fit a LAS point record");
  progress.check(0.0, "choosing the LAS scale");
  const LasQuantization grid = lasQuantizationFor(map, opt);
  const Grid g{grid.scale, map.offset - grid.offset};
  progress.check(0.0, "checking coordinates");
  const Quantized q = scan(map, g, path);

  std::vector<uint8_t> vlrs;
  uint32_t vlrCount = 0;
  uint16_t globalEncoding = 0;
  const int code = epsgCode(map.crs);
  if (looksLikeWkt(map.crs) && map.crs.size() < 65535) {
    std::vector<uint8_t> text(map.crs.begin(), map.crs.end());
    text.push_back(0);
    appendVlr(vlrs, "LASF_Projection", 2112, "OGC WKT", text);
    ++vlrCount;
    if (L.v14) globalEncoding |= 1u << 4;
  } else if (code) {
    appendVlr(vlrs, "LASF_Projection", 34735, "GeoKeyDirectoryTag", geoKeys(code, map.crs));
    ++vlrCount;
  } else if (L.v14) {
    globalEncoding |= 1u << 4;  // formats 6-10 require the WKT bit; with no CRS VLR it claims nothing else
  }
  if (!map.extra.empty()) {
    appendVlr(vlrs, "LASF_Spec", 4, "extra bytes", extraBytesDescriptors(map));
    ++vlrCount;
  }
  // .laz: the same records, compressed by io_laz, behind a LASzip VLR; bit 7 of the format byte marks it.
  const bool laz = fileExtension(path) == "laz";
  LazInfo lazInfo;
  if (laz) {
    lazInfo = lazInfoForPointFormat(static_cast<uint8_t>(L.pointFormat), static_cast<uint16_t>(L.recordLength));
    appendVlr(vlrs, "laszip encoded", 22204, "by cropcloud", lazVlrPayload(lazInfo));
    ++vlrCount;
  }
  std::vector<uint8_t> header =
      buildHeader(map, L, q, grid, static_cast<uint32_t>(vlrs.size()), vlrCount, globalEncoding);
  if (laz) {
    header[104] |= 0x80;
    writeLazFile(map, path, header, vlrs, lazInfo, [&](size_t i, uint8_t* r) { encodeRecord(map, i, L, g, path, r); },
                 progress);
    return grid;
  }

  writeAtomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throwProcessing(path, "cannot create " + tmp);
    bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size() &&
              std::fwrite(vlrs.data(), 1, vlrs.size(), f) == vlrs.size();
    const size_t perBlock = std::max<size_t>(1, (size_t{1} << 20) / L.recordLength);
    std::vector<uint8_t> block(perBlock * L.recordLength);
    try {
      for (size_t done = 0; ok && done < map.size();) {
        progress.check(static_cast<double>(done) / static_cast<double>(map.size()), "writing LAS");
        const size_t n = std::min(perBlock, map.size() - done);
        for (size_t i = 0; i < n; ++i) encodeRecord(map, done + i, L, g, path, &block[i * L.recordLength]);
        ok = std::fwrite(block.data(), 1, n * L.recordLength, f) == n * L.recordLength;
        done += n;
      }
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0 || !ok) throwProcessing(path, "writing failed (disk full?)");
  });
  progress.check(1.0, "writing LAS");
  return grid;
}

}  // namespace cc
