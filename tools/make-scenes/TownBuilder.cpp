// Town: a ~100 m square grid of blocks with flat-roofed buildings of varied heights,
// streets between the blocks, a narrow alley through every block and a square with a
// well in the middle. The alleys are deliberately narrow (2.5 m) and the buildings tall
// (6-30 m), so a camera crossing a block must choose between the roofs and an alley.
#include <array>
#include <cmath>

#include "Mesh.h"
#include "Scenes.h"
#include "camctl/DeterministicRandom.h"
#include "common/SceneLayout.h"

namespace camctl::scenes {
namespace {

constexpr float kRoofSlab = 0.3f;  // dark roof cap on top of each facade box

struct TownMeshes {
  Mesh streets{"streets", {0.32f, 0.32f, 0.34f, 1.0f}};
  Mesh pavement{"pavement", {0.62f, 0.6f, 0.56f, 1.0f}};
  Mesh square{"square", {0.72f, 0.64f, 0.5f, 1.0f}};
  Mesh roofs{"roofs", {0.36f, 0.25f, 0.22f, 1.0f}};
  Mesh well{"well", {0.55f, 0.55f, 0.58f, 1.0f}};
  std::array<Mesh, 4> facades{
      Mesh{"facades-ochre", {0.85f, 0.7f, 0.45f, 1.0f}},
      Mesh{"facades-brick", {0.7f, 0.38f, 0.3f, 1.0f}},
      Mesh{"facades-white", {0.88f, 0.86f, 0.8f, 1.0f}},
      Mesh{"facades-grey", {0.58f, 0.62f, 0.66f, 1.0f}},
  };
};

// Heights on a 0.5 m raster; one building in seven is a tower well above its neighbours.
float buildingHeight(DeterministicRandom& random) {
  const float h = random.chance(0.15f) ? random.uniformFloat(22.0f, kTownTowerMax)
                                       : random.uniformFloat(6.0f, 16.0f);
  return std::round(h * 2.0f) * 0.5f;
}

// One building: facade box from the pavement up, roof slab on top, sometimes a small
// roof structure (stair house, water tank) that later planners must fly around.
void addBuilding(TownMeshes& meshes, DeterministicRandom& random, float x0, float y0, float x1,
                 float y1) {
  const float top = buildingHeight(random);
  Mesh& facade = meshes.facades[random.below(static_cast<int>(meshes.facades.size()))];
  addBox(facade, {x0, y0, kTownPavement}, {x1, y1, top});
  addBox(meshes.roofs, {x0, y0, top}, {x1, y1, top + kRoofSlab});
  if (random.chance(0.3f)) {
    const float cx = 0.5f * (x0 + x1), cy = 0.5f * (y0 + y1);
    addBox(meshes.roofs, {cx - 1.0f, cy - 1.0f, top + kRoofSlab},
           {cx + 1.0f, cy + 1.0f, top + kRoofSlab + 1.0f + random.uniformFloat(0.0f, 1.0f)});
  }
}

// A row of 2 or 3 buildings sharing party walls, filling [a0, a1] along the row and
// [b0, b1] across it; `alongX` says which world axis the row runs along. No gaps, so
// the alley beside the row is a closed corridor.
void addRow(TownMeshes& meshes, DeterministicRandom& random, bool alongX, float a0, float a1,
            float b0, float b1) {
  const int count = 2 + random.below(2);
  const float share = (a1 - a0) / static_cast<float>(count);
  float from = a0;
  for (int k = 1; k <= count; ++k) {
    // Party walls near the equal split, moved up to 1 m either way on a 0.5 m raster.
    const float to =
        k == count ? a1
                   : std::round((a0 + share * k + random.uniformFloat(-1.0f, 1.0f)) * 2.0f) * 0.5f;
    if (alongX)
      addBuilding(meshes, random, from, b0, to, b1);
    else
      addBuilding(meshes, random, b0, from, b1, to);
    from = to;
  }
}

}  // namespace

osg::ref_ptr<osg::Group> buildTown() {
  DeterministicRandom random(kTownSeed);
  TownMeshes meshes;
  // The streets are simply the top of one slab under the whole town.
  addBox(meshes.streets, {-kTownGround, -kTownGround, -0.5f}, {kTownGround, kTownGround, 0.0f});

  for (int j = 0; j < kTownBlocks; ++j)
    for (int i = 0; i < kTownBlocks; ++i) {
      const float x0 = townBlockMin(i), x1 = x0 + kTownBlock;
      const float y0 = townBlockMin(j), y1 = y0 + kTownBlock;
      if (townIsSquare(i, j)) {
        addBox(meshes.square, {x0, y0, 0.0f}, {x1, y1, kTownPavement});
        addRing(meshes.well, {0.5f * (x0 + x1), 0.5f * (y0 + y1), kTownPavement}, kWellInnerRadius,
                kWellOuterRadius, kWellHeight, 24);
        continue;
      }
      addBox(meshes.pavement, {x0, y0, 0.0f}, {x1, y1, kTownPavement});
      // Two rows of buildings either side of the alley through the block centre.
      const bool alongX = townAlleyAlongX(i, j);
      const float c0 = alongX ? y0 : x0, c1 = alongX ? y1 : x1;  // across the alley
      const float a0 = alongX ? x0 : y0, a1 = alongX ? x1 : y1;  // along the alley
      const float mid = 0.5f * (c0 + c1), half = 0.5f * kTownAlley;
      addRow(meshes, random, alongX, a0, a1, c0, mid - half);
      addRow(meshes, random, alongX, a0, a1, mid + half, c1);
    }

  osg::ref_ptr<osg::Group> town = sceneRoot("town");
  for (const Mesh* mesh :
       {&meshes.streets, &meshes.pavement, &meshes.square, &meshes.well, &meshes.roofs})
    mesh->addTo(*town);
  for (const Mesh& facade : meshes.facades) facade.addTo(*town);
  return town;
}

}  // namespace camctl::scenes
