// cc::Error: the one exception type core throws. It names the file (or stage), the problem and a hint, so the
// CLI can print one line and choose an exit code, and the GUI can show a dialog. Core never calls exit()/abort().
#pragma once
#include <stdexcept>
#include <string>

namespace cc {

enum class ErrorKind {
  Input,       // unreadable, truncated or invalid input: CLI exit code 2
  Processing,  // the routine could not produce a result from valid input: CLI exit code 3
  Usage,       // bad parameters given by the caller: CLI exit code 1
  Cancelled    // the user cancelled through Progress
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string file, std::string problem, std::string hint = {});

  ErrorKind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }
  const std::string& hint() const { return hint_; }

 private:
  ErrorKind kind_;
  std::string file_, problem_, hint_;
};

// Shorthands used throughout core.
[[noreturn]] void throwInput(const std::string& file, const std::string& problem, const std::string& hint = {});
[[noreturn]] void throwProcessing(const std::string& stage, const std::string& problem,
                                  const std::string& hint = {});
[[noreturn]] void throwUsage(const std::string& option, const std::string& problem, const std::string& hint = {});

}  // namespace cc
