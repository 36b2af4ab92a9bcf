// The 3D hull goes through qhull (PCL's ConvexHull). Degenerate inputs are caught first: qhull reports them as
// errors on stderr and PCL then returns an empty hull, which would look like a measurement. The volume is summed
// from the hull's triangles here rather than asked of qhull ("FA"), which prints statistics to stderr per hull.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "cropcloud/traits.h"

namespace cc {

double convexHullVolume(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 4) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= double(pts.size());
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
  // Coplanar (or collinear, or one point): the thinnest spread is below a micrometre per metre of extent.
  if (!(ev(0) > 1e-12 * ev(2))) return 0.0;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(pts.size());
  for (const auto& p : pts) {
    const Eigen::Vector3d q = p - mean;  // centred so floats keep sub-millimetre detail
    cloud->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
  }
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setDimension(3);
  hull.setComputeAreaVolume(false);
  pcl::PointCloud<pcl::PointXYZ> out;
  std::vector<pcl::Vertices> facets;
  hull.reconstruct(out, facets);
  if (out.empty()) return 0.0;
  // The points were centred on their mean, which lies inside the convex hull, so every facet triangle spans a
  // tetrahedron with the origin whose volumes add up regardless of the facet's winding.
  double volume = 0.0;
  for (const auto& f : facets) {
    if (f.vertices.size() < 3) continue;
    const Eigen::Vector3d a = out[f.vertices[0]].getVector3fMap().cast<double>();
    for (size_t k = 1; k + 1 < f.vertices.size(); ++k) {
      const Eigen::Vector3d b = out[f.vertices[k]].getVector3fMap().cast<double>();
      const Eigen::Vector3d c = out[f.vertices[k + 1]].getVector3fMap().cast<double>();
      volume += std::abs(a.dot(b.cross(c))) / 6.0;
    }
  }
  return volume;
}

}  // namespace cc
