// cc::Map: a point cloud as cropcloud holds it. Points are local single-precision coordinates; the original
// frame is local + offset (double), chosen on load so UTM-sized maps (x ~ 5e5, y ~ 5e6 m) keep millimetres.
// Per-point attributes are optional: an empty vector means the file had none.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cc {

using Indices = std::vector<uint32_t>;  // a selection: indices into Map::points

// A named per-point value that is not one of the standard LAS attributes (e.g. LAS extra bytes "treeID").
struct ScalarField {
  std::string name;
  std::vector<double> values;
};

struct Map {
  std::vector<Eigen::Vector3f> points;  // local coordinates, metres (or the file's unit)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // original = local + offset

  std::vector<uint16_t> intensity;
  std::vector<uint8_t> classification;  // ASPRS classes: 1 unclassified, 2 ground, ...
  std::vector<uint8_t> returnNumber;
  std::vector<uint8_t> numberOfReturns;
  std::vector<std::array<uint16_t, 3>> rgb;  // 16-bit per channel as in LAS
  std::vector<double> gpsTime;
  std::vector<ScalarField> extra;

  // Where the map came from.
  std::string sourcePath;
  std::string format;  // "las", "pcd", "ply", "xyz", "synth"
  int lasVersionMajor = 0, lasVersionMinor = 0, lasPointFormat = -1;
  std::string crs;  // WKT or GeoTIFF key description, verbatim; empty when unknown
  std::string lasCompression;  // LAZ: "LASzip layered chunked (3), chunk 50000: ..."; empty for plain LAS
  int lazCompressor = 0;       // LAZ: LASzip compressor 1-3; 0 when not compressed
  uint32_t lazChunkSize = 0;   // LAZ: points per chunk, 0xFFFFFFFF for variable chunks
  uint64_t droppedInvalid = 0;  // points with NaN/Inf coordinates dropped on load
  // LAS/LAZ: the file's integer grid, original = X * lasScale + lasOffset per axis. The LAS writer keeps it (so
  // LAS -> crop/voxel -> LAS loses nothing the file had); zero scale when the map did not come from LAS.
  Eigen::Vector3d lasScale = Eigen::Vector3d::Zero();
  Eigen::Vector3d lasOffset = Eigen::Vector3d::Zero();
  // How the unit of the coordinates was known (units.h): "crs" (the CRS names it; coordinates stay in it),
  // "declared" (the user declared declaredUnit; converted to metres on read), "assumed" (nobody said: metres).
  std::string unitSource = "assumed";
  std::string declaredUnit;  // "mm", "cm", "m", "ft", "us-ft" as declared (--units, the project); "" = none

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }

  bool hasIntensity() const { return !intensity.empty(); }
  bool hasClassification() const { return !classification.empty(); }
  bool hasReturns() const { return !returnNumber.empty(); }
  bool hasRgb() const { return !rgb.empty(); }
  bool hasGpsTime() const { return !gpsTime.empty(); }

  Eigen::Vector3d toOriginal(const Eigen::Vector3f& local) const { return local.cast<double>() + offset; }
  Eigen::Vector3f toLocal(const Eigen::Vector3d& original) const { return (original - offset).cast<float>(); }

  // Names of the attributes present ("intensity", "classification", ..., then extra field names).
  std::vector<std::string> attributeNames() const;
  // Throws if an attribute vector is neither empty nor the size of points.
  void validate() const;
  // A new map holding only the points in idx (attributes follow); offset and metadata are kept.
  Map subset(const Indices& idx) const;
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(0), max = Eigen::Vector3d::Constant(0);
  bool valid = false;
};

// Bounds of the points in the original frame (double).
Bounds originalBounds(const Map& map);
// Bounds in local coordinates.
Bounds localBounds(const Map& map);
// 0..n-1.
Indices allIndices(const Map& map);

// Builds a map from original-frame coordinates: picks offset = floor(min) per axis and stores local floats.
// Non-finite points are dropped and counted in droppedInvalid.
Map mapFromOriginal(const std::vector<Eigen::Vector3d>& original);
// The offset cropcloud chooses for a cloud with these original-frame bounds (floor of the minimum).
Eigen::Vector3d chooseOffset(const Eigen::Vector3d& minCorner);

}  // namespace cc
