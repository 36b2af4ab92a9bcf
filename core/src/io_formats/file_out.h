// A buffered output file for the writers that turns every short write or failed close into cc::Error, so
// writeAtomically() can discard the temporary instead of renaming a half-written file into place.
#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "cropcloud/error.h"

namespace cc::formats {

class OutFile {
 public:
  // tmp is the file actually written; target is the name the user gave, used in messages.
  OutFile(const std::string& tmp, const std::string& target) : target_(target) {
    f_ = std::fopen(tmp.c_str(), "wb");
    if (!f_) throwProcessing(target_, std::string("cannot create the file: ") + std::strerror(errno));
    std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
  }
  ~OutFile() {
    if (f_) std::fclose(f_);
  }
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;

  void write(const void* p, size_t n) {
    if (n > 0 && std::fwrite(p, 1, n, f_) != n)
      throwProcessing(target_, std::string("write failed: ") + std::strerror(errno));
  }
  void write(const std::string& s) { write(s.data(), s.size()); }
  void close() {
    std::FILE* f = f_;
    f_ = nullptr;
    if (std::fclose(f) != 0) throwProcessing(target_, std::string("write failed: ") + std::strerror(errno));
  }

 private:
  std::FILE* f_ = nullptr;
  std::string target_;
};

}  // namespace cc::formats
