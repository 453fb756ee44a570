#include "FlyThrough.h"

#include <osg/ref_ptr>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "camctl/Error.h"
#include "osgCamCtl/SceneCollision.h"

namespace camctl_bench {

namespace {

constexpr int kProbeDirections = 16;
constexpr float kProbeLength = 200.0f;

Eigen::Vector3f toEigen(const osg::Vec3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

osg::Vec3d horizontal(double yaw) {
  return {std::cos(yaw), std::sin(yaw), 0.0};
}

// Winding normal of a triangle of the collision scene (not flipped toward the ray).
Eigen::Vector3f windingNormal(const camctl::CollisionScene& scene, int triangle) {
  const auto& soup = scene.triangles();
  const auto t = soup.triangle(triangle);
  return (t[1] - t[0]).cross(t[2] - t[0]).normalized();
}

}  // namespace

FlyThrough::FlyThrough(const osg::Node& node, const Settings& settings) : _settings(settings) {
  osg::ref_ptr<osgCamCtl::SceneCollision> collision = new osgCamCtl::SceneCollision(node);
  const camctl::CollisionScene& scene = collision->scene();
  const camctl::Aabb& bounds = scene.bounds();

  // The start: over a grid, points at eye height above the lowest floor that see only
  // front faces around them (in a room or a street, not in the void around a level or
  // inside a wall); of those at the lowest level, the one with the largest shortest
  // horizontal free distance.
  struct Candidate {
    osg::Vec3d eye;
    double clearance, floor;
  };
  std::vector<Candidate> candidates;
  int floors = 0, enclosed = 0;  // for the message when nothing qualifies
  double mostOpen = 0.0;
  constexpr int kGrid = 48;
  for (int i = 1; i < kGrid; ++i) {
    for (int j = 1; j < kGrid; ++j) {
      const float x = bounds.min.x() + (bounds.max.x() - bounds.min.x()) * i / kGrid;
      const float y = bounds.min.y() + (bounds.max.y() - bounds.min.y()) * j / kGrid;
      // The lowest floor (an up-facing top, with head room) below this grid point: the
      // streets rather than the roofs, the bottom storey of a multi-level map.
      Eigen::Vector3f from(x, y, bounds.max.z() + 1.0f);
      std::optional<Eigen::Vector3f> floorPoint;
      for (int layer = 0; layer < 8; ++layer) {
        const camctl::RayHit down =
            scene.closestHit(from, Eigen::Vector3f(x, y, bounds.min.z() - 1.0f));
        if (!down.hit) break;
        from = down.point - Eigen::Vector3f(0, 0, 0.01f);
        const Eigen::Vector3f head = down.point + Eigen::Vector3f(0, 0, settings.eyeHeight);
        if (windingNormal(scene, down.triangle).z() > 0.7f &&
            !scene.anyHit(down.point + Eigen::Vector3f(0, 0, 0.05f), head))
          floorPoint = down.point;
      }
      if (!floorPoint) continue;
      {
        const Eigen::Vector3f eye = *floorPoint + Eigen::Vector3f(0, 0, settings.eyeHeight);
        // Probe rays may leave an open level (streets out of town), but those that hit
        // must see front faces (counter-clockwise, OSG's default), and enough must hit.
        double clearance = kProbeLength;
        bool closed = true;
        int hits = 0;
        for (int k = 0; k < kProbeDirections && closed; ++k) {
          const double yaw = 2.0 * std::numbers::pi * k / kProbeDirections;
          const Eigen::Vector3f direction = toEigen(horizontal(yaw));
          const camctl::RayHit hit = scene.closestHit(eye, eye + kProbeLength * direction);
          if (!hit.hit) continue;
          ++hits;
          closed = windingNormal(scene, hit.triangle).dot(direction) < 0.0f;
          clearance = std::min(clearance, double(hit.fraction * kProbeLength));
        }
        closed = closed && hits >= kProbeDirections / 4;
        ++floors;
        if (closed) {
          ++enclosed;
          mostOpen = std::max(mostOpen, clearance);
        }
        if (closed && clearance >= 8.0 * settings.closeDistance)
          candidates.push_back({osg::Vec3d(eye.x(), eye.y(), eye.z()), clearance, floorPoint->z()});
      }
    }
  }
  if (candidates.empty())
    throw camctl::Error("FlyThrough: no open point with walls around it found in the scene (" +
                        std::to_string(floors) + " grid points above a floor, " +
                        std::to_string(enclosed) + " enclosed by front faces, most open " +
                        std::to_string(mostOpen) + ")");
  // The most open of the lowest candidates: street level, not the roofs.
  double lowest = candidates.front().floor;
  for (const Candidate& c : candidates) lowest = std::min(lowest, c.floor);
  double bestClearance = -1.0;
  for (const Candidate& c : candidates)
    if (c.floor <= lowest + 0.5 && c.clearance > bestClearance) {
      bestClearance = c.clearance;
      _start = c.eye;
    }

  // The walls: probe directions spread by the golden angle, so consecutive walls differ.
  struct Wall {
    double yaw, distance;
  };
  std::vector<Wall> walls;
  for (int k = 0; static_cast<int>(walls.size()) < settings.walls && k < 64; ++k) {
    const double yaw = std::fmod(k * 2.399963229728653 + 0.3, 2.0 * std::numbers::pi);
    const Eigen::Vector3f from = toEigen(_start);
    const camctl::RayHit hit =
        scene.closestHit(from, from + kProbeLength * toEigen(horizontal(yaw)));
    const double distance = hit.hit ? hit.fraction * kProbeLength : 0.0;
    if (distance > 3.0 * settings.closeDistance && distance < settings.maxWallDistance)
      walls.push_back({yaw, distance});
  }
  if (walls.empty()) throw camctl::Error("FlyThrough: no wall near enough to the open point");

  double yaw = walls.front().yaw;
  hold(_start, yaw, 0.5, "hold");
  for (const Wall& wall : walls) {
    turn(_start, yaw, wall.yaw);
    yaw = wall.yaw;
    const osg::Vec3d close = _start + horizontal(yaw) * (wall.distance - settings.closeDistance);
    fly(_start, close, yaw, "approach");
    turn(close, yaw, yaw + std::numbers::pi);
    yaw += std::numbers::pi;
    fly(close, _start, yaw, "return");
  }
  // The cut: from the open point, looking at the first wall from afar, a jump part of the
  // way toward it (all the way would leave the whole scene in front of the screen with the
  // old parameters, a range Algorithm 1 cannot interpolate through: it snaps).
  const Wall& first = walls.front();
  hold(_start, first.yaw, 1.0, "hold");
  _cutFrame = frameCount();
  hold(_start + horizontal(first.yaw) * (settings.cutFraction * first.distance), first.yaw,
       settings.holdSeconds, "cut-hold");
}

void FlyThrough::fly(const osg::Vec3d& from, const osg::Vec3d& to, double yaw,
                     const std::string& phase) {
  const int frames = std::max(
      1, static_cast<int>(std::lround((to - from).length() / _settings.speed * _settings.fps)));
  for (int i = 0; i < frames; ++i)
    _poses.push_back({from + (to - from) * (double(i) / frames), yaw, phase});
}

void FlyThrough::turn(const osg::Vec3d& at, double fromYaw, double toYaw) {
  // The shorter way round.
  double delta = std::remainder(toYaw - fromYaw, 2.0 * std::numbers::pi);
  const int frames =
      std::max(1, static_cast<int>(std::lround(_settings.turnSeconds * _settings.fps *
                                               std::abs(delta) / std::numbers::pi)));
  for (int i = 0; i < frames; ++i) _poses.push_back({at, fromYaw + delta * i / frames, "turn"});
}

void FlyThrough::hold(const osg::Vec3d& at, double yaw, double seconds, const std::string& phase) {
  const int frames = std::max(1, static_cast<int>(std::lround(seconds * _settings.fps)));
  for (int i = 0; i < frames; ++i) _poses.push_back({at, yaw, phase});
}

osg::Matrixd FlyThrough::viewMatrix(int frame) const {
  const Pose& pose = _poses[frame];
  return osg::Matrixd::lookAt(pose.eye, pose.eye + horizontal(pose.yaw), osg::Vec3d(0, 0, 1));
}

}  // namespace camctl_bench
