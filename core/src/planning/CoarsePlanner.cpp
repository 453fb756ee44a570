#include "camctl/planning/CoarsePlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "camctl/Error.h"
#include "camctl/planning/CostToGoBound.h"
#include "camctl/planning/RadixHeap.h"

namespace camctl {

namespace {

constexpr std::uint32_t kNone = PathPoint::kNone;

std::string format(const Eigen::Vector3f& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p.x(), p.y(), p.z());
  return text;
}

void requireFinite(const Eigen::Vector3f& p, const char* what) {
  if (!p.allFinite())
    throw Error(std::string(what).append(" ").append(format(p)).append(" is not finite"));
}

bool segmentMeetsOccluder(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                          const DynamicOccluders& occluders) {
  const Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
  for (const Sphere& o : occluders.occluders())
    if (DynamicOccluders::discVolumeMeetsBall(a, n, 0.0f, b, n, 0.0f, o.center,
                                              o.radius + occluders.cameraRadius()))
      return true;
  return false;
}

}  // namespace

std::vector<std::uint32_t> CoarsePath::spheres() const {
  std::vector<std::uint32_t> result;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) result.push_back(points[i].sphere);
  return result;
}

CoarsePlanner::CoarsePlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings settings)
    : _roadmap(std::move(roadmap)), _settings(settings) {
  if (!_roadmap || _roadmap->sphereCount() == 0) throw Error("planner: the roadmap is empty");
  _settings.validate();
  const auto spheres = _roadmap->spheres();
  _usable.assign(spheres.size(), true);
  if (_settings.cameraRadius > 0.0f) {
    // The camera's centre keeps cameraRadius from the geometry inside the shrunk spheres.
    std::vector<Sphere> shrunk(spheres.begin(), spheres.end());
    for (std::size_t i = 0; i < shrunk.size(); ++i) {
      const float r = shrunk[i].radius - _settings.cameraRadius;
      _usable[i] = r > 1e-4f * shrunk[i].radius;
      shrunk[i].radius = _usable[i] ? r : 1e-4f * shrunk[i].radius;
    }
    _free = std::make_unique<Roadmap>(std::move(shrunk));
  }
  if (std::none_of(_usable.begin(), _usable.end(), [](bool u) { return u; }))
    throw Error("planner: no roadmap sphere is larger than the camera radius");
  _alpha = _settings.alpha;
  if (_alpha < 0.0f) {
    double diameters = 0.0;
    for (const Sphere& s : freeRoadmap().spheres()) diameters += 2.0 * s.radius;
    _alpha = static_cast<float>(diameters);
  }
}

LocatedPoint CoarsePlanner::locate(const Eigen::Vector3f& p, const char* what) const {
  requireFinite(p, what);
  LocatedPoint located{p, p, kNone, false};
  const Roadmap& free = freeRoadmap();
  float deepest = -std::numeric_limits<float>::infinity();
  for (const std::uint32_t s : free.containingSpheres(p)) {
    const Sphere& sphere = free.spheres()[s];
    const float depth = sphere.radius - (p - sphere.center).norm();
    if (_usable[s] && depth > deepest) deepest = depth, located.sphere = s;
  }
  if (located.sphere != kNone) return located;
  // Outside the free roadmap: the nearest usable sphere, entered by the smoothing margin.
  float nearest = std::numeric_limits<float>::infinity();
  for (std::uint32_t s = 0; s < free.sphereCount(); ++s) {
    if (!_usable[s]) continue;
    const Sphere& sphere = free.spheres()[s];
    const float gap = (p - sphere.center).norm() - sphere.radius;
    if (gap < nearest) nearest = gap, located.sphere = s;
  }
  const Sphere& sphere = free.spheres()[located.sphere];
  const Eigen::Vector3f offset = p - sphere.center;
  const float inner = sphere.radius * (1.0f - _settings.margin);
  located.position = offset.norm() > 0.0f
                         ? Eigen::Vector3f(sphere.center + offset.normalized() * inner)
                         : sphere.center;
  located.snapped = true;
  return located;
}

std::uint32_t CoarsePlanner::focusSphere(const Eigen::Vector3f& focus) const {
  requireFinite(focus, "focus");
  if (const auto s = _roadmap->sphereAt(focus)) return *s;
  std::uint32_t best = 0;
  float nearest = std::numeric_limits<float>::infinity();
  for (std::uint32_t s = 0; s < _roadmap->sphereCount(); ++s) {
    const Sphere& sphere = _roadmap->spheres()[s];
    const float gap = (focus - sphere.center).norm() - sphere.radius;
    if (gap < nearest) nearest = gap, best = s;
  }
  return best;
}

std::vector<float> CoarsePlanner::visibilityRow(std::uint32_t focusSphere) const {
  if (_roadmap->visibility().sphereCount() == 0)
    return std::vector<float>(_roadmap->sphereCount(), 0.0f);
  return _roadmap->visibility().row(focusSphere);
}

CoarsePath CoarsePlanner::search(const LocatedPoint& start, const LocatedPoint& end,
                                 std::uint32_t focusSphere, const DynamicOccluders* occluders,
                                 const Eigen::Vector3f& focus) const {
  const std::vector<float> u = visibilityRow(focusSphere);
  return search(start, end, u, occluders, focus);
}

CoarsePath CoarsePlanner::search(const LocatedPoint& start, const LocatedPoint& end,
                                 std::span<const float> u, const DynamicOccluders* occluders,
                                 const Eigen::Vector3f& focus) const {
  const Roadmap& free = freeRoadmap();
  if (u.size() != free.sphereCount())
    throw Error(std::string("planner: the visibility row has ")
                    .append(std::to_string(u.size()))
                    .append(" entries for ")
                    .append(std::to_string(free.sphereCount()))
                    .append(" spheres"));
  if (uniformCosts(occluders) && _settings.corridorFrom > 0 &&
      free.nodeCount() >= _settings.corridorFrom) {
    const Corridor way = corridor(start, end, u);
    if (!way.spheres.empty()) {
      CoarsePath path = searchIn(start, end, u, nullptr, focus, way.spheres);
      path.expandedNodes += way.expanded;
      if (path.status == PlanStatus::Complete) return path;
    }
  }
  return searchIn(start, end, u, occluders, focus, {});
}

// Ch. 3 §5's hierarchical search, first level: A* over the spheres, a step from sphere a
// to b through their portal p costing w_a·‖c_a − p‖ + w_b·‖p − c_b‖ (w: eq. 1 per unit
// length). It is never below the portal path through the same spheres, so CostToGoBound
// stays admissible and consistent here. The corridor: the path's spheres, their
// neighbours, and the spheres containing the start or the end.
CoarsePlanner::Corridor CoarsePlanner::corridor(const LocatedPoint& start, const LocatedPoint& end,
                                                std::span<const float> u) const {
  const Roadmap& free = freeRoadmap();
  const std::uint32_t spheres = static_cast<std::uint32_t>(free.sphereCount());
  const std::uint32_t endNode = spheres;
  const auto weight = [&](std::uint32_t s) { return 1.0 + _alpha * (1.0 - u[s]); };
  const auto centre = [&](std::uint32_t s) { return free.spheres()[s].center; };
  const CostToGoBound bound(free.spheres(), u, _usable, _alpha, end.position);
  struct State {
    double g = std::numeric_limits<double>::infinity();
    std::uint32_t parent = kNone;
    bool closed = false;
  };
  std::vector<State> state(spheres + 1);
  std::vector<std::uint8_t> holdsEnd(spheres, 0);
  RadixHeap<std::uint32_t> open;
  const auto reach = [&](std::uint32_t from, std::uint32_t to, double g) {
    if (g >= state[to].g) return;
    state[to].g = g;
    state[to].parent = from;
    open.push(g + (to == endNode ? 0.0 : bound(centre(to))), to);
  };
  const std::vector<std::uint32_t> first = free.containingSpheres(start.position);
  const std::vector<std::uint32_t> last = free.containingSpheres(end.position);
  for (const std::uint32_t s : last) holdsEnd[s] = _usable[s];
  for (const std::uint32_t s : first)
    if (_usable[s]) reach(kNone, s, weight(s) * (centre(s) - start.position).norm());
  Corridor result;
  while (!open.empty()) {
    const std::uint32_t s = open.pop().second;
    if (state[s].closed) continue;
    state[s].closed = true;
    ++result.expanded;
    if (s == endNode) break;
    if (holdsEnd[s]) reach(s, endNode, state[s].g + weight(s) * (end.position - centre(s)).norm());
    for (const std::uint32_t node : free.portalsOf(s)) {
      const Portal& p = free.portals()[node];
      const std::uint32_t t = p.spheres[0] == s ? p.spheres[1] : p.spheres[0];
      if (_usable[t] && !state[t].closed)
        reach(s, t,
              state[s].g + weight(s) * (p.center - centre(s)).norm() +
                  weight(t) * (centre(t) - p.center).norm());
    }
  }
  if (!state[endNode].closed) return result;
  result.spheres.assign(spheres, 0);
  for (std::uint32_t s = state[endNode].parent; s != kNone; s = state[s].parent) {
    result.spheres[s] = 1;
    for (const std::uint32_t node : free.portalsOf(s))
      for (const std::uint32_t t : free.portals()[node].spheres) result.spheres[t] = 1;
  }
  for (const std::uint32_t s : first) result.spheres[s] = 1;
  for (const std::uint32_t s : last) result.spheres[s] = 1;
  return result;
}

CoarsePath CoarsePlanner::searchIn(const LocatedPoint& start, const LocatedPoint& end,
                                   std::span<const float> u, const DynamicOccluders* occluders,
                                   const Eigen::Vector3f& focus,
                                   std::span<const std::uint8_t> allowed) const {
  const Roadmap& free = freeRoadmap();
  const auto permitted = [&](std::uint32_t s) {
    return _usable[s] && (allowed.empty() || allowed[s]);
  };
  const std::vector<std::uint8_t> shadowed =
      occluders ? occluders->shadowedSpheres(focus) : std::vector<std::uint8_t>();
  const std::uint32_t nodes = static_cast<std::uint32_t>(free.nodeCount());
  const std::uint32_t startNode = nodes, endNode = nodes + 1;
  const auto position = [&](std::uint32_t n) -> Eigen::Vector3f {
    return n == startNode ? start.position : n == endNode ? end.position : free.portals()[n].center;
  };
  // Eq. 8's hierarchical terms: α^p per penalty.
  std::vector<double> weights;
  for (const PlanningPenalty& penalty : _settings.penalties)
    weights.push_back(std::pow(static_cast<double>(_alpha), penalty.priority));
  const auto cost = [&](std::uint32_t from, std::uint32_t to, float length, std::uint32_t sphere) {
    float visibility = u[sphere];
    if (!shadowed.empty() && shadowed[sphere])  // eq. 7: ũ = u·p
      visibility *= occluders->visibilityFactor(position(from), position(to), focus);
    double c = static_cast<double>(length) * (1.0 + _alpha * (1.0 - visibility));  // eq. 1
    for (std::size_t k = 0; k < weights.size(); ++k)
      if (weights[k] > 0.0)
        c +=
            weights[k] * length * _settings.penalties[k].cost(position(from), position(to), sphere);
    return c;
  };
  // With uniform costs the triangle inequality holds within a sphere: a node reached
  // through s from a node that has relaxed all of s's portals cannot improve them through
  // s again.
  const bool uniformCost = uniformCosts(occluders);
  const auto usableConnections = [&](const Eigen::Vector3f& p) {
    std::vector<PointConnection> links = free.connect(p);
    std::erase_if(links, [&](const PointConnection& c) {
      return !permitted(c.sphere) ||
             (occluders && occluders->blockedFromPoint(c.sphere, p, c.node));
    });
    return links;
  };
  const std::vector<PointConnection> fromStart = usableConnections(start.position);
  // The last edge of every path: portal node → end, through a sphere containing the end;
  // sorted by node, toEndOf[node] is the node's first.
  std::vector<PointConnection> toEnd = usableConnections(end.position);
  std::sort(toEnd.begin(), toEnd.end(),
            [](const PointConnection& a, const PointConnection& b) { return a.node < b.node; });
  std::vector<std::int32_t> toEndOf(nodes, -1);
  for (std::size_t i = toEnd.size(); i-- > 0;)
    toEndOf[toEnd[i].node] = static_cast<std::int32_t>(i);

  struct State {
    double g = std::numeric_limits<double>::infinity();
    double h = -1.0;  // computed when the node is first reached
    std::uint32_t parent = kNone, parentSphere = kNone;
    bool closed = false;
  };
  std::vector<State> state(nodes + 2);
  RadixHeap<std::uint32_t> open;  // f = g + h, node
  const CostToGoBound bound(free.spheres(), u, _usable, _alpha, end.position);
  const auto reach = [&](std::uint32_t from, std::uint32_t to, std::uint32_t sphere, double g) {
    State& t = state[to];
    if (g >= t.g) return;
    if (t.h < 0.0) t.h = bound(position(to));  // 0 at the end
    t.g = g;
    t.parent = from;
    t.parentSphere = sphere;
    open.push(g + t.h, to);
  };
  const auto relax = [&](std::uint32_t from, std::uint32_t to, std::uint32_t sphere, float length) {
    reach(from, to, sphere, state[from].g + cost(from, to, length, sphere));
  };
  // Every other portal of `sphere` from `node`.
  const auto expand = [&](std::uint32_t node, std::uint32_t sphere) {
    const Eigen::Vector3f from = free.portals()[node].center;
    for (const std::uint32_t other : free.portalsOf(sphere))
      if (other != node && !state[other].closed &&
          !(occluders && occluders->blocked(sphere, node, other)))
        relax(node, other, sphere, (free.portals()[other].center - from).norm());
  };

  state[startNode].g = 0.0;
  open.push(bound(start.position), startNode);
  CoarsePath result;
  std::uint32_t best = startNode;
  // A partial path ends at the reached node nearest the end.
  const auto remaining = [&](std::uint32_t n) { return (end.position - position(n)).norm(); };
  float bestRemaining = remaining(startNode);
  // Start and end in one common sphere: the direct segment.
  for (const std::uint32_t s : free.containingSpheres(start.position))
    if (permitted(s) && free.spheres()[s].contains(end.position) &&
        !(occluders && segmentMeetsOccluder(start.position, end.position, *occluders)))
      relax(startNode, endNode, s, (end.position - start.position).norm());
  while (!open.empty()) {
    const std::uint32_t node = open.pop().second;
    if (state[node].closed) continue;
    state[node].closed = true;
    ++result.expandedNodes;
    if (node == endNode) break;
    if (const float d = remaining(node); d < bestRemaining) bestRemaining = d, best = node;
    if (node == startNode) {
      for (const PointConnection& c : fromStart) relax(startNode, c.node, c.sphere, c.length);
      continue;
    }
    for (const std::uint32_t sphere : free.portals()[node].spheres)
      if (permitted(sphere) && !(uniformCost && sphere == state[node].parentSphere))
        expand(node, sphere);
    if (toEndOf[node] >= 0)
      for (std::size_t i = toEndOf[node]; i < toEnd.size() && toEnd[i].node == node; ++i)
        relax(node, endNode, toEnd[i].sphere, toEnd[i].length);
  }

  const std::uint32_t last = state[endNode].closed ? endNode : best;
  result.status = last == endNode ? PlanStatus::Complete : PlanStatus::Partial;
  result.cost = state[last].g;
  std::vector<std::uint32_t> chain;
  for (std::uint32_t n = last; n != kNone; n = state[n].parent) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const std::uint32_t n = chain[i];
    PathPoint point;
    point.position = position(n);
    point.kind = n == startNode ? PathPoint::Kind::Start
                 : n == endNode ? PathPoint::Kind::End
                                : PathPoint::Kind::Portal;
    point.portal = point.kind == PathPoint::Kind::Portal ? n : kNone;
    point.sphere = i + 1 < chain.size() ? state[chain[i + 1]].parentSphere : kNone;
    result.points.push_back(point);
  }
  if (result.status == PlanStatus::Partial) {
    // Continue from the closest reachable node into its sphere nearest the end.
    std::uint32_t sphere = start.sphere;
    if (last != startNode) {
      const Portal& portal = free.portals()[last];
      const auto gap = [&](std::uint32_t s) {
        return (end.position - free.spheres()[s].center).norm() - free.spheres()[s].radius;
      };
      sphere = _usable[portal.spheres[1]] && (!_usable[portal.spheres[0]] ||
                                              gap(portal.spheres[1]) < gap(portal.spheres[0]))
                   ? portal.spheres[1]
                   : portal.spheres[0];
    }
    const Sphere& s = free.spheres()[sphere];
    Eigen::Vector3f target = end.position - s.center;
    const float inner = s.radius * (1.0f - _settings.margin);
    if (target.norm() > inner) target = target.normalized() * inner;
    result.points.back().sphere = sphere;
    PathPoint closest;
    closest.position = s.center + target;
    closest.kind = PathPoint::Kind::End;
    result.points.push_back(closest);
  }
  // Visibility of the points: the sphere probabilities around them (refinement replaces it
  // with the occlusion maps' answer where it matters).
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    PathPoint& p = result.points[i];
    const std::uint32_t before = i > 0 ? result.points[i - 1].sphere : kNone;
    const std::uint32_t after = p.sphere;
    if (before != kNone && after != kNone)
      p.visibility = 0.5f * (u[before] + u[after]);
    else
      p.visibility = u[before != kNone ? before : after != kNone ? after : start.sphere];
  }
  return result;
}

}  // namespace camctl
