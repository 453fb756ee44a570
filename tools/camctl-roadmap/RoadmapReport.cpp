#include "RoadmapReport.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>

namespace camctl::roadmap {

namespace {

std::string format(const char* pattern, double v) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

std::string vector3(const Eigen::Vector3f& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%g,%g,%g", v.x(), v.y(), v.z());
  return text;
}

// Labels padded to one column by characters, not bytes ("Δx" is 3 bytes of UTF-8).
void row(std::ostream& out, const std::string& label, const std::string& value) {
  constexpr std::size_t kColumn = 28;
  std::size_t characters = 0;
  for (const char c : label) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  out << "  " << label << std::string(kColumn + 1 - std::min(characters, kColumn), ' ') << value
      << '\n';
}

}  // namespace

void RoadmapReport::printTable1(std::ostream& out, const camctl::Roadmap& roadmap) {
  const camctl::RoadmapBuildInfo& info = roadmap.info();
  const Eigen::Vector3i& grid = info.gridResolution;
  row(out, "Polygons", std::to_string(info.sceneTriangles));
  row(out, "Grid resolution",
      std::to_string(grid.x()) + "x" + std::to_string(grid.y()) + "x" + std::to_string(grid.z()) +
          " (Δx " + format("%g", info.settings.cellSize) + ")");
  row(out, "Spheres", std::to_string(roadmap.sphereCount()));
  row(out, "Roadmap nodes", std::to_string(roadmap.nodeCount()));
  row(out, "Roadmap edges", std::to_string(roadmap.edgeCount()));
  row(out, "Visibility distance",
      format("%.0f%%", 100.0 * info.settings.visibilityDistance) + " (" +
          format("%.2f", info.visibilityDistance) + ")");
  row(out, "Precomputation [s]",
      format("%.2f", info.sphereSeconds + info.visibilitySeconds) + " (spheres " +
          format("%.2f", info.sphereSeconds) + ", visibility " +
          format("%.2f", info.visibilitySeconds) + ")");
  row(out, "Memory [MB]",
      format("%.2f", static_cast<double>(roadmap.memoryBytes()) / (1024.0 * 1024.0)));
  if (!info.settings.seeds.empty()) printSeedFill(out, info);
}

// Issue #18: what the flood fill from the seed points dropped.
void RoadmapReport::printSeedFill(std::ostream& out, const camctl::RoadmapBuildInfo& info) {
  row(out, "Dropped by seed points",
      std::to_string(info.droppedSpheres) + " spheres (" +
          format("%.1f%%", 100.0 * info.droppedVolumeShare) + " of the sphere volume)");
  std::string unreached;
  for (const std::uint32_t k : info.unreachedSeeds)
    unreached += (unreached.empty() ? "" : "; ") + vector3(info.settings.seeds[k]);
  if (!unreached.empty()) row(out, "Unreached seed points", unreached);
}

void RoadmapReport::printSettings(std::ostream& out, const camctl::Roadmap& roadmap) {
  const camctl::RoadmapBuildInfo& info = roadmap.info();
  const camctl::RoadmapSettings& s = info.settings;
  row(out, "Δx", format("%g", s.cellSize));
  row(out, "r_min / r_max",
      format("%g", s.minRadius) + " / " + format("%g", s.effectiveMaxRadius()) +
          (s.maxRadius > 0.0f ? "" : " (4·Δx)"));
  row(out, "Rays per pair",
      std::to_string(s.visibilityRays) + " (early-out after " + std::to_string(s.earlyOutRays) +
          ")");
  row(out, "Ray caster", s.rayCaster == camctl::VisibilityRayCaster::Grid ? "grid" : "bullet");
  row(out, "Seed", std::to_string(s.seed));
  std::string seeds;
  for (const Eigen::Vector3f& p : s.seeds) seeds += (seeds.empty() ? "" : "; ") + vector3(p);
  row(out, "Seed points", seeds.empty() ? std::string("none (all free space kept)") : seeds);
  char occluders[48];
  std::snprintf(occluders, sizeof occluders, "separate scene %016" PRIx64,
                info.occluderFingerprint);
  row(out, "Visibility occluders",
      info.occluderFingerprint ? std::string(occluders) : std::string("the collision scene"));
  row(out, "Region",
      s.bounds ? vector3(s.bounds->min) + " .. " + vector3(s.bounds->max)
               : std::string("scene bounding box"));
  for (const camctl::FineRegion& fine : s.fineRegions)
    row(out, "Fine box",
        vector3(fine.box.min) + " .. " + vector3(fine.box.max) + " (Δx " +
            format("%g", fine.cellSize) + ")");
  char fingerprint[32];
  std::snprintf(fingerprint, sizeof fingerprint, "%016" PRIx64, info.sceneFingerprint);
  row(out, "Scene fingerprint", fingerprint);
  row(out, "Occupied cells", std::to_string(info.occupiedCells));
  const camctl::RoadmapVisibility& visibility = roadmap.visibility();
  std::string storage;
  if (const camctl::VisibilityTable* table = visibility.perPair())
    storage = std::string("per-pair, ") +
              (table->layout() == camctl::VisibilityTable::Layout::Dense ? "dense" : "sparse");
  else
    storage = "clustered, " + std::to_string(visibility.clustered()->clusterCount()) +
              " clusters of " + format("%g", visibility.clustered()->clusterSize()) + " (" +
              format("%g", s.clusterCells) + "·Δx)";
  row(out, "Visibility table",
      storage + ", " +
          format("%.2f MB", static_cast<double>(visibility.memoryBytes()) / (1024.0 * 1024.0)));
  row(out, "Visibility pairs",
      std::to_string(info.visibilityPairs) + " (" + std::to_string(visibility.nonZeroPairs()) +
          (visibility.clustered() ? " near pairs non-zero)" : " non-zero)"));
  row(out, "Rays", std::to_string(info.rays));
  row(out, "Rays decided without Bullet",
      info.rays ? format("%.1f%%", 100.0 * static_cast<double>(info.raysWithoutBullet) /
                                       static_cast<double>(info.rays))
                : std::string("-"));
  row(out, "Pairs decided by early-out",
      info.visibilityPairs ? format("%.1f%%", 100.0 * static_cast<double>(info.earlyOutPairs) /
                                                  static_cast<double>(info.visibilityPairs))
                           : std::string("-"));
}

}  // namespace camctl::roadmap
