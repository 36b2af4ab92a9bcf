// LAS/LAZ -> LAS/LAZ without a Map: the point records go through untouched (decoded from LAZ or read raw,
// encoded to LAZ or written raw), so user data, scan angle, point source, flags, extra bytes and the exact
// integer coordinates survive a conversion. Header fields that describe the points (counts, bounds, offsets of
// the sections) are recomputed; everything else in the header, the VLRs and the EVLRs is copied verbatim,
// except the LASzip VLR (replaced or dropped) and COPC's records, whose byte offsets would no longer hold.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_las/las_bytes.h"
#include "io_las/las_format.h"
#include "io_laz/laz_decoder.h"
#include "io_laz/laz_writer.h"

namespace cc {
namespace {

using las::get;
using las::put;

class FileBytes : public las::Source {
 public:
  explicit FileBytes(const LazFileSource& f) : f_(f) {}
  uint64_t size() const override { return f_.size(); }
  void read(uint64_t offset, size_t n, uint8_t* dst) override { f_.read(offset, dst, n); }

 private:
  const LazFileSource& f_;
};

bool isLaszip(const las::Vlr& v) { return v.userId == "laszip encoded" && v.recordId == 22204; }
// COPC's info VLR (copc, 1) and hierarchy EVLR (copc, 1000) address chunks by byte offset in the source file.
bool isCopc(const las::Vlr& v) { return v.userId == "copc"; }

struct RecordStats {
  std::array<int32_t, 3> lo{}, hi{};
  std::array<uint64_t, 15> byReturn{};
  uint64_t count = 0;

  void add(const uint8_t* recs, size_t n, size_t rl, bool extended) {
    if (count == 0 && n) {
      lo.fill(std::numeric_limits<int32_t>::max());
      hi.fill(std::numeric_limits<int32_t>::min());
    }
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* r = recs + i * rl;
      for (int k = 0; k < 3; ++k) {
        const int32_t v = get<int32_t>(r + 4 * k);
        lo[k] = std::min(lo[k], v);
        hi[k] = std::max(hi[k], v);
      }
      const int ret = extended ? r[14] & 0x0F : r[14] & 0x07;
      if (ret >= 1) ++byReturn[size_t(ret - 1)];
    }
    count += n;
  }
};

class Output {
 public:
  Output(std::FILE* f, const std::string& path) : f_(f), path_(path) {}
  void put(const uint8_t* p, size_t n) {
    if (n && std::fwrite(p, 1, n, f_) != n) throwProcessing(path_, "writing failed (disk full?)");
    pos_ += n;
  }
  void seekEnd(uint64_t pos) { pos_ = pos; }
  uint64_t pos() const { return pos_; }
  // Copies n bytes of the source from offset, a megabyte at a time (EVLR payloads can be large).
  void copy(las::Source& src, uint64_t offset, uint64_t n, std::vector<uint8_t>& buf) {
    for (uint64_t done = 0; done < n;) {
      const size_t k = size_t(std::min<uint64_t>(n - done, 1u << 20));
      buf.resize(k);
      src.read(offset + done, k, buf.data());
      put(buf.data(), k);
      done += k;
    }
  }

 private:
  std::FILE* f_;
  const std::string& path_;
  uint64_t pos_ = 0;
};

std::vector<uint8_t> vlrBytes(const std::string& user, uint16_t id, const std::string& description,
                              const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> out(54, 0);
  std::copy_n(user.begin(), std::min<size_t>(16, user.size()), out.begin() + 2);
  put<uint16_t>(&out[18], id);
  put<uint16_t>(&out[20], uint16_t(payload.size()));
  std::copy_n(description.begin(), std::min<size_t>(32, description.size()), out.begin() + 22);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

// The counts and bounds of the written records, and where the sections ended up.
void patchHeader(std::vector<uint8_t>& hdr, const las::Header& h, const std::array<double, 3>& offset, int pf,
                 const RecordStats& s, uint64_t evlrStart, uint32_t evlrCount, uint64_t waveformStart,
                 const std::string& path) {
  const bool v14 = h.versionMinor >= 4 && hdr.size() >= 375;
  const bool legacyFits = s.count <= std::numeric_limits<uint32_t>::max();
  if (!v14 && !legacyFits)
    throwProcessing(path, std::to_string(s.count) + " points do not fit a LAS 1." +
                              std::to_string(h.versionMinor) + " header", "convert to LAS 1.4 first");
  // Point formats 6-10 leave the legacy counts zero (LAS 1.4 R15, "Legacy Number of Point Records").
  const bool legacy = pf < 6 && legacyFits;
  put<uint32_t>(&hdr[107], legacy ? uint32_t(s.count) : 0);
  for (int r = 0; r < 5; ++r) put<uint32_t>(&hdr[111 + 4 * r], legacy ? uint32_t(s.byReturn[r]) : 0);
  for (int k = 0; k < 3; ++k) {
    put<double>(&hdr[155 + 8 * k], offset[k]);
    put<double>(&hdr[179 + 16 * k], s.count ? s.hi[k] * h.scale[k] + offset[k] : 0.0);
    put<double>(&hdr[187 + 16 * k], s.count ? s.lo[k] * h.scale[k] + offset[k] : 0.0);
  }
  if (h.versionMinor >= 3 && hdr.size() >= 235) put<uint64_t>(&hdr[227], waveformStart);
  if (v14) {
    put<uint64_t>(&hdr[235], evlrStart);
    put<uint32_t>(&hdr[243], evlrCount);
    put<uint64_t>(&hdr[247], s.count);
    for (int r = 0; r < 15; ++r) put<uint64_t>(&hdr[255 + 8 * r], s.byReturn[r]);
  }
}

// Keeps the records of a block inside the crop box (original frame, the file's own scale and offset), packed to
// the front of keep; returns how many.
size_t cropRecords(const uint8_t* recs, size_t n, size_t rl, const las::Header& h, const LasCopyOptions& o,
                   std::vector<uint8_t>& keep) {
  keep.resize(n * rl);
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* r = recs + i * rl;
    const double x = get<int32_t>(r) * h.scale[0] + h.offset[0], y = get<int32_t>(r + 4) * h.scale[1] + h.offset[1];
    if (!(x >= o.cropMin.x() && x <= o.cropMax.x() && y >= o.cropMin.y() && y <= o.cropMax.y())) continue;
    std::memcpy(&keep[kept * rl], r, rl);
    ++kept;
  }
  return kept;
}

// Calls take(records, n) for every block of the file's point records, decoded from LAZ or read raw.
template <class Take>
void forEachRecordBlock(const LazFileSource& file, las::Source& src, const las::Header& h, Take take,
                        Progress& progress) {
  const size_t rl = h.recordLength;
  if (h.compressed) {
    const las::Vlr* v = nullptr;
    for (const auto& x : h.vlrs)
      if (!x.extended && isLaszip(x)) v = &x;
    if (!v)
      throwInput(file.name(), "the point format is marked compressed but there is no LASzip VLR (laszip encoded, 22204)",
                 "the file is damaged or not LAZ");
    const LazInfo info = parseLazVlr(v->data.data(), v->data.size(), file.name());
    decodeLazPoints(file, info, {h.pointDataOffset, h.pointCount, h.recordLength}, take, progress);
    return;
  }
  const size_t perBlock = std::max<size_t>(1, (size_t{1} << 20) / rl);
  std::vector<uint8_t> block;
  for (uint64_t done = 0; done < h.pointCount;) {
    progress.check(double(done) / double(h.pointCount), "copying points");
    const size_t n = size_t(std::min<uint64_t>(perBlock, h.pointCount - done));
    block.resize(n * rl);
    src.read(h.pointDataOffset + done * rl, block.size(), block.data());
    take(block.data(), n);
    done += n;
  }
}

}  // namespace

Bounds lasRecordBounds(const std::string& in, const LasCopyOptions& options, Progress& progress) {
  const LazFileSource file(in);
  FileBytes src(file);
  const las::Header h = las::parseHeader(src, in);
  const int pf = h.pointFormatByte & 0x3F;
  RecordStats stats;
  std::vector<uint8_t> keep;
  forEachRecordBlock(file, src, h, [&](const uint8_t* recs, size_t n) {
    if (options.crop) {
      n = cropRecords(recs, n, h.recordLength, h, options, keep);
      recs = keep.data();
    }
    stats.add(recs, n, h.recordLength, pf >= 6);
  }, progress);
  Bounds b;
  if (!stats.count) return b;
  b.valid = true;
  for (int k = 0; k < 3; ++k) {
    b.min[k] = stats.lo[k] * h.scale[k] + h.offset[k];
    b.max[k] = stats.hi[k] * h.scale[k] + h.offset[k];
  }
  return b;
}

uint64_t copyLasRecords(const std::string& in, const std::string& out, Progress& progress) {
  return copyLasRecords(in, out, LasCopyOptions{}, progress);
}

uint64_t copyLasRecords(const std::string& in, const std::string& out, const LasCopyOptions& options,
                        Progress& progress) {
  const LazFileSource file(in);
  FileBytes src(file);
  progress.check(0.0, "reading LAS header");
  const las::Header h = las::parseHeader(src, in);
  const int pf = h.pointFormatByte & 0x3F;
  const size_t rl = h.recordLength;
  const bool toLaz = fileExtension(out) == "laz";

  LazInfo outInfo;
  if (toLaz) outInfo = lazInfoForPointFormat(uint8_t(pf), uint16_t(rl));

  // VLRs verbatim (their 54-byte headers re-read, so reserved fields and descriptions survive), then whatever
  // lay between the last VLR and the points (LAS 1.0's 0xCC 0xDD start signature, padding).
  std::vector<uint8_t> vlrs, buf;
  uint32_t vlrCount = 0;
  uint64_t vlrEnd = h.headerSize;
  for (const auto& v : h.vlrs) {
    if (v.extended) continue;
    vlrEnd = v.payloadOffset + v.payloadLength;
    if (isLaszip(v) || isCopc(v)) continue;
    buf.resize(54);
    src.read(v.payloadOffset - 54, 54, buf.data());
    vlrs.insert(vlrs.end(), buf.begin(), buf.end());
    vlrs.insert(vlrs.end(), v.data.begin(), v.data.end());
    ++vlrCount;
  }
  if (toLaz) {
    const std::vector<uint8_t> laz = vlrBytes("laszip encoded", 22204, "by cropcloud", lazVlrPayload(outInfo));
    vlrs.insert(vlrs.end(), laz.begin(), laz.end());
    ++vlrCount;
  }
  buf.resize(size_t(h.pointDataOffset - vlrEnd));
  src.read(vlrEnd, buf.size(), buf.data());
  vlrs.insert(vlrs.end(), buf.begin(), buf.end());

  std::vector<uint8_t> header(h.headerSize);
  src.read(0, header.size(), header.data());
  const uint64_t pointDataOffset = header.size() + vlrs.size();
  if (pointDataOffset > std::numeric_limits<uint32_t>::max())
    throwProcessing(out, "the VLRs do not fit before a LAS point-data offset");
  put<uint32_t>(&header[96], uint32_t(pointDataOffset));
  put<uint32_t>(&header[100], vlrCount);
  header[104] = uint8_t(pf | (toLaz ? 0x80 : 0));

  RecordStats stats;
  uint64_t points = 0;
  writeAtomically(out, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throwProcessing(out, "cannot create " + tmp);
    try {
      Output o(f, out);
      o.put(header.data(), header.size());
      o.put(vlrs.data(), vlrs.size());
      std::unique_ptr<LazStreamWriter> laz;
      if (toLaz) laz = std::make_unique<LazStreamWriter>(f, out, outInfo, pointDataOffset);
      std::vector<uint8_t> keep;
      const auto take = [&](const uint8_t* recs, size_t n) {
        if (options.crop) {
          n = cropRecords(recs, n, rl, h, options, keep);
          recs = keep.data();
        }
        if (!n) return;
        stats.add(recs, n, rl, pf >= 6);
        if (laz) laz->add(recs, n);
        else o.put(recs, n * rl);
      };
      forEachRecordBlock(file, src, h, take, progress);
      if (laz) o.seekEnd(laz->finish());

      // EVLRs follow the points; a LAS 1.4 waveform EVLR keeps its place relative to them.
      uint64_t evlrStart = 0, waveformStart = 0;
      uint32_t evlrCount = 0;
      for (const auto& v : h.vlrs) {
        if (!v.extended || isCopc(v)) continue;
        const uint64_t at = v.payloadOffset - 60;
        if (!evlrCount) evlrStart = o.pos();
        if (h.waveformStart >= at && h.waveformStart < v.payloadOffset + v.payloadLength)
          waveformStart = o.pos() + (h.waveformStart - at);
        o.copy(src, at, 60 + v.payloadLength, buf);
        ++evlrCount;
      }
      // LAS 1.3 keeps internal waveform data (global encoding bit 1) after the points, to the end of the file.
      if (h.versionMinor == 3 && (h.globalEncoding & 2) && h.waveformStart > h.pointDataOffset &&
          h.waveformStart < h.fileSize) {
        waveformStart = o.pos();
        o.copy(src, h.waveformStart, h.fileSize - h.waveformStart, buf);
      }
      points = stats.count;
      const std::array<double, 3> offset = {h.offset[0] - options.shift.x(), h.offset[1] - options.shift.y(),
                                            h.offset[2] - options.shift.z()};
      patchHeader(header, h, offset, pf, stats, evlrStart, evlrCount, waveformStart, out);
      if (fseeko(f, 0, SEEK_SET) != 0) throwProcessing(out, "cannot seek in " + tmp);
      o.put(header.data(), header.size());
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0) throwProcessing(out, "writing failed (disk full?)");
  });
  progress.check(1.0, "copying points");
  return points;
}

}  // namespace cc
