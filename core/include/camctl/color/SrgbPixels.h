#pragma once
// Interleaved float image buffers of encoded sRGB in [0, 1], `channels` floats per pixel
// (3: RGB, 4: RGBA; channels after the third are copied unchanged), and the parallel loop
// that pushes every pixel through a transform in CIE Lab: the common path of ColorField,
// AffineColorMap and the LUT baker. Results are clamped to the displayable [0, 1], as the
// thesis does when balanced colors leave the gamut (ch. 5 §4.3).
#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "camctl/color/ColorSpace.h"
#include "camctl/geometry/ParallelFor.h"

namespace camctl {

// Throws camctl::Error naming `what` when channels is not 3 or 4, the sizes of `in` and
// `out` differ or are not a whole number of pixels, or the two buffers overlap without
// being the same buffer (in place, in == out, is allowed).
void validateSrgbPixels(std::span<const float> in, std::span<const float> out, int channels,
                        std::string_view what);

inline Eigen::Vector3d clampToUnitCube(const Eigen::Vector3d& rgb) {
  return rgb.cwiseMax(0.0).cwiseMin(1.0);
}

// out = labToSrgb(labTransform(srgbToLab(in))) per pixel, clamped, on `threads` workers
// (0: all hardware threads). Non-finite results are written as they come.
template <typename LabTransform>
void transformSrgbPixels(std::span<const float> in, std::span<float> out, int channels,
                         unsigned threads, const LabTransform& labTransform,
                         std::string_view what = "sRGB pixel transform") {
  validateSrgbPixels(in, out, channels, what);
  const std::size_t stride = static_cast<std::size_t>(channels);
  const std::size_t pixels = in.size() / stride;
  parallelFor(pixels, threads, [&](std::size_t p) {
    const float* source = in.data() + p * stride;
    float* destination = out.data() + p * stride;
    const Eigen::Vector3d srgb(source[0], source[1], source[2]);
    const Eigen::Vector3d result = clampToUnitCube(labToSrgb(labTransform(srgbToLab(srgb))));
    for (std::size_t c = 3; c < stride; ++c) destination[c] = source[c];
    for (int c = 0; c < 3; ++c) destination[c] = static_cast<float>(result[c]);
  });
}

}  // namespace camctl
