#pragma once
// Builds the visibility-aware roadmap of a scene (thesis ch. 3 §2.1, Fig. 2):
//  1. embed the region in a grid of spacing Δx and mark the cells that intersect scene
//     geometry occupied (exact triangle–box test);
//  2. at each free cell a candidate sphere of maximal radius (the distance to the nearest
//     geometry), clamped to [r_min, r_max]; smaller ones are discarded;
//  3. a seed sphere chosen at random (from the seed), then repeatedly the candidate that
//     overlaps the selected spheres most (the largest portal) is selected, and the
//     candidates whose cell centre lies in it are deleted, until none remain (a new random
//     seed starts each part of the free space the selected spheres do not reach);
//     fine regions first, each with its own Δx, then the coarse grid;
//  3b. with settings.seeds, the flood fill (camctl::SeedFill): only the spheres connected
//     through portals to a seed's sphere are kept, renumbered in their selection order;
//  4. the visibility table (per-pair or clustered, settings.storageFor(spheres)) over all
//     pairs within the visibility distance, against the
//     occluder scene (the collision scene unless a separate one is given: a game level's
//     invisible clip brushes block the camera, not the view; glass the other way round).
// Invariants: every free cell centre (clearance ≥ r_min) lies in some sphere; no sphere
// touches the geometry; the result depends on the settings and the scene only (not on
// the thread count).
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/OccupancyGrid.h"
#include "camctl/planning/Roadmap.h"
#include "camctl/planning/RoadmapSettings.h"

namespace camctl {

class RoadmapBuilder {
 public:
  // progress(stage, fraction in [0, 1]), called on the thread that calls build().
  using Progress = std::function<void(std::string_view stage, float fraction)>;

  // Validates the settings against the scene; throws camctl::Error for bad settings or a
  // scene without triangles. `scene` (steps 1–3) and `occluders` (step 4; null: `scene`)
  // must outlive the builder; the region is `scene`'s box (or the settings' bounds).
  RoadmapBuilder(const CollisionScene& scene, RoadmapSettings settings,
                 const CollisionScene* occluders = nullptr);

  void setProgress(Progress progress) { _progress = std::move(progress); }

  // The whole roadmap: spheres, portals, graph and visibility.
  Roadmap build() const;

  // Steps 1–3 only (spheres in selection order, no seed fill); fills the grid fields of
  // *info.
  std::vector<Sphere> placeSpheres(RoadmapBuildInfo* info = nullptr) const;
  // Step 3b: the spheres connected to the settings' seeds (all of them without seeds);
  // fills the seed fields of *info. Throws camctl::Error when no seed reaches a sphere.
  std::vector<Sphere> keepSeeded(std::vector<Sphere> spheres,
                                 RoadmapBuildInfo* info = nullptr) const;
  // Step 4 for the given spheres; fills the visibility fields of *info.
  RoadmapVisibility computeVisibility(std::span<const Sphere> spheres,
                                      RoadmapBuildInfo* info = nullptr) const;

  const RoadmapSettings& settings() const { return _settings; }
  const CollisionScene& occluders() const { return *_occluders; }
  // The embedded region: the settings' bounds or the scene's bounding box.
  const Aabb& region() const { return _region; }
  // The coarse occupancy grid of the region.
  OccupancyGrid occupancy() const;
  // The grid the visibility rays walk (of the occluders): the coarse grid, with triangle lists for
  // the Grid ray caster, refined (up to Δx/4) where the scene has many triangles per cell.
  OccupancyGrid visibilityGrid() const;
  // The margin by which sphere radii stay below the clearance (rounding safety).
  float radiusMargin(float cellSize) const;

 private:
  const CollisionScene& _scene;
  const CollisionScene* _occluders;  // never null
  RoadmapSettings _settings;
  Aabb _region;
  Progress _progress;
};

}  // namespace camctl
