#include "RoadmapOptions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string_view>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapBudget.h"
#include "common/CliApp.h"
#include "common/MemoryBudget.h"
#include "common/ValueParsers.h"
#include "common/ViewArguments.h"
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

// The command line as given: texts, converted and checked after parsing.
struct Definition {
  camctl::cli::CliApp app{"camctl-roadmap",
                          "Precomputes the visibility-aware roadmap of a scene (thesis ch. 3 "
                          "§2.1), prints a roadmap file's Table 1 figures, renders it."};
  CLI::App *build, *info, *render;
  std::string scene, roadmapFile, secondScene, output, infoOutput;
  std::string dx, spheres, rmin, rmax, rays, earlyOut, visDistance, threads, seed, rayCaster,
      bounds, visibility, cluster, clusteredFrom;
  std::vector<std::string> fineBoxes, seedPoints;
  std::string focus, size, eye, center, up, show, opacity;
  bool wireframe = false;

  Definition();
  void defineBuild();
  void defineRender();
};

Definition::Definition() {
  app.footer(
      "SCENE: anything camctl-view loads (.osgt, .osgb, .obj, .bsp, ...). Errors: one line on "
      "stderr, exit status 2, no output file left behind. camctl-roadmap COMMAND --help lists "
      "the same.");
  build = app.add_subcommand("build",
                             "precompute the roadmap of SCENE and print its Table 1 figures; a "
                             "progress bar goes to stderr when it is a terminal, else a line "
                             "every 5 s");
  info = app.add_subcommand("info", "print a roadmap file's Table 1 figures and build settings");
  render = app.add_subcommand("render",
                              "draw the roadmap over SCENE (the scene it was built for), colored "
                              "by the visibility from the focus point's sphere: red hidden, "
                              "green visible; default view: the scene's home position");
  for (CLI::App* command : {build, info, render}) {
    camctl::cli::CliApp::applyConventions(*command);
    command->fallthrough();  // -h/--help
  }
  build->add_option("SCENE", scene, "the scene");
  info->add_option("FILE", roadmapFile, "the roadmap file (.camroadmap)");
  info->add_option("-o,--out", infoOutput)->group("");  // only to say it takes none
  render->add_option("FILE", roadmapFile, "the roadmap file (.camroadmap)");
  render->add_option("SCENE", secondScene, "the scene it was built for");
  defineBuild();
  defineRender();
}

void Definition::defineBuild() {
  camctl::cli::CliApp::addText(*build, "-o,--out", output, "the roadmap file to write")
      ->type_name("FILE.camroadmap");
  build->add_option("--dx", dx, "grid spacing Δx (default: chosen for --spheres)")->type_name("X");
  build
      ->add_option("--spheres", spheres,
                   "without --dx: Δx for about N spheres, from the scene's free volume and up "
                   "to 10 sphere placements (default 3000; not with --dx)")
      ->type_name("N");
  build
      ->add_option("--seed-point", seedPoints,
                   "keep only the free space connected to this point (e.g. a spawn point); "
                   "repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("x,y,z");
  build->add_option("--rmin", rmin, "smallest sphere radius (default 0)")->type_name("R");
  build->add_option("--rmax", rmax, "largest sphere radius (default 4·Δx)")->type_name("R");
  build->add_option("--rays", rays, "Monte Carlo rays per sphere pair (default 32)")
      ->type_name("N");
  build->add_option("--early-out", earlyOut, "stop after K agreeing rays (default 8, 0: off)")
      ->type_name("K");
  build
      ->add_option("--vis-distance", visDistance,
                   "pairs within this fraction of the region's diagonal (default 1)")
      ->type_name("F");
  build->add_option("--threads", threads, "worker threads (default 0: all cores)")->type_name("T");
  camctl::cli::MemoryBudget::addOption(*build);
  build->add_option("--seed", seed, "random seed")->type_name("S");
  build->add_option("--ray-caster", rayCaster, "visibility ray caster (default grid)")
      ->type_name("grid|bullet");
  build
      ->add_option("--visibility", visibility,
                   "visibility table: per-pair (each pair its own estimate), clustered (near "
                   "pairs their own, far pairs their clusters'; for large roadmaps) or auto "
                   "(clustered from --clustered-from spheres on; default)")
      ->type_name("per-pair|clustered|auto");
  build->add_option("--cluster", cluster, "clustered table: cluster side in Δx (default 6)")
      ->type_name("K");
  build
      ->add_option("--clustered-from", clusteredFrom,
                   "auto: the clustered table from N spheres on (default 8000)")
      ->type_name("N");
  build->add_option("--bounds", bounds, "instead of the scene's bounding box")
      ->type_name("x0,y0,z0,x1,y1,z1");
  build->add_option("--fine-box", fineBoxes, "a region with its own Δx (default dx/2); repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("x0,y0,z0,x1,y1,z1[,dx]");
}

void Definition::defineRender() {
  render->add_option("--focus", focus, "the point whose visibility is shown (needed)")
      ->type_name("x,y,z");
  camctl::cli::CliApp::addText(*render, "-o,--out", output, "the image to write")
      ->type_name("OUT.png");
  render->add_option("--size", size, "image size (default 1280x720)")->type_name("WxH");
  camctl::cli::MemoryBudget::addOption(*render);
  render->add_option("--eye", eye, "camera eye (default: the home position)")->type_name("x,y,z");
  render->add_option("--center", center, "camera center")->type_name("x,y,z");
  render->add_option("--up", up, "camera up")->type_name("x,y,z");
  render->add_option("--show", show, "what to draw (default spheres,portals)")
      ->type_name("spheres,portals,edges|all|none");
  render->add_option("--opacity", opacity, "opacity of the translucent spheres (default 0.3)")
      ->type_name("A");
  render->add_flag("--wireframe", wireframe, "draw the scene as wireframe");
}

// An option left over in `command` that belongs to another command, or "-o" for info.
void rejectMisplaced(const Definition& d, const CLI::App& command) {
  // With fallthrough (for -h/--help) CLI11 leaves them with the top level.
  for (const std::string& argument : d.app.remaining(true)) {
    const std::string name = argument.substr(0, argument.find('='));
    if (name.size() < 2 || name[0] != '-') continue;
    for (const CLI::App* other : {d.build, d.render})
      if (other != &command && other->get_option_no_throw(name))
        fail(std::string("option '")
                 .append(name)
                 .append("' is not an option of '")
                 .append(command.get_name())
                 .append("' (see --help)"));
  }
}

}  // namespace

std::string RoadmapOptions::usage() {
  return Definition().app.help();
}

RoadmapOptions RoadmapOptions::parse(int argc, const char* const* argv) {
  RoadmapOptions options;
  Definition d;
  d.app.parseOnly(argc, argv);
  options.help = d.app.helpRequested();
  if (options.help) return options;
  const std::vector<CLI::App*> commands = d.app.get_subcommands();
  if (commands.empty()) {
    for (const std::string& argument : d.app.remaining())
      if (!argument.starts_with("-"))
        fail(std::string("unknown command '")
                 .append(argument)
                 .append("': use build, info or render"));
    d.app.rejectExtras();
    fail("no command: use build, info or render (see --help)");
  }
  const CLI::App& line = *commands.front();
  const std::string command = line.get_name();
  rejectMisplaced(d, line);
  if (command == "info" && d.info->count("-o")) fail("info: takes no -o (it prints to stdout)");
  // Positionals: counted, so that a missing one is named; a surplus one is left over.
  std::size_t given = 0;
  for (const char* name : {"SCENE", "FILE"})
    if (const CLI::Option* positional = line.get_option_no_throw(name))
      given += positional->count();
  auto expect = [&](std::size_t count, const char* what) {
    if (given < count)
      fail(std::string(command).append(": missing ").append(what).append(" (see --help)"));
    for (const std::string& argument : d.app.remaining(true))
      if (argument != "--" && !argument.starts_with("-"))
        fail(std::string(command)
                 .append(": unexpected argument '")
                 .append(argument)
                 .append("' (see --help)"));
  };
  options.output = d.output;
  std::optional<float> dx;
  float rmin = 0.0f, rmax = 0.0f;
  std::optional<std::uint32_t> earlyOut;
  std::vector<std::pair<camctl::Aabb, std::optional<float>>> fineBoxes;
  if (command == "build") {
    const CLI::App& b = *d.build;
    if (b.count("--dx")) dx = positive("--dx", d.dx, "Δx");
    if (b.count("--spheres")) {
      if (dx)
        fail(
            "options '--dx' and '--spheres' exclude each other (--dx sets Δx, --spheres picks it)");
      options.sphereBudget =
          static_cast<std::size_t>(parseInteger("--spheres", d.spheres, 1, 100'000'000));
    } else if (!dx) {
      options.sphereBudget = camctl::RoadmapBudget::kDefaultSpheres;
    }
    for (const std::string& text : d.seedPoints) {
      const osg::Vec3d p = camctl::cli::parseVector("--seed-point", text);
      options.settings.seeds.emplace_back(float(p.x()), float(p.y()), float(p.z()));
    }
    if (b.count("--rmin")) rmin = nonNegative("--rmin", d.rmin, "r_min");
    if (b.count("--rmax")) rmax = nonNegative("--rmax", d.rmax, "r_max (0: 4·Δx)");
    if (b.count("--rays"))
      options.settings.visibilityRays =
          static_cast<std::uint32_t>(parseInteger("--rays", d.rays, 1, 1 << 20));
    if (b.count("--early-out"))
      earlyOut = static_cast<std::uint32_t>(parseInteger("--early-out", d.earlyOut, 0, 1 << 20));
    if (b.count("--vis-distance")) {
      const double v = parseNumber("--vis-distance", d.visDistance);
      if (!(v > 0.0 && v <= 1.0))
        badValue("--vis-distance", d.visDistance, "a fraction of the scene diagonal in (0, 1]");
      options.settings.visibilityDistance = static_cast<float>(v);
    }
    if (b.count("--threads"))
      options.settings.threads =
          static_cast<unsigned>(parseInteger("--threads", d.threads, 0, 4096));
    if (b.count("--seed"))
      options.settings.seed = static_cast<std::uint64_t>(
          parseInteger("--seed", d.seed, 0, std::numeric_limits<long long>::max()));
    if (b.count("--ray-caster"))
      options.settings.rayCaster =
          camctl::cli::parseChoice("--ray-caster", d.rayCaster, {"grid", "bullet"}) == "grid"
              ? camctl::VisibilityRayCaster::Grid
              : camctl::VisibilityRayCaster::Bullet;
    if (b.count("--visibility")) {
      const std::string_view kind =
          camctl::cli::parseChoice("--visibility", d.visibility, {"per-pair", "clustered", "auto"});
      options.settings.visibilityStorage = kind == "per-pair" ? camctl::VisibilityStorage::PerPair
                                           : kind == "clustered"
                                               ? camctl::VisibilityStorage::Clustered
                                               : camctl::VisibilityStorage::Auto;
    }
    if (b.count("--cluster"))
      options.settings.clusterCells = positive("--cluster", d.cluster, "cluster side in Δx");
    if (b.count("--clustered-from"))
      options.settings.clusteredFrom = static_cast<std::uint32_t>(
          parseInteger("--clustered-from", d.clusteredFrom, 0, 4'000'000'000LL));
    if (b.count("--bounds")) options.settings.bounds = parseBox("--bounds", d.bounds, nullptr);
    for (const std::string& text : d.fineBoxes) {
      std::optional<float> cellSize;
      const camctl::Aabb box = parseBox("--fine-box", text, &cellSize);
      fineBoxes.emplace_back(box, cellSize);
    }
  } else if (command == "render") {
    const CLI::App& r = *d.render;
    if (r.count("--focus")) options.focus = camctl::cli::parseVector("--focus", d.focus);
    if (r.count("--size")) options.size = camctl::cli::parseSize("--size", d.size);
    if (r.count("--eye")) options.eye = camctl::cli::parseVector("--eye", d.eye);
    if (r.count("--center")) options.center = camctl::cli::parseVector("--center", d.center);
    if (r.count("--up")) options.up = camctl::cli::parseVector("--up", d.up);
    if (r.count("--show")) options.show = parseShow("--show", d.show);
    if (r.count("--opacity"))
      options.opacity = static_cast<float>(parseNumber("--opacity", d.opacity, 0.0, 1.0));
    options.wireframe = d.wireframe;
  }
  if (command == "build") {
    options.command = Command::Build;
    expect(1, "SCENE");
    options.scene = d.scene;
    if (options.output.empty()) fail("build: missing -o FILE (the roadmap file to write)");
  } else if (command == "info") {
    options.command = Command::Info;
    expect(1, "FILE");
    options.roadmapFile = d.roadmapFile;
  } else if (command == "render") {
    options.command = Command::Render;
    expect(2, "FILE and SCENE");
    options.roadmapFile = d.roadmapFile;
    options.scene = d.secondScene;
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
  }

  d.app.rejectExtras();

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
  // With a sphere budget Δx (so the default r_max) is known only once the scene is loaded.
  if ((!options.sphereBudget || rmax > 0.0f) && s.minRadius > s.effectiveMaxRadius())
    fail(std::string("option '--rmin': r_min ")
             .append(number(s.minRadius))
             .append(" exceeds r_max ")
             .append(number(s.effectiveMaxRadius()))
             .append(rmax > 0.0f ? " (--rmax)" : " (the default 4·Δx; set --rmax)"));
  for (const auto& [box, cellSize] : fineBoxes) {
    if (!cellSize) options.halfCellFineBoxes.push_back(s.fineRegions.size());
    s.fineRegions.push_back({box, cellSize.value_or(0.5f * s.cellSize)});
  }
  if (options.sphereBudget)
    options.budgetSettings().validate();
  else
    s.validate();
  return options;
}

camctl::RoadmapSettings RoadmapOptions::budgetSettings() const {
  camctl::RoadmapSettings s = settings;
  s.fineRegions.clear();
  for (std::size_t i = 0; i < settings.fineRegions.size(); ++i)
    if (std::find(halfCellFineBoxes.begin(), halfCellFineBoxes.end(), i) == halfCellFineBoxes.end())
      s.fineRegions.push_back(settings.fineRegions[i]);
  // A stand-in Δx that satisfies r_min ≤ r_max, for validation before the search.
  if (s.maxRadius == 0.0f) s.cellSize = std::max(s.cellSize, s.minRadius / 4.0f);
  return s;
}

camctl::RoadmapSettings RoadmapOptions::settingsAt(float cellSize) const {
  camctl::RoadmapSettings s = settings;
  s.cellSize = cellSize;
  for (const std::size_t i : halfCellFineBoxes) s.fineRegions[i].cellSize = 0.5f * cellSize;
  s.validate();
  return s;
}

}  // namespace camctl::roadmap
