// ICP and assembly speed on generated scenes at UTM coordinates. Prints wall and process-CPU figures (the machine
// may be shared, so CPU time is the fairer one); asserts nothing. Usage: bench_register [points, default 2000000].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "core/register_util.h"
#include "cropcloud/assemble.h"
#include "cropcloud/register.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {

double cpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
double wallMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? size_t(std::atoll(argv[1])) : 2000000;
  OrchardParams op;
  op.furrows = 4;
  op.treesPerFurrow = 10;
  op.common.points = n;
  const Map scene = makeOrchard(op).map;
  const Bounds b = originalBounds(scene);
  const Eigen::Matrix4d motion =
      test::motionAbout(0.5 * (b.min + b.max), test::handRotation(0.3, -0.2, 1.5), {0.3, -0.2, 0.1});
  const Map ref = mapFromOriginal(test::originalPoints(scene, 0, 2));
  const Map mov = test::movedMap(test::originalPoints(scene, 1, 2), motion);
  for (double spacing : {0.05, 0.0}) {
    IcpParams p;
    p.maxCorrespondenceM = 1.0;
    p.sampleSpacingM = spacing;
    const double w0 = wallMs(), c0 = cpuMs();
    const IcpResult r = alignIcp(ref, allIndices(ref), mov, allIndices(mov), p);
    const double wall = wallMs() - w0, cpu = cpuMs() - c0;
    const double pairs = double(r.samples) * (r.iterations + 1);
    std::printf("ICP reference %zu pts, %zu samples (spacing %.2f m), %d iterations: %.0f ms wall, %.0f ms CPU, "
                "%.2f M point-pairings/s (CPU), residual %.4f m, error %.4f deg\n",
                ref.size(), r.samples, spacing, r.iterations, wall, cpu, pairs / cpu / 1e3, r.rmsM,
                rotationAngleDeg(r.transform * motion));
  }
  // Assembly: every point at its own time on a trajectory (the costliest case: one slerp per point).
  Trajectory t;
  t.sourcePath = "bench";
  for (int k = 0; k <= 100; ++k)
    t.poses.push_back({double(k), Eigen::Vector3d(500000 + k, 5000000, 120),
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()))});
  Frame f;
  f.name = "bench";
  f.points = scene;
  f.points.offset.setZero();
  f.points.gpsTime.resize(scene.size());
  for (size_t i = 0; i < scene.size(); ++i) f.points.gpsTime[i] = 100.0 * double(i) / double(scene.size());
  PlatformMotion pm;
  pm.kind = PlatformMotion::Kind::Trajectory;
  pm.trajectory = t;
  const double w0 = wallMs(), c0 = cpuMs();
  const Map out = assembleFrames({{{f}, rigidFromRpyDeg({0, 0, 0}, 0, 90, 90)}}, pm);
  const double wall = wallMs() - w0, cpu = cpuMs() - c0;
  std::printf("assemble %zu points, one pose per point: %.0f ms wall, %.0f ms CPU, %.2f M points/s (CPU)\n",
              out.size(), wall, cpu, double(out.size()) / cpu / 1e3);
  return 0;
}
