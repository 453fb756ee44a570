#pragma once
// One color reference of the balancing (ch. 5 §2.1): a source color c_i and the target
// color d_i it should map to, both in CIE L*a*b* (D65). The constraint vector is
// v_i = d_i − c_i (ch. 5 eq. 1).
#include <cstddef>
#include <span>
#include <string_view>

#include <Eigen/Core>

namespace camctl {

struct ColorCorrespondence {
  Eigen::Vector3d source = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();

  Eigen::Vector3d vector() const { return target - source; }
};

// Throws camctl::Error naming `what` and the first bad correspondence when the set is
// empty, holds fewer than `minimumCount` pairs, or holds a non-finite color.
void validateCorrespondences(std::span<const ColorCorrespondence> correspondences,
                             std::string_view what, std::size_t minimumCount = 1);

}  // namespace camctl
