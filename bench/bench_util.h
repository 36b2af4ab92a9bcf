// Small helpers shared by the benchmarks: wall and process-CPU clocks, and the process's resident memory.
#pragma once
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>

namespace cc::bench {

// Wall and CPU (every thread of the process) milliseconds since construction.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = cpuMs();
  static double cpuMs() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
  double wallMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  }
  double cpuMsSince() const { return cpuMs() - cpu0; }
};

// A /proc/self/status field in kB ("VmRSS:", "VmHWM:"), -1 when unavailable.
inline long statusKb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::string(key).size());
  return -1;
}

// Resets VmHWM to the current resident size (Linux >= 4.0), so a later VmHWM is the peak of what follows.
inline bool resetPeakResident() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  return bool(f);
}

}  // namespace cc::bench
