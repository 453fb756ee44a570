#include "camctl/planning/SeedFill.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "camctl/Error.h"
#include "camctl/planning/Roadmap.h"

namespace camctl {
namespace {

std::string point(const Eigen::Vector3f& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p.x(), p.y(), p.z());
  return text;
}

// The sphere whose surface is nearest to p, if within `reach` (a linear scan: seeds are few)
// and, with a scene, if the segment from p to that sphere's nearest point is clear: a seed
// beside a wall or on a floor must not start the fill on the wall's far side (issue #18: on
// coarse grids a spawn point often lies in no sphere, and the nearest one may be in the void
// under the floor).
std::optional<std::uint32_t> nearestSphere(std::span<const Sphere> spheres,
                                           const Eigen::Vector3f& p, float reach,
                                           const CollisionScene* scene) {
  std::vector<std::pair<float, std::uint32_t>> near;  // (gap, sphere) within reach
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    const float gap = (p - spheres[i].center).norm() - spheres[i].radius;
    if (gap <= reach) near.emplace_back(gap, i);
  }
  std::sort(near.begin(), near.end());
  for (const auto& [gap, i] : near) {
    const Sphere& s = spheres[i];
    const Eigen::Vector3f toward = p - s.center;
    const float d = toward.norm();
    const Eigen::Vector3f surface =
        d > 0.0f ? Eigen::Vector3f(s.center + toward * (s.radius / d)) : s.center;
    if (!scene || !scene->anyHit(p, surface)) return i;
  }
  return std::nullopt;
}

}  // namespace

SeedFill::Result SeedFill::apply(std::vector<Sphere> spheres,
                                 std::span<const Eigen::Vector3f> seeds, float reach,
                                 const CollisionScene* scene) {
  Result result;
  if (seeds.empty()) {
    result.kept = std::move(spheres);
    return result;
  }
  // The portal graph of all spheres (no visibility): the connectivity the planner uses.
  const Roadmap graph(std::move(spheres));
  const std::span<const Sphere> all = graph.spheres();
  std::vector<char> reached(all.size(), 0);
  std::vector<std::uint32_t> open;
  auto visit = [&](std::uint32_t s) {
    if (!reached[s]) reached[s] = 1, open.push_back(s);
  };
  for (std::uint32_t k = 0; k < seeds.size(); ++k) {
    std::vector<std::uint32_t> starts = graph.containingSpheres(seeds[k]);
    if (starts.empty())
      if (const auto nearest = nearestSphere(all, seeds[k], reach, scene))
        starts.push_back(*nearest);
    if (starts.empty()) result.unreachedSeeds.push_back(k);
    for (const std::uint32_t s : starts) visit(s);
  }
  if (result.unreachedSeeds.size() == seeds.size()) {
    std::string names;
    for (const std::uint32_t k : result.unreachedSeeds)
      names += (names.empty() ? "" : ", ") + point(seeds[k]);
    char reachText[32];
    std::snprintf(reachText, sizeof reachText, "%g", reach);
    throw Error(std::string("roadmap: no seed point reaches the free space (a seed must lie "
                            "in a sphere or within ") +
                reachText + " of one, in clear view; in solid or outside the region?): " + names);
  }
  while (!open.empty()) {
    const std::uint32_t s = open.back();
    open.pop_back();
    for (const std::uint32_t node : graph.portalsOf(s)) {
      const Portal& p = graph.portals()[node];
      visit(p.spheres[0] == s ? p.spheres[1] : p.spheres[0]);
    }
  }
  // Sphere volume (4/3·π·r³ each, overlaps counted in each sphere): cheap and
  // independent of the placement order.
  double total = 0.0, dropped = 0.0;
  for (std::uint32_t i = 0; i < all.size(); ++i) {
    const double r = all[i].radius;
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    total += volume;
    if (reached[i])
      result.kept.push_back(all[i]);
    else
      dropped += volume, ++result.dropped;
  }
  result.droppedVolumeShare = total > 0.0 ? dropped / total : 0.0;
  return result;
}

}  // namespace camctl
