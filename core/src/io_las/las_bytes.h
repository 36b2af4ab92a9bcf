// Little-endian field access for the LAS code: memcpy keeps unaligned reads defined behaviour.
#pragma once
#include <cstdint>
#include <cstring>

namespace cc::las {

template <class T>
inline T get(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
inline void put(uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace cc::las
