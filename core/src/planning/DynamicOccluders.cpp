#include "camctl/planning/DynamicOccluders.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <Eigen/Geometry>

#include "camctl/Error.h"
#include "camctl/geometry/ClosestPoint.h"

namespace camctl {

namespace {

// The point of a disc closest to p.
Eigen::Vector3f closestOnDisc(const Eigen::Vector3f& c, const Eigen::Vector3f& n, float r,
                              const Eigen::Vector3f& p) {
  Eigen::Vector3f inPlane = (p - c) - n * n.dot(p - c);
  const float d = inPlane.norm();
  if (d > r) inPlane *= r / d;
  return c + inPlane;
}

float distanceToSegment(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                        const Eigen::Vector3f& p) {
  return (closestPointOnSegment(p, a, b) - p).norm();
}

// The segment from the focus to x passes through the ball: x lies in its shadow.
bool inShadow(const Eigen::Vector3f& focus, const Eigen::Vector3f& x, const Sphere& ball) {
  if ((ball.center - focus).norm() <= ball.radius) return true;  // focus inside
  return distanceToSegment(focus, x, ball.center) <= ball.radius;
}

}  // namespace

DynamicOccluders::DynamicOccluders(const Roadmap& spheres, float cameraRadius)
    : _spheres(spheres), _cameraRadius(cameraRadius), _affected(spheres.sphereCount(), 0) {
  if (!std::isfinite(cameraRadius) || cameraRadius < 0.0f)
    throw Error("dynamic occluders: camera radius must be ≥ 0");
}

bool DynamicOccluders::discVolumeMeetsBall(const Eigen::Vector3f& c1, const Eigen::Vector3f& n1,
                                           float r1, const Eigen::Vector3f& c2,
                                           const Eigen::Vector3f& n2, float r2,
                                           const Eigen::Vector3f& o, float radius) {
  // 1. The ball enclosing both discs.
  const Eigen::Vector3f middle = 0.5f * (c1 + c2);
  if ((o - middle).norm() > 0.5f * (c2 - c1).norm() + std::max(r1, r2) + radius) return false;
  // 2. Either disc.
  const Eigen::Vector3f q1 = closestOnDisc(c1, n1, r1, o), q2 = closestOnDisc(c2, n2, r2, o);
  if ((o - q1).norm() <= radius || (o - q2).norm() <= radius) return true;
  // 3. The line between the closest points (and the edge itself, Fig. 8a).
  if (distanceToSegment(q1, q2, o) <= radius || distanceToSegment(c1, c2, o) <= radius) return true;
  // 4–5. Inside the volume: within the radius interpolated between the circles.
  const Eigen::Vector3f axis = c2 - c1;
  const float len2 = axis.squaredNorm();
  if (len2 <= 0.0f) return false;
  const float t = (o - c1).dot(axis) / len2;
  if (t < 0.0f || t > 1.0f) return false;
  return (o - (c1 + t * axis)).norm() <= (1.0f - t) * r1 + t * r2 + radius;
}

bool DynamicOccluders::touches(std::uint32_t sphere, const Sphere& occluder) const {
  const Sphere& s = _spheres.spheres()[sphere];
  return (s.center - occluder.center).norm() <= s.radius + occluder.radius + _cameraRadius;
}

void DynamicOccluders::collectAffected(const Sphere& occluder, std::vector<std::uint32_t>& seeds) {
  // Flood from last frame's spheres through portal neighbours while they touch.
  std::vector<std::uint32_t> touched;
  std::deque<std::uint32_t> queue;
  std::vector<std::uint32_t> visited;
  const auto visit = [&](std::uint32_t s) {
    if (_affected[s] & 2) return;
    _affected[s] |= 2;  // visited this flood
    visited.push_back(s);
    if (touches(s, occluder)) queue.push_back(s);
  };
  for (const std::uint32_t s : seeds) visit(s);
  if (queue.empty())  // new, or jumped: a full scan
    for (std::uint32_t s = 0; s < _spheres.sphereCount(); ++s) visit(s);
  while (!queue.empty()) {
    const std::uint32_t s = queue.front();
    queue.pop_front();
    touched.push_back(s);
    for (const std::uint32_t node : _spheres.portalsOf(s)) {
      const Portal& p = _spheres.portals()[node];
      visit(p.spheres[0] == s ? p.spheres[1] : p.spheres[0]);
    }
  }
  for (const std::uint32_t s : visited) _affected[s] &= ~std::uint8_t{2};
  seeds = std::move(touched);
}

void DynamicOccluders::update(std::span<const Sphere> occluders) {
  for (const Sphere& o : occluders)
    if (!o.center.allFinite() || !std::isfinite(o.radius) || o.radius < 0.0f)
      throw Error("dynamic occluders: an occluder is not finite or has a negative radius");
  for (const std::uint32_t s : _affectedList) _affected[s] = 0;
  _affectedList.clear();
  _blocked.clear();
  _occluders.assign(occluders.begin(), occluders.end());
  _touchedBy.resize(_occluders.size());
  for (std::size_t k = 0; k < _occluders.size(); ++k) {
    collectAffected(_occluders[k], _touchedBy[k]);
    for (const std::uint32_t s : _touchedBy[k]) {
      if (!(_affected[s] & 1)) _affectedList.push_back(s);
      _affected[s] |= 1;
    }
  }
  const auto& portals = _spheres.portals();
  for (const std::uint32_t s : _affectedList) {
    const auto nodes = _spheres.portalsOf(s);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = i + 1; j < nodes.size(); ++j) {
        const Portal& a = portals[nodes[i]];
        const Portal& b = portals[nodes[j]];
        for (const Sphere& o : _occluders)
          if (discVolumeMeetsBall(a.center, a.normal, a.radius, b.center, b.normal, b.radius,
                                  o.center, o.radius + _cameraRadius)) {
            _blocked.insert(key(nodes[i], nodes[j]));
            break;
          }
      }
  }
}

bool DynamicOccluders::blocked(std::uint32_t sphere, std::uint32_t a, std::uint32_t b) const {
  return _affected[sphere] && _blocked.count(key(a, b)) != 0;
}

bool DynamicOccluders::blockedFromPoint(std::uint32_t sphere, const Eigen::Vector3f& p,
                                        std::uint32_t node) const {
  if (!_affected[sphere]) return false;
  const Portal& portal = _spheres.portals()[node];
  for (const Sphere& o : _occluders)
    if (discVolumeMeetsBall(p, portal.normal, 0.0f, portal.center, portal.normal, portal.radius,
                            o.center, o.radius + _cameraRadius))
      return true;
  return false;
}

bool DynamicOccluders::clear(const Eigen::Vector3f& p) const {
  for (const Sphere& o : _occluders)
    if ((p - o.center).norm() <= o.radius + _cameraRadius) return false;
  return true;
}

bool DynamicOccluders::clear(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  for (const Sphere& o : _occluders)
    if (distanceToSegment(a, b, o.center) <= o.radius + _cameraRadius) return false;
  return true;
}

float DynamicOccluders::visibilityFactor(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                         const Eigen::Vector3f& focus) const {
  if (_occluders.empty()) return 1.0f;
  constexpr int kSamples = 8;
  int shadowed = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::Vector3f x = a + (b - a) * ((k + 0.5f) / kSamples);
    for (const Sphere& o : _occluders)
      if (inShadow(focus, x, o)) {
        ++shadowed;
        break;
      }
  }
  return 1.0f - static_cast<float>(shadowed) / kSamples;
}

std::vector<std::uint8_t> DynamicOccluders::shadowedSpheres(const Eigen::Vector3f& focus) const {
  std::vector<std::uint8_t> flags(_spheres.sphereCount(), 0);
  if (_occluders.empty()) return flags;
  const auto spheres = _spheres.spheres();
  for (std::uint32_t s = 0; s < spheres.size(); ++s)
    for (const Sphere& o : _occluders) {
      const Eigen::Vector3f toOccluder = o.center - focus, toSphere = spheres[s].center - focus;
      const float dOccluder = toOccluder.norm(), dSphere = toSphere.norm();
      if (dOccluder <= o.radius || dSphere <= spheres[s].radius) {
        flags[s] = 1;
        break;
      }
      // The shadow cone (half angle asin(r_o/d_o)) meets the sphere's cone from the focus,
      // and the sphere reaches beyond the occluder's near side.
      const float coneAngle = std::asin(std::min(1.0f, o.radius / dOccluder)) +
                              std::asin(std::min(1.0f, spheres[s].radius / dSphere));
      const float angle =
          std::acos(std::clamp(toOccluder.dot(toSphere) / (dOccluder * dSphere), -1.0f, 1.0f));
      if (angle <= coneAngle && dSphere + spheres[s].radius >= dOccluder - o.radius) {
        flags[s] = 1;
        break;
      }
    }
  return flags;
}

}  // namespace camctl
