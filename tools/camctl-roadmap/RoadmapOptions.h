#pragma once
// The command line of camctl-roadmap (CLI11 subcommands build, info, render), parsed into a
// plain struct and validated completely before any scene is loaded, so a bad argument
// costs nothing and is reported as one camctl::Error naming the option.
#include <optional>
#include <string>
#include <vector>

#include <osg/Vec3d>

#include "camctl/planning/RoadmapSettings.h"
#include "common/ImageSize.h"

namespace camctl::roadmap {

struct RoadmapOptions {
  enum class Command { Build, Info, Render };
  Command command = Command::Info;
  bool help = false;

  // build SCENE -o FILE; info FILE; render FILE SCENE -o PNG
  std::string scene;
  std::string roadmapFile;
  std::string output;

  // build
  camctl::RoadmapSettings settings;

  // render
  std::optional<osg::Vec3d> focus;
  camctl::view::ImageSize size{1280, 720};
  std::optional<osg::Vec3d> eye, center, up;
  unsigned int show = 3;  // osgCamCtl::RoadmapNode::Visualization bits (spheres, portals)
  std::optional<float> opacity;
  bool wireframe = false;

  // Throws camctl::Error("option '--dx': ...") etc. for anything malformed or missing.
  static RoadmapOptions parse(int argc, const char* const* argv);
  // The --help text (CLI11's, from the same definitions).
  static std::string usage();
};

}  // namespace camctl::roadmap
