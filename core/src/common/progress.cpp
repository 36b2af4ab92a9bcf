#include "cropcloud/progress.h"

#include <string>

#include "cropcloud/error.h"

namespace cc {

void Progress::check(double fraction, std::string_view stage) {
  report(fraction, stage);
  if (cancelled()) throw Error(ErrorKind::Cancelled, std::string(stage), "cancelled by the user");
}

Progress& noProgress() {
  // Stateless, so sharing one instance between threads is safe.
  static Progress silent;
  return silent;
}

}  // namespace cc
