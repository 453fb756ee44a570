#pragma once
// bench_color's synthetic inputs: a smooth camera change in Lab, random colors and
// reference pairs through that change, and a photo-like test frame, each from a fixed
// seed (std::mt19937 and the standard distributions).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl::bench {

// The synthetic camera change (Lab -> Lab): tone curve, hue shear, white balance.
Eigen::Vector3d cameraChange(const Eigen::Vector3d& lab);
// `count` random colors (camctl/sim/RandomColors.h) paired with their image under cameraChange().
std::vector<ColorCorrespondence> references(std::size_t count, unsigned seed);
// A photo-like sRGB frame (3 floats per pixel): smooth color gradients (neighbouring
// pixels have similar colors, as in real footage, which is what makes LUT reads
// cache-friendly) with a little per-pixel noise, covering the whole sRGB cube.
std::vector<float> testFrame(std::size_t width, std::size_t height, unsigned seed);

}  // namespace camctl::bench
