// House: a closed tea house on a lawn. Walls, floor slab, ceiling slab and gable roof
// enclose it; the only way in is the front door (glazed windows are closed solids too).
// Two interior walls with doorways split it into three rooms; in the main room a
// procedural teapot stands on a table - the focus object of the thesis' Tea house.
#include <cmath>
#include <numbers>
#include <vector>

#include "Mesh.h"
#include "Scenes.h"
#include "common/SceneLayout.h"

namespace camctl::scenes {
namespace {

// An opening in a wall: [from, to] along the wall, [bottom, top] above the floor.
struct Opening {
  float from, to, bottom, top;
};

// A straight wall from `start` to `end` along x (alongX) or y, [t0, t1] across, standing on
// the floor and `height` tall, with rectangular openings (sorted, not overlapping). It is
// built from closed boxes: full-height piers between the openings, and below/above each
// opening a sill and a lintel.
void addWall(Mesh& mesh, bool alongX, float start, float end, float t0, float t1, float height,
             const std::vector<Opening>& openings) {
  auto box = [&](float a0, float a1, float z0, float z1) {
    if (a1 <= a0 || z1 <= z0) return;
    if (alongX)
      addBox(mesh, {a0, t0, kHouseFloor + z0}, {a1, t1, kHouseFloor + z1});
    else
      addBox(mesh, {t0, a0, kHouseFloor + z0}, {t1, a1, kHouseFloor + z1});
  };
  float from = start;
  for (const Opening& o : openings) {
    box(from, o.from, 0.0f, height);
    box(o.from, o.to, 0.0f, o.bottom);
    box(o.from, o.to, o.top, height);
    from = o.to;
  }
  box(from, end, 0.0f, height);
}

// A thin glass pane filling each window opening, in the middle of the wall.
void addPanes(Mesh& glass, bool alongX, float t0, float t1, const std::vector<Opening>& windows) {
  const float mid = 0.5f * (t0 + t1), half = 0.01f;
  for (const Opening& w : windows) {
    if (alongX)
      addBox(glass, {w.from, mid - half, kHouseFloor + w.bottom},
             {w.to, mid + half, kHouseFloor + w.top});
    else
      addBox(glass, {mid - half, w.from, kHouseFloor + w.bottom},
             {mid + half, w.to, kHouseFloor + w.top});
  }
}

// Table (top on four legs) with its top kTableTop above the floor, centred at (x, y).
void addTable(Mesh& wood, float x, float y, float halfX, float halfY) {
  const float top = kHouseFloor + kTableTop, leg = 0.06f;
  addBox(wood, {x - halfX, y - halfY, top - 0.05f}, {x + halfX, y + halfY, top});
  for (const float sx : {-1.0f, 1.0f})
    for (const float sy : {-1.0f, 1.0f}) {
      const float lx = x + sx * (halfX - 0.1f), ly = y + sy * (halfY - 0.1f);
      addBox(wood, {lx - leg, ly - leg, kHouseFloor}, {lx + leg, ly + leg, top - 0.05f});
    }
}

// Chair: seat on four legs and a back rest on the side `backSign` (±1 along x).
void addChair(Mesh& wood, float x, float y, float backSign) {
  const float seat = kHouseFloor + 0.45f, half = 0.22f, leg = 0.03f;
  addBox(wood, {x - half, y - half, seat - 0.04f}, {x + half, y + half, seat});
  for (const float sx : {-1.0f, 1.0f})
    for (const float sy : {-1.0f, 1.0f}) {
      const float lx = x + sx * (half - 0.04f), ly = y + sy * (half - 0.04f);
      addBox(wood, {lx - leg, ly - leg, kHouseFloor}, {lx + leg, ly + leg, seat - 0.04f});
    }
  const float bx = x + backSign * (half - 0.03f);
  addBox(wood, {bx - 0.03f, y - half, seat}, {bx + 0.03f, y + half, seat + 0.45f});
}

// The teapot, base centred at `base`: a lathe body and lid (with knob), a tapering spout
// swept along a curve on +x and a handle swept along a half ellipse on -x. Each part is
// a closed solid; spout and handle ends are buried in the body.
void addTeapot(Mesh& porcelain, const osg::Vec3& base) {
  const osg::Vec2 body[] = {{0.0f, 0.0f},   {0.09f, 0.0f},   {0.11f, 0.01f},  {0.135f, 0.04f},
                            {0.15f, 0.08f}, {0.148f, 0.11f}, {0.135f, 0.14f}, {0.11f, 0.165f},
                            {0.08f, 0.18f}, {0.0f, 0.18f}};
  addLathe(porcelain, base, body, 24);
  const osg::Vec2 lid[] = {{0.0f, 0.175f},       {0.088f, 0.175f}, {0.085f, 0.188f},
                           {0.065f, 0.205f},     {0.035f, 0.216f}, {0.012f, 0.222f},
                           {0.024f, 0.235f},     {0.022f, 0.25f},  {0.012f, 0.258f},
                           {0.0f, kTeapotHeight}};
  addLathe(porcelain, base, lid, 24);

  const osg::Vec3 spout[] = {{0.1f, 0, 0.06f},    {0.16f, 0, 0.08f},  {0.2f, 0, 0.12f},
                             {0.225f, 0, 0.165f}, {0.24f, 0, 0.195f}, {0.258f, 0, 0.215f}};
  const float spoutRadii[] = {0.035f, 0.027f, 0.021f, 0.018f, 0.016f, 0.015f};
  std::vector<osg::Vec3> path;
  for (const osg::Vec3& p : spout) path.push_back(base + p);
  addTube(porcelain, path, spoutRadii, 10);

  // Handle: half ellipse from the upper body out to x = -0.215 and back to the lower body.
  path.clear();
  std::vector<float> radii;
  constexpr int kHandlePoints = 12;
  for (int k = 0; k < kHandlePoints; ++k) {
    const double angle = std::numbers::pi * (0.5 + static_cast<double>(k) / (kHandlePoints - 1));
    path.push_back(base + osg::Vec3(-0.125f + 0.09f * static_cast<float>(std::cos(angle)), 0.0f,
                                    0.09f + 0.055f * static_cast<float>(std::sin(angle))));
    radii.push_back(0.013f);
  }
  addTube(porcelain, path, radii, 8);
}

}  // namespace

osg::ref_ptr<osg::Group> buildHouse() {
  const float hx = kHouseHalfX, hy = kHouseHalfY, t = kHouseWall, h = kHouseWallHeight;
  Mesh lawn("lawn", {0.36f, 0.56f, 0.26f, 1.0f});
  addBox(lawn, {-20.0f, -20.0f, -0.3f}, {20.0f, 20.0f, 0.0f});
  Mesh path("path", {0.7f, 0.66f, 0.58f, 1.0f});
  addBox(path, {kDoorX0, -20.0f, 0.0f}, {kDoorX1, -hy, 0.03f});
  Mesh floor("floor", {0.6f, 0.45f, 0.3f, 1.0f});
  addBox(floor, {-hx, -hy, 0.0f}, {hx, hy, kHouseFloor});

  // Outer walls: front and back run the full length; the sides fit between them.
  const std::vector<Opening> front = {
      {kDoorX0, kDoorX1, 0.0f, kDoorTop}, {1.0f, 2.5f, 0.9f, 2.1f}, {3.5f, 5.0f, 0.9f, 2.1f}};
  const std::vector<Opening> back = {
      {-4.5f, -3.0f, 0.9f, 2.1f}, {-1.5f, 0.0f, 0.9f, 2.1f}, {2.5f, 4.0f, 0.9f, 2.1f}};
  const std::vector<Opening> left = {{1.5f, 3.0f, 0.9f, 2.1f}};
  const std::vector<Opening> right = {{-2.5f, -1.0f, 0.9f, 2.1f}};
  Mesh walls("walls", {0.9f, 0.86f, 0.76f, 1.0f});
  addWall(walls, true, -hx, hx, -hy, -hy + t, h, front);
  addWall(walls, true, -hx, hx, hy - t, hy, h, back);
  addWall(walls, false, -hy + t, hy - t, -hx, -hx + t, h, left);
  addWall(walls, false, -hy + t, hy - t, hx - t, hx, h, right);
  Mesh glass("glass", {0.6f, 0.78f, 0.9f, 0.35f});
  addPanes(glass, true, -hy, -hy + t, {front.begin() + 1, front.end()});  // not the door
  addPanes(glass, true, hy - t, hy, back);
  addPanes(glass, false, -hx, -hx + t, left);
  addPanes(glass, false, hx - t, hx, right);

  // Interior walls: one across the house at x = kInteriorWallX, one splitting the rooms
  // east of it at y = 0; each has a doorway.
  const float it = 0.06f;  // half thickness
  Mesh interior("interior-walls", {0.8f, 0.82f, 0.74f, 1.0f});
  addWall(interior, false, -hy + t, hy - t, kInteriorWallX - it, kInteriorWallX + it, h,
          {{0.5f, 1.5f, 0.0f, 2.1f}});
  addWall(interior, true, kInteriorWallX + it, hx - t, -it, it, h, {{3.0f, 3.9f, 0.0f, 2.1f}});

  // Ceiling slab closes the house; the gable roof (a triangular prism along x) sits on it.
  const float top = kHouseFloor + h;
  Mesh ceiling("ceiling", {0.94f, 0.93f, 0.9f, 1.0f});
  addBox(ceiling, {-hx, -hy, top}, {hx, hy, top + 0.2f});
  const osg::Vec3 gable[] = {{-hx - 0.4f, -hy - 0.5f, top + 0.2f},
                             {-hx - 0.4f, hy + 0.5f, top + 0.2f},
                             {-hx - 0.4f, 0.0f, top + 2.2f}};
  Mesh roof("roof", {0.62f, 0.26f, 0.2f, 1.0f});
  addPrism(roof, gable, {2.0f * hx + 0.8f, 0.0f, 0.0f});

  Mesh furniture("furniture", {0.48f, 0.3f, 0.16f, 1.0f});
  addTable(furniture, kTableX, kTableY, 0.8f, 0.6f);
  addChair(furniture, kTableX - 1.15f, kTableY, -1.0f);
  addChair(furniture, kTableX + 1.15f, kTableY, 1.0f);
  addBox(furniture, {-hx + t, -3.6f, kHouseFloor}, {-hx + t + 0.4f, -1.2f, kHouseFloor + 1.8f});
  addTable(furniture, 4.3f, 2.6f, 0.5f, 0.9f);  // in the north-east room
  Mesh porcelain("teapot", {0.86f, 0.9f, 0.95f, 1.0f});
  addTeapot(porcelain, {kTableX, kTableY, kHouseFloor + kTableTop});

  osg::ref_ptr<osg::Group> house = sceneRoot("house");
  // Glass last: blended geometry is drawn after the opaque bins anyway, but this keeps
  // the file in the order a reader expects.
  for (const Mesh* mesh :
       {&lawn, &path, &floor, &walls, &interior, &ceiling, &roof, &furniture, &porcelain, &glass})
    mesh->addTo(*house);
  return house;
}

}  // namespace camctl::scenes
