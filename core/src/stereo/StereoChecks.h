#pragma once
// Input checks shared by the stereo sources: one wording for every message. Messages
// are streamed, not concatenated: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

#include "camctl/Error.h"
#include "camctl/stereo/DepthRange.h"

namespace camctl::stereo_checks {

inline bool positiveFinite(double value) {
  return std::isfinite(value) && value > 0.0;
}

struct Range {
  const DepthRange& range;
};

inline std::ostream& operator<<(std::ostream& out, Range r) {
  return out << '[' << r.range.near << ", " << r.range.far << ']';
}

// Error whose message is all of `parts` streamed in order.
template <typename... Parts>
Error error(const Parts&... parts) {
  std::ostringstream message;
  message.precision(10);
  (message << ... << parts);
  return Error(message.str());
}

inline void requirePositive(const char* owner, const char* what, double value) {
  if (!positiveFinite(value))
    throw error(owner, ": ", what, " must be positive and finite (got ", value, ")");
}

}  // namespace camctl::stereo_checks
