#pragma once
// Small OSG scenes of the roadmap node tests: two rooms joined by a doorway, built from
// plain osg::Geometry triangles, so a roadmap with a coarse Δx builds in well under a
// second and has rooms that see each other only through the door.
#include <osg/Geode>
#include <osg/Group>
#include <osg/Vec3>
#include <osg/Vec4>

#include <memory>

#include "TriangleGeode.h"
#include "camctl/planning/RoadmapSettings.h"

namespace roadmap_test {

using camctl_test::geodeOf;

// The 12 triangles of the box [lo, hi].
inline void addBox(osg::Vec3Array& v, const osg::Vec3& lo, const osg::Vec3& hi) {
  const osg::Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()},
                          {hi.x(), hi.y(), lo.z()}, {lo.x(), hi.y(), lo.z()},
                          {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                          {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    for (const int k : {f[0], f[1], f[2]}) v.push_back(c[k]);
    for (const int k : {f[0], f[2], f[3]}) v.push_back(c[k]);
  }
}

// Two rooms 12 x 8 x 4 without a ceiling (so a camera above looks into both), split at
// x = 6 by a 0.2 thick wall with a doorway (y ∈ [3, 5], z ∈ [0, 3]): the left room is
// x < 5.9, the right one x > 6.1. The scene's bounding box ends at the top of the walls,
// so the roadmap's spheres stay inside the rooms and the rooms see each other only
// through the door.
inline osg::ref_ptr<osg::Node> twoRooms() {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  addBox(*v, {0, 0, -0.2f}, {12, 8, 0});            // floor
  addBox(*v, {-0.2f, -0.2f, -0.2f}, {0, 8.2f, 4});  // outer walls
  addBox(*v, {12, -0.2f, -0.2f}, {12.2f, 8.2f, 4});
  addBox(*v, {0, -0.2f, -0.2f}, {12, 0, 4});
  addBox(*v, {0, 8, -0.2f}, {12, 8.2f, 4});
  addBox(*v, {5.9f, 0, 0}, {6.1f, 3, 4});            // dividing wall, left of the door
  addBox(*v, {5.9f, 5, 0}, {6.1f, 8, 4});            // right of the door
  addBox(*v, {5.9f, 3, 3}, {6.1f, 5, 4});            // lintel
  addBox(*v, {9.0f, 5.5f, 0}, {11.0f, 7.5f, 1.5f});  // a crate in the right room
  return geodeOf(v.get(), osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
}
inline constexpr unsigned int kTwoRoomTriangles = 9 * 12;

// Another scene (for "built for another scene" errors): one box.
inline osg::ref_ptr<osg::Node> oneBox() {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  addBox(*v, {0, 0, 0}, {6, 6, 3});
  return geodeOf(v.get(), osg::Vec4(0.5f, 0.5f, 0.9f, 1.0f));
}

// Lines only: a bounded scene without a single triangle.
inline osg::ref_ptr<osg::Node> linesOnly() {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  v->push_back({0, 0, 0});
  v->push_back({4, 4, 4});
  return geodeOf(v.get(), std::nullopt, GL_LINES);
}

// Coarse settings: a few hundred spheres, built in a fraction of a second.
inline camctl::RoadmapSettings coarse() {
  camctl::RoadmapSettings settings;
  settings.cellSize = 0.5f;
  settings.visibilityRays = 16;
  settings.earlyOutRays = 8;
  settings.threads = 2;
  return settings;
}

// The focus points used with twoRooms(): the middle of each room.
inline osg::Vec3 leftRoom() {
  return {3.0f, 4.0f, 2.0f};
}
inline osg::Vec3 rightRoom() {
  return {9.0f, 2.5f, 2.0f};
}

}  // namespace roadmap_test
