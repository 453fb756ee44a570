// The Δx for a sphere budget (camctl::RoadmapBudget, issue #18) on the analytic scenes: a
// build at the chosen Δx has the target number of spheres within the stated tolerance.
#include "camctl/planning/RoadmapBudget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBuilder.h"

using camctl::CollisionScene;
using camctl::RoadmapBudget;
using camctl::RoadmapBuilder;
using camctl::RoadmapSettings;

namespace {

// On these small axis-aligned scenes (a few hundred spheres) the count jumps by up to a
// quarter between neighbouring Δx (walls on cell boundaries or not), so the nearest measured
// Δx can be 15 % off (measured: −5 % to +15 %); media/scenes: docs/tools.md.
constexpr double kTolerance = 0.2;

std::size_t spheresAt(const CollisionScene& scene, RoadmapSettings settings, float dx) {
  settings.cellSize = dx;
  const RoadmapBuilder builder(scene, settings);
  return builder.keepSeeded(builder.placeSpheres()).size();
}

// The box of a hall with a few thick pillars: most of its box is free, the pillars' insides
// are closed free space too.
camctl::TriangleSoup pillaredHall() {
  camctl::TriangleSoup soup;
  camctl::addBox(soup, {0, 0, 0}, {30, 20, 6});
  for (float x = 5; x < 30; x += 10)
    for (float y = 5; y < 20; y += 10)
      camctl::addBox(soup, {x - 1.5f, y - 1.5f, 0}, {x + 1.5f, y + 1.5f, 6});
  return soup;
}

struct Case {
  std::string name;
  camctl::TriangleSoup soup;
  std::size_t target;
  std::vector<Eigen::Vector3f> seeds;
};

}  // namespace

TEST(RoadmapBudget, HitsTheTargetSphereCountWithinTheTolerance) {
  std::vector<Case> cases;
  cases.push_back({"furnished room", camctl::test::furnishedRoom(), 200, {}});
  cases.push_back({"divided hall", camctl::test::dividedHall(), 400, {}});
  cases.push_back({"corridor", camctl::test::corridor(), 150, {}});
  cases.push_back({"pillared hall", pillaredHall(), 600, {}});
  cases.push_back({"pillared hall, seeded", pillaredHall(), 600, {Eigen::Vector3f(1, 1, 1)}});
  for (Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CollisionScene scene(std::move(c.soup));
    RoadmapSettings settings;
    settings.seeds = c.seeds;
    settings.visibilityRays = 4;
    settings.earlyOutRays = 4;
    const RoadmapBudget::Choice choice = RoadmapBudget::choose(scene, settings, c.target);
    EXPECT_GT(choice.freeShare, 0.0);
    EXPECT_LE(choice.freeShare, 1.0);
    EXPECT_GE(choice.passes, 1);
    const std::size_t n = spheresAt(scene, settings, choice.cellSize);
    EXPECT_EQ(n, choice.placed);
    const double error = static_cast<double>(n) / static_cast<double>(c.target) - 1.0;
    std::printf("  %-22s target %5zu  got %5zu  (%+.1f%%, Δx %.3g, free share %.2f, %d passes)\n",
                c.name.c_str(), c.target, n, 100.0 * error, choice.cellSize, choice.freeShare,
                choice.passes);
    EXPECT_LE(std::abs(error), kTolerance) << n << " spheres for " << c.target;
  }
}

TEST(RoadmapBudget, FreeShareComesFromTheOccupancyNotTheBox) {
  // A solid-looking slab of stacked floors fills most cells: its free share is small, so
  // Δx is finer than the bounding box alone suggests.
  camctl::TriangleSoup soup;
  for (int k = 0; k <= 40; ++k) camctl::addQuad(soup, {10, 10, 0.25f * k}, {10, 0, 0}, {0, 10, 0});
  const CollisionScene scene(std::move(soup));
  const RoadmapBudget::Choice choice = RoadmapBudget::choose(scene, RoadmapSettings{}, 500, 0);
  EXPECT_LT(choice.freeShare, 0.6);
  EXPECT_EQ(choice.passes, 0);
  EXPECT_LT(choice.cellSize, RoadmapSettings::roughCellSize(scene.bounds(), 500) * std::cbrt(0.61));
}

TEST(RoadmapBudget, RejectsBadBudgetsAndRunsTheCheckOnEveryGrid) {
  const CollisionScene scene(camctl::test::furnishedRoom());
  EXPECT_THROW(RoadmapBudget::choose(scene, RoadmapSettings{}, 0), camctl::Error);
  EXPECT_THROW(RoadmapBudget::choose(scene, RoadmapSettings{}, 100, -1), camctl::Error);
  std::vector<float> checked;
  const RoadmapBudget::Choice choice =
      RoadmapBudget::choose(scene, RoadmapSettings{}, 100, 2,
                            [&](const RoadmapSettings& s) { checked.push_back(s.cellSize); });
  ASSERT_EQ(checked.size(), 1u + choice.passes);
  EXPECT_NE(std::find(checked.begin() + 1, checked.end(), choice.cellSize), checked.end());
  // A check that throws stops the search.
  EXPECT_THROW(RoadmapBudget::choose(scene, RoadmapSettings{}, 100, 2,
                                     [](const RoadmapSettings&) { throw camctl::Error("no"); }),
               camctl::Error);
}
