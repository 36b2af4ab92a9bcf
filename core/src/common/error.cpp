#include "cropcloud/error.h"

namespace cc {
namespace {
std::string compose(const std::string& file, const std::string& problem, const std::string& hint) {
  std::string s = file.empty() ? problem : file + ": " + problem;
  if (!hint.empty()) s += " (" + hint + ")";
  return s;
}
}  // namespace

Error::Error(ErrorKind kind, std::string file, std::string problem, std::string hint)
    : std::runtime_error(compose(file, problem, hint)),
      kind_(kind),
      file_(std::move(file)),
      problem_(std::move(problem)),
      hint_(std::move(hint)) {}

void throwInput(const std::string& file, const std::string& problem, const std::string& hint) {
  throw Error(ErrorKind::Input, file, problem, hint);
}
void throwProcessing(const std::string& stage, const std::string& problem, const std::string& hint) {
  throw Error(ErrorKind::Processing, stage, problem, hint);
}
void throwUsage(const std::string& option, const std::string& problem, const std::string& hint) {
  throw Error(ErrorKind::Usage, option, problem, hint);
}

}  // namespace cc
