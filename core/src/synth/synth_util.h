// Shared machinery of the synthetic scenes: a seeded random source whose output is fixed by the seed (our own
// uniform and Gaussian transforms over std::mt19937_64, whose sequence the standard pins down), a builder that
// turns scene-local points into a Map in the original frame, and small geometry helpers for the truths.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "cropcloud/synth.h"

namespace cc::synth {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  uint64_t below(uint64_t n) { return static_cast<uint64_t>(uniform() * static_cast<double>(n)); }
  bool chance(double p) { return uniform() < p; }
  // Standard normal by Box-Muller; the second value is kept for the next call.
  double gauss();
  double gauss(double sd) { return sd * gauss(); }
  // Exponential with the given mean.
  double exponential(double mean);

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool hasSpare_ = false;
};

// Collects scene-local points (metres, z up) with a ground flag, then builds the Map in the original frame.
class SceneBuilder {
 public:
  SceneBuilder(const SynthCommon& common, size_t expectedPoints);
  // Adds p plus sensor noise (sd noiseM vertically, 0.3 noiseM horizontally).
  void add(const Eigen::Vector3d& p, bool ground);
  // Adds p as it is (for callers that draw their own noise).
  void addExact(const Eigen::Vector3d& p, bool ground);
  Rng& rng() { return rng_; }
  size_t size() const { return points_.size(); }
  // Original frame = origin + scene-local. Offset = chooseOffset(original minimum), format "synth",
  // classification 2 for ground and 1 otherwise. shiftToMap receives (origin - offset): map-local = scene + shift.
  Map finish(std::vector<uint8_t>& isGround, Eigen::Vector3d& shiftToMap);

 private:
  SynthCommon common_;
  Rng rng_;
  std::vector<Eigen::Vector3f> points_;
  std::vector<uint8_t> ground_;
};

// Point count to generate: common.points or the scene's default.
size_t targetPoints(const SynthCommon& common, size_t sceneDefault);
// Throws a usage error naming the option when the common parameters are unusable.
void validateCommon(const SynthCommon& common);
void requirePositive(double v, const char* name);
void requireCount(long v, long lo, long hi, const char* name);

// Plane n.p + d = 0 (scene frame, n up) expressed in the map's local frame (p_map = p_scene + shift).
Eigen::Vector4d planeInMapFrame(const Eigen::Vector3d& normal, double d, const Eigen::Vector3d& shift);

// q-th percentile (0..100) with linear interpolation between order statistics; reorders v.
double percentile(std::vector<float>& v, double q);
// Largest XY distance between any two of the points (convex hull, then all hull pairs).
double maxPairDistanceXY(const std::vector<Eigen::Vector2d>& pts);

// Calls progress.check every `every` iterations of a generation loop.
inline void tick(Progress& progress, size_t i, size_t n, const char* stage) {
  if ((i & 0xFFFF) == 0) progress.check(n ? static_cast<double>(i) / static_cast<double>(n) : 1.0, stage);
}

}  // namespace cc::synth
