// Arena: a walled game floor with raised platforms at several heights (each reached by a
// flight of steps), an arcade of round arches the camera can pass through, ledges along
// the enclosing wall, a ring of columns and some crates for cover.
#include <cmath>
#include <numbers>

#include "Mesh.h"
#include "Scenes.h"
#include "common/SceneLayout.h"

namespace camctl::scenes {
namespace {

constexpr float kStepRise = 0.25f, kStepTread = 0.4f, kStairWidth = 2.0f;
constexpr float kVaultThickness = 0.6f;  // stone ring above each arch opening

// Steps climbing to `top` and ending at the platform edge `edge`; they run along x
// (alongX) or y, coming from the `direction` (+1/-1) side, and span [w0, w0 + width]
// across. Each step is a solid block from the floor up, so the stair is closed.
void addStairs(Mesh& mesh, bool alongX, float edge, float direction, float w0, float top) {
  const int steps = static_cast<int>(std::lround(top / kStepRise));
  for (int k = 1; k < steps; ++k) {  // the last "step" is the platform itself
    const float near = edge + direction * static_cast<float>(steps - k - 1) * kStepTread;
    const float far = near + direction * kStepTread;
    const float a0 = std::min(near, far), a1 = std::max(near, far);
    const float h = static_cast<float>(k) * kStepRise;
    if (alongX)
      addBox(mesh, {a0, w0, 0.0f}, {a1, w0 + kStairWidth, h});
    else
      addBox(mesh, {w0, a0, 0.0f}, {w0 + kStairWidth, a1, h});
  }
}

// Half-annulus vault in the xz plane over an opening centred at x = cx whose round part
// starts at height `spring`, extruded across [y0, y1]: flat front and back faces, smooth
// inner (intrados) and outer (extrados) surfaces, flat bearing faces on the piers.
void addVault(Mesh& mesh, float cx, float spring, float inner, float outer, float y0, float y1,
              int segments) {
  auto at = [&](float radius, int k, float y) {
    const double angle = std::numbers::pi * k / segments;
    return osg::Vec3(cx + radius * static_cast<float>(std::cos(angle)), y,
                     spring + radius * static_cast<float>(std::sin(angle)));
  };
  auto radial = [&](int k) {
    const double angle = std::numbers::pi * k / segments;
    return osg::Vec3(static_cast<float>(std::cos(angle)), 0.0f,
                     static_cast<float>(std::sin(angle)));
  };
  // Front (y0, facing -y) and back (y1, facing +y): strips between the two arcs.
  for (const float y : {y0, y1}) {
    const osg::Vec3 normal(0.0f, y == y0 ? -1.0f : 1.0f, 0.0f);
    const unsigned first = static_cast<unsigned>(mesh.vertexCount());
    for (int k = 0; k <= segments; ++k) {
      mesh.addVertex(at(outer, k, y), normal);
      mesh.addVertex(at(inner, k, y), normal);
    }
    for (int k = 0; k < segments; ++k) {
      const unsigned o0 = first + 2 * k, i0 = o0 + 1, o1 = o0 + 2, i1 = o0 + 3;
      if (y == y0)
        mesh.addQuad(o0, o1, i1, i0);
      else
        mesh.addQuad(o0, i0, i1, o1);
    }
  }
  // Extrados (normal outward) and intrados (normal towards the opening).
  for (const bool outside : {true, false}) {
    const float radius = outside ? outer : inner;
    const unsigned first = static_cast<unsigned>(mesh.vertexCount());
    for (int k = 0; k <= segments; ++k) {
      const osg::Vec3 normal = outside ? radial(k) : -radial(k);
      mesh.addVertex(at(radius, k, y0), normal);
      mesh.addVertex(at(radius, k, y1), normal);
    }
    for (int k = 0; k < segments; ++k) {
      const unsigned f0 = first + 2 * k, b0 = f0 + 1, f1 = f0 + 2, b1 = f0 + 3;
      if (outside)
        mesh.addQuad(f0, b0, b1, f1);
      else
        mesh.addQuad(f0, f1, b1, b0);
    }
  }
  // Bearing faces (facing down) where the vault rests on its piers.
  for (const float side : {1.0f, -1.0f}) {
    const float xa = cx + side * inner, xb = cx + side * outer;
    const float x0 = std::min(xa, xb), x1 = std::max(xa, xb);
    const osg::Vec3 down(0.0f, 0.0f, -1.0f);
    const unsigned a = mesh.addVertex({x0, y0, spring}, down);
    const unsigned b = mesh.addVertex({x0, y1, spring}, down);
    const unsigned c = mesh.addVertex({x1, y1, spring}, down);
    const unsigned d = mesh.addVertex({x1, y0, spring}, down);
    mesh.addQuad(a, b, c, d);
  }
}

}  // namespace

osg::ref_ptr<osg::Group> buildArena() {
  const float half = kArenaHalf, in = kArenaWallInner, h = kArenaWallHeight;
  Mesh floor("floor", {0.76f, 0.68f, 0.52f, 1.0f});
  addBox(floor, {-half, -half, -0.5f}, {half, half, 0.0f});
  // Enclosing wall: four closed boxes; east and west fit between north and south.
  Mesh walls("walls", {0.5f, 0.48f, 0.46f, 1.0f});
  addBox(walls, {-half, -half, 0.0f}, {half, -in, h});
  addBox(walls, {-half, in, 0.0f}, {half, half, h});
  addBox(walls, {-half, -in, 0.0f}, {-in, in, h});
  addBox(walls, {in, -in, 0.0f}, {half, in, h});

  // Platforms and the steps up to them (from the side facing the arena centre).
  Mesh platforms("platforms", {0.66f, 0.64f, 0.6f, 1.0f});
  for (const Platform& p : kArenaPlatforms)
    addBox(platforms, {p.x0, p.y0, 0.0f}, {p.x1, p.y1, p.top});
  const Platform& ne = kArenaPlatforms[0];
  const Platform& sw = kArenaPlatforms[1];
  const Platform& tower = kArenaPlatforms[2];
  const Platform& east = kArenaPlatforms[3];
  addStairs(platforms, true, ne.x0, -1.0f, ne.y0 + 1.0f, ne.top);
  addStairs(platforms, true, sw.x1, 1.0f, sw.y0 + 1.0f, sw.top);
  addStairs(platforms, false, tower.y0, -1.0f, -0.5f * kStairWidth, tower.top);
  addStairs(platforms, true, east.x0, -1.0f, east.y0 + 1.0f, east.top);

  // Arcade: piers, a round vault over each opening, and a walkway beam on top.
  const float y0 = kArcadeY - 0.5f * kArcadeDepth, y1 = kArcadeY + 0.5f * kArcadeDepth;
  const float inner = 0.5f * kArchSpan, outer = inner + kVaultThickness;
  const float crown = kArchSpring + outer;
  Mesh arches("arches", {0.78f, 0.6f, 0.44f, 1.0f});
  for (int a = 0; a < kArcadeArches; ++a) {
    const float cx = arenaArchCenter(a);
    addVault(arches, cx, kArchSpring, inner, outer, y0, y1, 16);
    addBox(arches, {cx - inner - kArchPier, y0, 0.0f},
           {cx - inner, y0 + kArcadeDepth, kArchSpring});
    if (a + 1 == kArcadeArches)
      addBox(arches, {cx + inner, y0, 0.0f}, {cx + inner + kArchPier, y1, kArchSpring});
  }
  const float arcadeX = arenaArchCenter(kArcadeArches - 1) + inner + kArchPier;
  addBox(arches, {-arcadeX, y0, crown}, {arcadeX, y1, crown + 0.4f});

  // Ledges jutting from the wall at different heights.
  Mesh ledges("ledges", {0.45f, 0.32f, 0.2f, 1.0f});
  addBox(ledges, {-in, -10.0f, 3.2f}, {-in + 1.2f, 10.0f, 3.5f});
  addBox(ledges, {-20.0f, in - 1.2f, 4.5f}, {5.0f, in, 4.8f});
  addBox(ledges, {0.0f, -in, 2.5f}, {16.0f, -in + 1.2f, 2.8f});

  // A ring of six columns in the north-west quarter.
  Mesh columns("columns", {0.88f, 0.88f, 0.84f, 1.0f});
  for (int k = 0; k < 6; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 6.0;
    addCylinder(columns,
                {-14.0f + 5.0f * static_cast<float>(std::cos(angle)),
                 18.0f + 5.0f * static_cast<float>(std::sin(angle)), 0.0f},
                0.5f, 5.0f, 16);
  }
  // Crates: cover for the players (fixed positions, sizes 1-1.5 m).
  const float crateList[][4] = {
      {-8, -18, 1.0f, 0}, {-6.5f, -18.2f, 1.2f, 0}, {8, 0, 1.5f, 0},   {9.2f, 1.5f, 1.0f, 0},
      {-20, 2, 1.5f, 0},  {-20, 2, 1.0f, 1.5f},     {12, 22, 1.2f, 0}, {4, 20, 1.0f, 0}};
  Mesh crates("crates", {0.62f, 0.45f, 0.25f, 1.0f});
  for (const auto& c : crateList)
    addBox(crates, {c[0], c[1], c[3]}, {c[0] + c[2], c[1] + c[2], c[3] + c[2]});

  osg::ref_ptr<osg::Group> arena = sceneRoot("arena");
  for (const Mesh* mesh : {&floor, &walls, &platforms, &arches, &ledges, &columns, &crates})
    mesh->addTo(*arena);
  return arena;
}

}  // namespace camctl::scenes
