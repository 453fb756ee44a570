#pragma once
// The command line of camctl-roadmap (CLI11 subcommands build, info, render), parsed into a
// plain struct and validated completely before any scene is loaded, so a bad argument
// costs nothing and is reported as one camctl::Error naming the option.
#include <cstddef>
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

  // build. Without --dx, settings.cellSize is chosen for about `sphereBudget` spheres
  // (camctl::RoadmapBudget; --spheres, default 3000) once the scene is loaded; --dx and
  // --spheres together are an error (one sets Δx, the other picks it).
  camctl::RoadmapSettings settings;
  std::optional<std::size_t> sphereBudget;
  // The fine boxes given without their own Δx (indices into settings.fineRegions): Δx/2 of
  // the coarse grid. With a sphere budget they are resolved by settingsAt() and not
  // counted by the budget search (their Δx follows the coarse one).
  std::vector<std::size_t> halfCellFineBoxes;

  // The settings without the fine boxes that follow Δx: what the budget search measures.
  camctl::RoadmapSettings budgetSettings() const;
  // The settings at coarse spacing `cellSize`, every fine box resolved; validated.
  camctl::RoadmapSettings settingsAt(float cellSize) const;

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
