// The 3D hull goes through qhull (PCL's ConvexHull). Degenerate inputs are caught first: qhull reports them as
// errors on stderr and PCL then returns an empty hull, which would look like a measurement.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <Eigen/Eigenvalues>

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
  hull.setComputeAreaVolume(true);
  pcl::PointCloud<pcl::PointXYZ> out;
  hull.reconstruct(out);
  if (out.empty()) return 0.0;
  return hull.getTotalVolume();
}

}  // namespace cc
