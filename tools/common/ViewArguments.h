#pragma once
// Command-line values of the rendering tools (camctl-view, camctl-roadmap render, the view
// and stereo benchmarks): frame size, frame count and vectors, parsed strictly with the
// shared camctl::cli conventions; every problem is one camctl::Error naming the option.
#include <string_view>

#include <osg/Vec3d>

#include "common/ImageSize.h"

namespace camctl::cli {

// Each side of a frame is at most this: 8192² RGBA is 256 MiB per image, far beyond any
// sensible headless rendering, while still allowing 8K output.
inline constexpr int kMaxSide = 8192;
inline constexpr int kMaxFrames = 1000000;

// "WIDTHxHEIGHT", each side 1..kMaxSide.
camctl::view::ImageSize parseSize(std::string_view option, std::string_view text);
// 1..kMaxFrames.
int parseFrames(std::string_view option, std::string_view text);
// "x,y,z", finite.
osg::Vec3d parseVector(std::string_view option, std::string_view text);

}  // namespace camctl::cli
