#include "camctl/color/ColorCorrespondence.h"

#include <sstream>

#include "camctl/Error.h"

namespace camctl {

namespace {

std::string formatColor(const Eigen::Vector3d& color) {
  std::ostringstream text;
  text << "(" << color.x() << ", " << color.y() << ", " << color.z() << ")";
  return text.str();
}

}  // namespace

void validateCorrespondences(std::span<const ColorCorrespondence> correspondences,
                             std::string_view what, std::size_t minimumCount) {
  if (correspondences.empty()) {
    throw Error(std::string(what) + ": the correspondence set is empty");
  }
  if (correspondences.size() < minimumCount) {
    std::ostringstream message;
    message << what << ": needs at least " << minimumCount << " correspondences, got "
            << correspondences.size();
    throw Error(message.str());
  }
  for (std::size_t i = 0; i < correspondences.size(); ++i) {
    const auto check = [&](const Eigen::Vector3d& color, const char* role) {
      if (color.allFinite()) return;
      std::ostringstream message;
      message << what << ": correspondence " << i << " has a non-finite " << role << " color "
              << formatColor(color);
      throw Error(message.str());
    };
    check(correspondences[i].source, "source");
    check(correspondences[i].target, "target");
  }
}

}  // namespace camctl
