#pragma once
// How the benchmarks print numbers in their tables.
#include <cstdio>
#include <string>

namespace camctl::bench {

// `v` with `digits` decimals ("%.*f").
inline std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace camctl::bench
