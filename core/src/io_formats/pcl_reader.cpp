// PCD and PLY through PCL: PCL parses the file into a PCLPointCloud2 (raw records plus a field table) and we pull
// the fields out ourselves, so double-precision x/y/z (CloudCompare, Polycam and our own writer emit them) keep
// millimetres, and every scalar field survives. Header sizes are checked before PCL allocates (header_check.h).
// The PCD VIEWPOINT is not applied to the points, as PCL's own loaders do not apply it either.
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_formats/attribute_columns.h"
#include "io_formats/header_check.h"
#include "common/huge_pages.h"

namespace cc {
namespace {

using Field = pcl::PCLPointField;

// PCL reports problems on stderr; we report them through cc::Error instead, so silence it while we read.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

size_t typeSize(uint8_t t) {
  switch (t) {
    case Field::INT8:
    case Field::UINT8: return 1;
    case Field::INT16:
    case Field::UINT16: return 2;
    case Field::INT32:
    case Field::UINT32:
    case Field::FLOAT32: return 4;
    case Field::FLOAT64: return 8;
    default: return 0;
  }
}

template <class T>
inline double at(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

// Calls f with a reader for datatype t (a callable turning a record pointer into a double). Each type gets its own
// lambda so the per-point loop it is used in is compiled for that type, not through a function pointer.
template <class F>
void withType(uint8_t t, F&& f) {
  switch (t) {
    case Field::INT8: return f([](const uint8_t* p) { return at<int8_t>(p); });
    case Field::UINT8: return f([](const uint8_t* p) { return at<uint8_t>(p); });
    case Field::INT16: return f([](const uint8_t* p) { return at<int16_t>(p); });
    case Field::UINT16: return f([](const uint8_t* p) { return at<uint16_t>(p); });
    case Field::INT32: return f([](const uint8_t* p) { return at<int32_t>(p); });
    case Field::UINT32: return f([](const uint8_t* p) { return at<uint32_t>(p); });
    case Field::FLOAT32: return f([](const uint8_t* p) { return at<float>(p); });
    case Field::FLOAT64: return f([](const uint8_t* p) { return at<double>(p); });
  }
}

struct Source {
  const uint8_t* data;
  size_t step;
  size_t n;
  std::vector<size_t> keep;  // indices of points with finite x, y, z; empty when all are
  size_t kept() const { return keep.empty() ? n : keep.size(); }
  size_t index(size_t j) const { return keep.empty() ? j : keep[j]; }
};

// Coordinates of one type for all three axes: the common case, kept free of per-value dispatch.
template <class T>
void readXyz(Source& s, const size_t off[3], Map& m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  size_t bad = 0;
  auto get = [&](size_t i) {
    const uint8_t* r = s.data + i * s.step;
    return Eigen::Vector3d(at<T>(r + off[0]), at<T>(r + off[1]), at<T>(r + off[2]));
  };
  for (size_t i = 0; i < s.n; ++i) {
    const Eigen::Vector3d p = get(i);
    if (p.allFinite())
      lo = lo.cwiseMin(p);
    else
      ++bad;
  }
  m.droppedInvalid = bad;
  if (bad == s.n) return;
  if (bad > 0) {
    s.keep.reserve(s.n - bad);
    for (size_t i = 0; i < s.n; ++i)
      if (get(i).allFinite()) s.keep.push_back(i);
  }
  m.offset = chooseOffset(lo);
  detail::reserveHuge(m.points, s.kept());
  m.points.resize(s.kept());
  for (size_t j = 0; j < m.points.size(); ++j) m.points[j] = (get(s.index(j)) - m.offset).template cast<float>();
}

template <class Get>
std::vector<double> gather(const Source& s, size_t off, Get get) {
  std::vector<double> v;
  detail::reserveHuge(v, s.kept());
  for (size_t j = 0; j < s.kept(); ++j) v.push_back(get(s.data + s.index(j) * s.step + off));
  return v;
}

// Packed PCL colour (rgb/rgba: 0x00RRGGBB in 4 bytes, whatever TYPE says) into three 8-bit columns.
void unpackRgb(const Source& s, size_t off, std::vector<formats::Column>& cols) {
  const char* names[3] = {"red", "green", "blue"};
  const formats::Role roles[3] = {formats::Role::Red, formats::Role::Green, formats::Role::Blue};
  for (int k = 0; k < 3; ++k) {
    const int shift = 16 - 8 * k;
    cols.push_back({names[k], roles[k],
                    gather(s, off,
                           [shift](const uint8_t* p) {
                             uint32_t v;
                             std::memcpy(&v, p, 4);
                             return static_cast<double>((v >> shift) & 0xFF);
                           }),
                    8});
  }
}

Map fromCloud(const pcl::PCLPointCloud2& cloud, const std::string& path, const std::string& format,
              Progress& progress) {
  Source s{cloud.data.data(), cloud.point_step, static_cast<size_t>(cloud.width) * cloud.height, {}};
  if (s.n == 0) throwInput(path, "holds no points");
  if (cloud.data.size() < s.n * s.step) throwInput(path, "holds fewer bytes than its header declares");
  const Field* xyz[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : cloud.fields) {
    if (f.count != 1 || typeSize(f.datatype) == 0 || f.offset + typeSize(f.datatype) > s.step) continue;
    const formats::Role r = formats::roleForName(f.name);
    if (r == formats::Role::X || r == formats::Role::Y || r == formats::Role::Z) {
      const Field*& slot = xyz[static_cast<int>(r)];
      if (!slot) slot = &f;
    }
  }
  if (!xyz[0] || !xyz[1] || !xyz[2]) throwInput(path, "has no x, y and z fields");

  Map m;
  m.format = format;
  m.sourcePath = path;
  const size_t off[3] = {xyz[0]->offset, xyz[1]->offset, xyz[2]->offset};
  const uint8_t t = xyz[0]->datatype;
  if (xyz[1]->datatype == t && xyz[2]->datatype == t && t == Field::FLOAT32) {
    readXyz<float>(s, off, m);
  } else if (xyz[1]->datatype == t && xyz[2]->datatype == t && t == Field::FLOAT64) {
    readXyz<double>(s, off, m);
  } else {
    // Mixed or integer coordinate types are rare: widen to double records and reuse the fast path.
    std::vector<uint8_t> wide(s.n * 24);
    for (int k = 0; k < 3; ++k)
      withType(xyz[k]->datatype, [&](auto get) {
        for (size_t i = 0; i < s.n; ++i) {
          const double v = get(s.data + i * s.step + off[k]);
          std::memcpy(&wide[i * 24 + 8 * k], &v, 8);
        }
      });
    Source w{wide.data(), 24, s.n, {}};
    const size_t woff[3] = {0, 8, 16};
    readXyz<double>(w, woff, m);
    s.keep = std::move(w.keep);
  }
  if (m.points.empty())
    throwInput(path, "no valid points: all " + std::to_string(s.n) + " have NaN or infinite coordinates");
  progress.check(0.8, "reading attributes");

  std::vector<formats::Column> cols;
  for (const auto& f : cloud.fields) {
    if (&f == xyz[0] || &f == xyz[1] || &f == xyz[2]) continue;
    if (f.count != 1 || typeSize(f.datatype) == 0 || f.offset + typeSize(f.datatype) > s.step) continue;
    if (f.name.empty() || f.name == "_") continue;  // PCL's padding
    const std::string lower = formats::lowerCase(f.name);
    if ((lower == "rgb" || lower == "rgba") && typeSize(f.datatype) == 4) {
      unpackRgb(s, f.offset, cols);
      continue;
    }
    formats::Column c{f.name, formats::roleForName(f.name), {}, 0};
    if (f.datatype == Field::UINT8) c.storedBits = 8;
    if (f.datatype == Field::UINT16) c.storedBits = 16;
    withType(f.datatype, [&](auto get) { c.values = gather(s, f.offset, get); });
    cols.push_back(std::move(c));
  }
  formats::storeColumns(m, std::move(cols));
  return m;
}

template <class Reader>
Map readThroughPcl(const std::string& path, const std::string& format, Progress& progress) {
  progress.check(0, "reading points");
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, rc = -1;
  {
    QuietPcl quiet;
    try {
      Reader reader;
      rc = reader.read(path, cloud, origin, orientation, version, 0);
    } catch (const std::exception& e) {
      throwInput(path, std::string("PCL could not parse it: ") + e.what());
    }
  }
  if (rc < 0)
    throwInput(path, "PCL could not parse it as " + format + " (corrupt, truncated or unsupported)",
               "check that the file is complete");
  progress.check(0.5, "reading points");
  return fromCloud(cloud, path, format, progress);
}

}  // namespace

Map readPcd(const std::string& path, Progress& progress) {
  formats::checkPcdHeader(path);
  return readThroughPcl<pcl::PCDReader>(path, "pcd", progress);
}

Map readPly(const std::string& path, Progress& progress) {
  formats::checkPlyHeader(path);
  return readThroughPcl<pcl::PLYReader>(path, "ply", progress);
}

}  // namespace cc
