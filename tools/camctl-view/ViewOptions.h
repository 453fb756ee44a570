#pragma once
// The command line of camctl-view (and the parts of it bench_view shares): parsed into a
// plain struct, validated completely before anything is loaded or rendered, so a bad
// argument costs nothing and is reported as one camctl::Error naming the option.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <osg/Vec3d>

namespace camctl::view {

struct ImageSize {
  int width = 1280;
  int height = 720;
};

struct ViewOptions {
  // Each side of a frame is at most this: 8192² RGBA is 256 MiB per image, far beyond
  // any sensible headless rendering, while still allowing 8K output.
  static constexpr int kMaxSide = 8192;
  static constexpr int kMaxFrames = 1000000;

  std::vector<std::string> models;
  ImageSize size;
  int frames = 1;
  // Fixed look-at camera: any part left out comes from the home position.
  std::optional<osg::Vec3d> eye, center, up;
  std::string pathFile;  // --path: an osg::AnimationPath text file
  bool orbit = false;
  std::string output = "out.png";
  bool stats = false;
  bool help = false;

  // Throws camctl::Error("option '--size': ...") etc. for anything malformed.
  static ViewOptions parse(int argc, const char* const* argv);
  static const char* usage();

  // Shared with bench_view: strict parsers that accept the whole text or throw.
  static ImageSize parseSize(std::string_view option, std::string_view text);
  static int parseFrames(std::string_view option, std::string_view text);
  static osg::Vec3d parseVector(std::string_view option, std::string_view text);
};

}  // namespace camctl::view
