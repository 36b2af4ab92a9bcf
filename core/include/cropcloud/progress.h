// cc::Progress: a Qt-free progress reporter and cancel flag passed into long routines (Open3D style).
// The GUI implements it with signals, the CLI with a stderr bar; core calls check() in its loops, which throws
// Error(ErrorKind::Cancelled) once the user has asked to stop.
#pragma once
#include <string_view>

namespace cc {

class Progress {
 public:
  virtual ~Progress() = default;
  // fraction in [0, 1] of the current stage; stage is a short human label ("reading points").
  virtual void report(double fraction, std::string_view stage) { (void)fraction, (void)stage; }
  virtual bool cancelled() const { return false; }
  // Reports and throws Error(Cancelled) when cancelled() is true.
  void check(double fraction, std::string_view stage);
};

// A reporter that ignores everything; for tests and callers that do not care.
Progress& noProgress();

}  // namespace cc
