// libFuzzer target for the ASCII XYZ/CSV reader. readAscii takes a path, so each input goes to one temporary file
// per process. The only acceptable failure is a cc::Error.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/cropcloud-fuzz-ascii-" + std::to_string(::getpid()) + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const cc::Map m = cc::readAscii(path);
    m.validate();
  } catch (const cc::Error&) {
  }
  return 0;
}
