#include "synth/synth_util.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cropcloud/error.h"

namespace cc::synth {

double Rng::gauss() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  // 1 - uniform() is in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - uniform(), u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * M_PI * u2;
  spare_ = r * std::sin(a);
  hasSpare_ = true;
  return r * std::cos(a);
}

double Rng::exponential(double mean) { return -mean * std::log(1.0 - uniform()); }

SceneBuilder::SceneBuilder(const SynthCommon& common, size_t expectedPoints)
    : common_(common), rng_(common.seed) {
  points_.reserve(expectedPoints + expectedPoints / 16);
  ground_.reserve(expectedPoints + expectedPoints / 16);
}

void SceneBuilder::add(const Eigen::Vector3d& p, bool ground) {
  const double s = common_.noiseM;
  const double h = 0.3 * s;
  addExact({p.x() + rng_.gauss(h), p.y() + rng_.gauss(h), p.z() + rng_.gauss(s)}, ground);
}

void SceneBuilder::addExact(const Eigen::Vector3d& p, bool ground) {
  points_.push_back(p.cast<float>());
  ground_.push_back(ground ? 1 : 0);
}

Map SceneBuilder::finish(std::vector<uint8_t>& isGround, Eigen::Vector3d& shiftToMap) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  for (const auto& p : points_) lo = lo.cwiseMin(p);
  Map m;
  m.format = "synth";
  if (points_.empty()) lo.setZero();
  m.offset = chooseOffset(common_.origin + lo.cast<double>());
  shiftToMap = common_.origin - m.offset;
  for (auto& p : points_) p = (p.cast<double>() + shiftToMap).cast<float>();
  m.points = std::move(points_);
  m.classification.resize(ground_.size());
  for (size_t i = 0; i < ground_.size(); ++i) m.classification[i] = ground_[i] ? 2 : 1;
  isGround = std::move(ground_);
  points_.clear();
  ground_.clear();
  return m;
}

size_t targetPoints(const SynthCommon& common, size_t sceneDefault) {
  return common.points ? common.points : sceneDefault;
}

void validateCommon(const SynthCommon& common) {
  if (!common.origin.allFinite()) throwUsage("--origin", "the origin must be finite");
  if (!std::isfinite(common.noiseM) || common.noiseM < 0 || common.noiseM > 1)
    throwUsage("noise", "noise sd must be between 0 and 1 m", "the scenes use 0.004-0.03 m");
  // 16 bytes per point while generating plus the map: 200 M points is already several GB.
  if (common.points > 200'000'000)
    throwUsage("--points", "at most 200,000,000 points", "generate a smaller scene or tile several seeds");
}

void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0) throwUsage(name, "must be a positive number");
}

void requireCount(long v, long lo, long hi, const char* name) {
  if (v < lo || v > hi)
    throwUsage(name, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
}

Eigen::Vector4d planeInMapFrame(const Eigen::Vector3d& normal, double d, const Eigen::Vector3d& shift) {
  const Eigen::Vector3d n = normal.normalized();
  const double dn = d / normal.norm();
  // n.(p_map - shift) + dn = 0
  return {n.x(), n.y(), n.z(), dn - n.dot(shift)};
}

double percentile(std::vector<float>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q / 100.0 * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(lo);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size() || frac == 0) return a;
  const double b = *std::min_element(v.begin() + static_cast<long>(lo) + 1, v.end());
  return a + frac * (b - a);
}

double maxPairDistanceXY(const std::vector<Eigen::Vector2d>& input) {
  if (input.size() < 2) return 0;
  std::vector<Eigen::Vector2d> pts = input;
  std::sort(pts.begin(), pts.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  size_t k = 0;
  for (const auto& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double best = 0;
  for (size_t i = 0; i < hull.size(); ++i)
    for (size_t j = i + 1; j < hull.size(); ++j) best = std::max(best, (hull[i] - hull[j]).squaredNorm());
  return std::sqrt(best);
}

}  // namespace cc::synth
