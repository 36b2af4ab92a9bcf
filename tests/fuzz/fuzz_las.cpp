// libFuzzer target for the LAS reader: parses the input from memory (no disk), so every byte pattern exercises
// header, VLR/EVLR and record validation. The only acceptable failure is a cc::Error.
#include <cstddef>
#include <cstdint>

#include "cropcloud/error.h"
#include "io_las/las_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const cc::Map m = cc::las::readFromMemory(data, size, "fuzz.las", cc::noProgress());
    m.validate();
  } catch (const cc::Error&) {
  }
  return 0;
}
