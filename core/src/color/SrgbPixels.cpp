#include "camctl/color/SrgbPixels.h"

#include <functional>
#include <sstream>

#include "camctl/Error.h"

namespace camctl {

void validateSrgbPixels(std::span<const float> in, std::span<const float> out, int channels,
                        std::string_view what) {
  std::ostringstream message;
  message << what << ": ";
  if (channels != 3 && channels != 4) {
    message << "pixels must have 3 or 4 channels, got " << channels;
    throw Error(message.str());
  }
  if (in.size() != out.size()) {
    message << "mismatched sizes: the input holds " << in.size() << " floats, the output "
            << out.size();
    throw Error(message.str());
  }
  if (in.size() % static_cast<std::size_t>(channels) != 0) {
    message << "the buffer of " << in.size() << " floats is not a whole number of " << channels
            << "-channel pixels";
    throw Error(message.str());
  }
  const std::less<const float*> before;
  const bool same = in.data() == out.data();
  const bool disjoint =
      !before(out.data(), in.data() + in.size()) || !before(in.data(), out.data() + out.size());
  if (!same && !disjoint && !in.empty()) {
    message << "the input and output buffers overlap (only fully in-place use is allowed)";
    throw Error(message.str());
  }
}

}  // namespace camctl
