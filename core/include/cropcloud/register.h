// Registration: aligning one map to another with point-to-plane ICP (issue 6, "aligning flights"; seed 001 stitches
// its slide-rail blocks the same way after a coarse shift). Transforms are rigid 4x4 matrices acting on ORIGINAL
// frame coordinates (x' = R x + t, double precision); the maths runs in a local frame around a shared origin so
// UTM-sized maps (x ~ 5e5, y ~ 5e6 m) keep sub-millimetre precision.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

// How the starting transform is guessed before ICP refines it (it is composed AFTER IcpParams::initial).
enum class CoarseAlignment {
  None,         // start from IcpParams::initial only (georeferenced flights are already within decimetres)
  Centroid,     // translate the moving selection's centroid onto the reference's
  GroundLevel,  // translate in z only: match the 5th percentiles of z (the ground under a growing crop)
};

struct IcpParams {
  double maxCorrespondenceM = 0.5;  // pairs farther apart are never matched (CLI --max-distance)
  int maxIterations = 60;
  double translationToleranceM = 1e-5;  // converged when one step moves the map less than this ...
  double rotationToleranceDeg = 1e-4;   // ... and turns it less than this
  int normalNeighbours = 20;            // k of the local PCA that gives each reference point its normal
  // Reference points whose neighbourhood is not a surface (PCA surface variation l0/(l0+l1+l2) above this) are
  // never matched: growing canopy is rough, ground and stable structures (posts, pots, walls) are smooth. The
  // largest possible value, 1/3, keeps every point.
  double maxSurfaceVariation = 1.0 / 3.0;
  // Robust rejection: point-to-plane residuals beyond rejectMads * 1.4826 * MAD (a sigma estimate) are dropped each
  // iteration, but never below minRejectM (so exact data keeps its pairs).
  double rejectMads = 3.0;
  double minRejectM = 0.002;
  double sampleSpacingM = 0.05;  // the moving selection is thinned to one point (centroid) per voxel of this edge
  size_t maxSamples = 300000;    // and then strided to at most this many points (0 = no cap)
  CoarseAlignment coarse = CoarseAlignment::None;
  Eigen::Matrix4d initial = Eigen::Matrix4d::Identity();  // original frame; e.g. a user's known shift
};

struct IcpResult {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // moving -> reference, original frame
  double rmsM = 0;          // RMS point-to-plane residual of the final inliers
  double initialRmsM = 0;   // the same over the pairs found at the starting transform
  double inlierFraction = 0;  // final inliers / samples used
  size_t samples = 0, inliers = 0;
  int iterations = 0;
  bool converged = false;  // false: maxIterations was reached first
  // Smallest / largest eigenvalue of the normal equations (rotations scaled by the samples' radius): near 0 means
  // some motion is not constrained by the data (a flat field alone cannot fix x, y and the heading).
  double constraint = 0;
};

// Aligns `moving` (points movingSel) to `reference` (points referenceSel). Throws Usage on bad parameters, Input on
// an empty selection or non-finite points, Processing when too few pairs lie within maxCorrespondenceM.
// Complexity: O(n log n) for the reference k-d tree, O(samples log n) per iteration; parallel, results do not
// depend on the thread count.
IcpResult alignIcp(const Map& reference, const Indices& referenceSel, const Map& moving, const Indices& movingSel,
                   const IcpParams& params = {}, Progress& progress = noProgress());

// A copy of map with every point moved by the original-frame rigid transform (attributes kept). The offset is
// kept unless the map moves by more than a kilometre, so local floats stay small.
Map transformMap(const Map& map, const Eigen::Matrix4d& originalFrameTransform);

// The points of map whose class is one of classes (every point when classes is empty): ICP on the ground (2) and
// stable structures of growing crops. Throws Input naming mapName when the map has no classification or no point
// has one of the classes.
Indices pointsOfClasses(const Map& map, const std::vector<int>& classes, const std::string& mapName);

// Rotation from roll, pitch, yaw in degrees: R = Rz(yaw) Ry(pitch) Rx(roll) (the ZYX convention of ROS tf and of
// seed 002's Tp = Rz Ry Rx T).
Eigen::Matrix3d rotationFromRpyDeg(double rollDeg, double pitchDeg, double yawDeg);
// The inverse: roll, pitch, yaw in degrees (pitch in [-90, 90]).
Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& r);
// A rigid 4x4: x' = R(roll, pitch, yaw) x + (tx, ty, tz).
Eigen::Matrix4d rigidFromRpyDeg(const Eigen::Vector3d& translationM, double rollDeg, double pitchDeg, double yawDeg);
// Angle of the rotation part, degrees.
double rotationAngleDeg(const Eigen::Matrix4d& t);

}  // namespace cc
