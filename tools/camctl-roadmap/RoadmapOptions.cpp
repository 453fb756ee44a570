#include "RoadmapOptions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string_view>

#include "common/CommandLine.h"
#include "common/ViewArguments.h"
#include "camctl/Error.h"
#include "osgCamCtl/RoadmapNode.h"

namespace camctl::roadmap {

namespace {

using camctl::cli::badValue;
using camctl::cli::parseInteger;
using camctl::cli::parseNumber;
using camctl::cli::parseNumberList;

[[noreturn]] void fail(const std::string& message) {
  throw camctl::Error(message);
}

float positive(std::string_view option, std::string_view text, const char* what) {
  const double v = parseNumber(option, text);
  if (!(v > 0.0) || v > std::numeric_limits<float>::max())
    badValue(option, text, std::string(what).append(" must be > 0"));
  return static_cast<float>(v);
}

float nonNegative(std::string_view option, std::string_view text, const char* what) {
  const double v = parseNumber(option, text);
  if (v < 0.0 || v > std::numeric_limits<float>::max())
    badValue(option, text, std::string(what).append(" must be ≥ 0"));
  return static_cast<float>(v);
}

// "x0,y0,z0,x1,y1,z1" with x0 < x1, y0 < y1, z0 < z1; a 7th number (allowed only when
// `cellSize` is given) is written there.
camctl::Aabb parseBox(std::string_view option, std::string_view text,
                      std::optional<float>* cellSize) {
  const std::vector<double> v = parseNumberList(option, text);
  if (v.size() != 6 && !(cellSize && v.size() == 7))
    badValue(option, text,
             cellSize ? "expected x0,y0,z0,x1,y1,z1 or x0,y0,z0,x1,y1,z1,dx"
                      : "expected x0,y0,z0,x1,y1,z1");
  camctl::Aabb box;
  box.min = Eigen::Vector3f(float(v[0]), float(v[1]), float(v[2]));
  box.max = Eigen::Vector3f(float(v[3]), float(v[4]), float(v[5]));
  if (!(box.min.array() < box.max.array()).all())
    badValue(option, text, "each minimum must be below its maximum");
  if (v.size() == 7) {
    if (!(v[6] > 0.0)) badValue(option, text, "the box's Δx must be > 0");
    *cellSize = static_cast<float>(v[6]);
  }
  return box;
}

unsigned int parseShow(std::string_view option, std::string_view text) {
  unsigned int mask = 0;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = camctl::cli::parseChoice(
        option, rest.substr(0, comma), {"spheres", "portals", "edges", "all", "none"});
    if (item == "spheres") mask |= osgCamCtl::RoadmapNode::Spheres;
    if (item == "portals") mask |= osgCamCtl::RoadmapNode::Portals;
    if (item == "edges") mask |= osgCamCtl::RoadmapNode::Edges;
    if (item == "all") mask |= osgCamCtl::RoadmapNode::All;
    if (comma == std::string_view::npos) return mask;
    rest = rest.substr(comma + 1);
  }
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

const char* RoadmapOptions::usage() {
  return "usage: camctl-roadmap build SCENE -o FILE.camroadmap [--dx X] [--rmin R] [--rmax R]\n"
         "                      [--rays N] [--early-out K] [--vis-distance F] [--threads T]\n"
         "                      [--seed S] [--ray-caster grid|bullet]\n"
         "                      [--bounds x0,y0,z0,x1,y1,z1] [--fine-box "
         "x0,y0,z0,x1,y1,z1[,dx]]...\n"
         "       camctl-roadmap info FILE.camroadmap\n"
         "       camctl-roadmap render FILE.camroadmap SCENE --focus x,y,z -o OUT.png\n"
         "                      [--size WxH] [--eye x,y,z] [--center x,y,z] [--up x,y,z]\n"
         "                      [--show spheres,portals,edges|all] [--opacity A] [--wireframe]\n"
         "\n"
         "build   precomputes the visibility-aware roadmap of SCENE (thesis ch. 3 §2.1): grid\n"
         "        spacing --dx (default 1), sphere radii clamped to [--rmin, --rmax] (default\n"
         "        0 and 4·dx), --rays Monte Carlo rays per sphere pair (default 32, early-out\n"
         "        after --early-out 8 agreeing rays, 0: off), pairs within --vis-distance of\n"
         "        the region's diagonal (default 1), --fine-box regions with their own Δx\n"
         "        (default dx/2), --bounds instead of the scene's bounding box. Prints the\n"
         "        Table 1 figures; a progress bar goes to stderr when it is a terminal.\n"
         "info    prints a roadmap file's Table 1 figures and build settings.\n"
         "render  draws the roadmap over SCENE (the scene it was built for), colored by the\n"
         "        visibility from the focus point's sphere: red hidden, green visible.\n"
         "        Default view: the scene's home position (osgviewer's); --show default\n"
         "        spheres,portals; --opacity of the translucent spheres (default 0.3).\n"
         "SCENE: anything camctl-view loads (.osgt, .osgb, .obj, .bsp, ...). Errors: one line\n"
         "on stderr, exit status 2, no output file left behind.\n";
}

RoadmapOptions RoadmapOptions::parse(int argc, const char* const* argv) {
  RoadmapOptions options;
  camctl::cli::CommandLine line(argc, argv);
  std::vector<std::string> positionals;
  std::optional<float> dx;
  float rmin = 0.0f, rmax = 0.0f;
  std::optional<std::uint32_t> earlyOut;
  std::vector<std::pair<camctl::Aabb, std::optional<float>>> fineBoxes;
  // Options of one command only, to report a misplaced one.
  std::string buildOption, renderOption;
  auto build = [&] { buildOption = std::string(line.name()); };
  auto render = [&] { renderOption = std::string(line.name()); };
  while (line.next()) {
    if (line.positional()) {
      positionals.emplace_back(line.argument());
    } else if (line.is("--help") || line.is("-h")) {
      options.help = line.flag();
      return options;
    } else if (line.is("-o") || line.is("--out")) {
      options.output = line.text();
    } else if (line.is("--dx")) {
      build();
      dx = positive(line.name(), line.value(), "Δx");
    } else if (line.is("--rmin")) {
      build();
      rmin = nonNegative(line.name(), line.value(), "r_min");
    } else if (line.is("--rmax")) {
      build();
      rmax = nonNegative(line.name(), line.value(), "r_max (0: 4·Δx)");
    } else if (line.is("--rays")) {
      build();
      options.settings.visibilityRays =
          static_cast<std::uint32_t>(parseInteger(line.name(), line.value(), 1, 1 << 20));
    } else if (line.is("--early-out")) {
      build();
      earlyOut = static_cast<std::uint32_t>(parseInteger(line.name(), line.value(), 0, 1 << 20));
    } else if (line.is("--vis-distance")) {
      build();
      const std::string_view text = line.value();
      const double v = parseNumber(line.name(), text);
      if (!(v > 0.0 && v <= 1.0))
        badValue(line.name(), text, "a fraction of the scene diagonal in (0, 1]");
      options.settings.visibilityDistance = static_cast<float>(v);
    } else if (line.is("--threads")) {
      build();
      options.settings.threads =
          static_cast<unsigned>(parseInteger(line.name(), line.value(), 0, 4096));
    } else if (line.is("--seed")) {
      build();
      options.settings.seed = static_cast<std::uint64_t>(
          parseInteger(line.name(), line.value(), 0, std::numeric_limits<long long>::max()));
    } else if (line.is("--ray-caster")) {
      build();
      options.settings.rayCaster =
          camctl::cli::parseChoice(line.name(), line.value(), {"grid", "bullet"}) == "grid"
              ? camctl::VisibilityRayCaster::Grid
              : camctl::VisibilityRayCaster::Bullet;
    } else if (line.is("--bounds")) {
      build();
      options.settings.bounds = parseBox(line.name(), line.value(), nullptr);
    } else if (line.is("--fine-box")) {
      build();
      std::optional<float> cellSize;
      const camctl::Aabb box = parseBox(line.name(), line.value(), &cellSize);
      fineBoxes.emplace_back(box, cellSize);
    } else if (line.is("--focus")) {
      render();
      options.focus = camctl::cli::parseVector(line.name(), line.value());
    } else if (line.is("--size")) {
      render();
      options.size = camctl::cli::parseSize(line.name(), line.value());
    } else if (line.is("--eye")) {
      render();
      options.eye = camctl::cli::parseVector(line.name(), line.value());
    } else if (line.is("--center")) {
      render();
      options.center = camctl::cli::parseVector(line.name(), line.value());
    } else if (line.is("--up")) {
      render();
      options.up = camctl::cli::parseVector(line.name(), line.value());
    } else if (line.is("--show")) {
      render();
      options.show = parseShow(line.name(), line.value());
    } else if (line.is("--opacity")) {
      render();
      const std::string_view text = line.value();
      options.opacity = static_cast<float>(parseNumber(line.name(), text, 0.0, 1.0));
    } else if (line.is("--wireframe")) {
      render();
      options.wireframe = line.flag();
    } else {
      line.unknown();
    }
  }

  if (positionals.empty()) fail("no command: use build, info or render (see --help)");
  const std::string command = positionals.front();
  positionals.erase(positionals.begin());
  auto expect = [&](std::size_t count, const char* what) {
    if (positionals.size() < count)
      fail(std::string(command).append(": missing ").append(what).append(" (see --help)"));
    if (positionals.size() > count)
      fail(std::string(command)
               .append(": unexpected argument '")
               .append(positionals[count])
               .append("' (see --help)"));
  };
  auto notFor = [&](const std::string& option) {
    if (!option.empty())
      fail(std::string("option '")
               .append(option)
               .append("' is not an option of '")
               .append(command)
               .append("' (see --help)"));
  };
  if (command == "build") {
    options.command = Command::Build;
    expect(1, "SCENE");
    notFor(renderOption);
    options.scene = positionals[0];
    if (options.output.empty()) fail("build: missing -o FILE (the roadmap file to write)");
  } else if (command == "info") {
    options.command = Command::Info;
    expect(1, "FILE");
    notFor(buildOption);
    notFor(renderOption);
    if (!options.output.empty()) fail("info: takes no -o (it prints to stdout)");
    options.roadmapFile = positionals[0];
  } else if (command == "render") {
    options.command = Command::Render;
    expect(2, "FILE and SCENE");
    notFor(buildOption);
    options.roadmapFile = positionals[0];
    options.scene = positionals[1];
    if (!options.focus) fail("render: missing --focus x,y,z (the point whose visibility is shown)");
    if (options.output.empty()) fail("render: missing -o OUT.png");
    // One image (camctl-view's FrameWriter also knows patterns and videos).
    std::string extension = std::filesystem::path(options.output).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (options.output.find('%') != std::string::npos || extension == ".mp4" || extension == ".avi")
      fail(std::string("cannot write output '")
               .append(options.output)
               .append("': the output must be one image (.png, .jpg, ...)"));
  } else {
    fail(std::string("unknown command '").append(command).append("': use build, info or render"));
  }

  // Build settings, checked together: r_min ≤ r_max (the default r_max is 4·Δx).
  camctl::RoadmapSettings& s = options.settings;
  if (dx) s.cellSize = *dx;
  s.minRadius = rmin;
  s.maxRadius = rmax;
  if (earlyOut) {
    if (*earlyOut > s.visibilityRays)
      fail(std::string("option '--early-out': ")
               .append(std::to_string(*earlyOut))
               .append(" exceeds the rays per pair (--rays ")
               .append(std::to_string(s.visibilityRays))
               .append(")"));
    s.earlyOutRays = *earlyOut;
  } else {
    s.earlyOutRays = std::min(s.earlyOutRays, s.visibilityRays);
  }
  if (s.minRadius > s.effectiveMaxRadius())
    fail(std::string("option '--rmin': r_min ")
             .append(number(s.minRadius))
             .append(" exceeds r_max ")
             .append(number(s.effectiveMaxRadius()))
             .append(rmax > 0.0f ? " (--rmax)" : " (the default 4·Δx; set --rmax)"));
  for (const auto& [box, cellSize] : fineBoxes)
    s.fineRegions.push_back({box, cellSize.value_or(0.5f * s.cellSize)});
  s.validate();
  return options;
}

}  // namespace camctl::roadmap
