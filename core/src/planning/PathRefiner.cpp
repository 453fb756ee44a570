#include "camctl/planning/PathRefiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace camctl {

namespace {

// The point on segment [a, b] closest to p.
Eigen::Vector3f closestOnSegment(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                 const Eigen::Vector3f& p) {
  const Eigen::Vector3f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return a + t * ab;
}

// The point on segment [a, b] closest to the line through p and q.
Eigen::Vector3f closestToLine(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                              const Eigen::Vector3f& p, const Eigen::Vector3f& q) {
  const Eigen::Vector3f d1 = b - a, d2 = q - p, r = a - p;
  const float aa = d1.dot(d1), bb = d1.dot(d2), cc = d2.dot(d2), dd = d1.dot(r), ee = d2.dot(r);
  const float denominator = aa * cc - bb * bb;
  float t = denominator > 1e-12f ? (bb * ee - cc * dd) / denominator : 0.0f;
  if (aa <= 0.0f) t = 0.0f;
  return a + std::clamp(t, 0.0f, 1.0f) * d1;
}

struct Pixel {
  int x, y;
};

// A* on 8-connected pixels (ch. 3 §2.2): step cost = 2D length · (1 + α₂(1 − ū)), ū the
// mean of the two pixel visibilities. α₂ exceeds any pixel path's length, so the path
// minimizes the hidden distance first. Empty if e is unreachable.
std::vector<Pixel> searchMap(const OcclusionMap& map, Pixel s, Pixel e) {
  const int n = map.size();
  const auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < n && y < n &&
           (map.at(x, y) != OcclusionMap::Outside || (x == s.x && y == s.y) ||
            (x == e.x && y == e.y));
  };
  const auto visible = [&](int x, int y) {
    return map.at(x, y) == OcclusionMap::Visible ? 1.0 : 0.0;
  };
  const double alpha = 4.0 * n * n;
  std::vector<double> g(static_cast<std::size_t>(n) * n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(g.size(), -1);
  std::vector<bool> closed(g.size(), false);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto id = [n](int x, int y) { return y * n + x; };
  const auto h = [&](int x, int y) { return std::hypot(double(e.x - x), double(e.y - y)); };
  g[id(s.x, s.y)] = 0.0;
  open.push({h(s.x, s.y), id(s.x, s.y)});
  while (!open.empty()) {
    const int current = open.top().second;
    open.pop();
    if (closed[current]) continue;
    closed[current] = true;
    const int cx = current % n, cy = current / n;
    if (cx == e.x && cy == e.y) break;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((dx == 0 && dy == 0) || !inside(x, y) || closed[id(x, y)]) continue;
        const double length = (dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0;
        const double u = 0.5 * (visible(cx, cy) + visible(x, y));
        const double candidate = g[current] + length * (1.0 + alpha * (1.0 - u));
        if (candidate < g[id(x, y)]) {
          g[id(x, y)] = candidate;
          parent[id(x, y)] = current;
          open.push({candidate + h(x, y), id(x, y)});
        }
      }
  }
  std::vector<Pixel> path;
  if (!closed[id(e.x, e.y)]) return path;
  for (int c = id(e.x, e.y); c >= 0; c = parent[c]) path.push_back({c % n, c / n});
  std::reverse(path.begin(), path.end());
  return path;
}

Pixel clampedPixel(const Eigen::Vector2f& p, int n) {
  return {std::clamp(static_cast<int>(std::floor(p.x())), 0, n - 1),
          std::clamp(static_cast<int>(std::floor(p.y())), 0, n - 1)};
}

}  // namespace

PathRefiner::PathRefiner(const Roadmap& spheres, std::span<const float> visibility,
                         OcclusionMapSource& source, const Eigen::Vector3f& focus, int mapSize,
                         float margin, const DynamicOccluders* occluders)
    : _spheres(spheres),
      _visibility(visibility),
      _source(source),
      _focus(focus),
      _mapSize(mapSize),
      _margin(margin),
      _occluders(occluders) {}

const OcclusionMap* PathRefiner::map(std::uint32_t sphere) {
  auto it = _maps.find(sphere);
  if (it == _maps.end()) {
    std::optional<OcclusionMap> map;
    if (const auto view = OcclusionMapView::around(_focus, _spheres.spheres()[sphere], _mapSize)) {
      map = _source.render(*view);
      ++_statistics.occlusionMaps;
    }
    it = _maps.emplace(sphere, std::move(map)).first;
  }
  return it->second ? &*it->second : nullptr;
}

std::vector<PathPoint> PathRefiner::refine(std::span<const PathPoint> anchors) {
  std::vector<PathPoint> out;
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    out.push_back(anchors[i]);
    if (i + 1 < anchors.size()) refineStretch(anchors[i], anchors[i + 1], out);
  }
  return out;
}

void PathRefiner::refineStretch(const PathPoint& entry, const PathPoint& exit,
                                std::vector<PathPoint>& out) {
  const std::uint32_t sphereIndex = entry.sphere;
  if (sphereIndex == PathPoint::kNone) return;
  if (_occluders && _occluders->affects(sphereIndex)) return;
  // Only partial visibility needs a map: 0 and 1 are exact for the whole sphere.
  const float p = _visibility[sphereIndex];
  if (p <= 0.0f || p >= 1.0f) return;
  const OcclusionMap* map = this->map(sphereIndex);
  if (!map) return;
  const OcclusionMapView& view = map->view();
  const Pixel s = clampedPixel(view.project(entry.position), view.size);
  const Pixel e = clampedPixel(view.project(exit.position), view.size);
  const std::vector<Pixel> pixels = searchMap(*map, s, e);
  if (pixels.size() < 2) return;
  ++_statistics.refinedSpheres;

  const Sphere& sphere = view.sphere;
  const float inner = sphere.radius * (1.0f - _margin);
  // The part of a pixel's view line inside the sphere, pulled in by the margin.
  const auto viewSegment = [&](const Pixel& px) -> std::pair<Eigen::Vector3f, Eigen::Vector3f> {
    const Eigen::Vector3f d = view.direction(px.x + 0.5f, px.y + 0.5f);
    const auto chord = view.chord(d);
    const Eigen::Vector2f t =
        chord ? *chord : Eigen::Vector2f::Constant((sphere.center - view.eye).dot(d));
    return {view.eye + d * t[0], view.eye + d * t[1]};
  };
  const auto pullIn = [&](const Eigen::Vector3f& q) -> Eigen::Vector3f {
    const Eigen::Vector3f offset = q - sphere.center;
    const float r = offset.norm();
    return r > inner ? Eigen::Vector3f(sphere.center + offset * (inner / r)) : q;
  };
  const auto visibleAt = [&](std::size_t k) {
    return map->at(pixels[k].x, pixels[k].y) == OcclusionMap::Visible;
  };

  // Border points: the visible pixel of each hidden/visible change along the 2D path.
  struct Known {
    std::size_t pixel;
    Eigen::Vector3f position;
    bool visible;
    PathPoint::Kind kind;
  };
  std::vector<Known> known{{0, entry.position, visibleAt(0), entry.kind}};
  for (std::size_t k = 1; k < pixels.size(); ++k) {
    if (visibleAt(k) == visibleAt(k - 1)) continue;
    const std::size_t border = visibleAt(k) ? k : k - 1;
    const auto [a, b] = viewSegment(pixels[border]);
    const Eigen::Vector3f& previous = known.back().position;
    const Eigen::Vector3f towardPrevious = closestOnSegment(a, b, previous);
    const Eigen::Vector3f towardExit = closestOnSegment(a, b, exit.position);
    const auto through = [&](const Eigen::Vector3f& q) {
      return (q - previous).norm() + (exit.position - q).norm();
    };
    const Eigen::Vector3f lifted =
        pullIn(through(towardPrevious) <= through(towardExit) ? towardPrevious : towardExit);
    if (known.back().pixel == border) continue;
    known.push_back({border, lifted, true, PathPoint::Kind::Border});
    ++_statistics.borderPoints;
  }
  known.push_back({pixels.size() - 1, exit.position, visibleAt(pixels.size() - 1), exit.kind});

  // Visible stretches: insert the pixel farthest from the 2D chord while it bends by more
  // than 1.5 pixels, lifted as the closest point of its view line to the 3D neighbours' line.
  std::vector<Known> refined{known.front()};
  for (std::size_t k = 0; k + 1 < known.size(); ++k) {
    std::vector<Known> stretch{known[k], known[k + 1]};
    const bool visibleStretch =
        std::all_of(pixels.begin() + known[k].pixel, pixels.begin() + known[k + 1].pixel + 1,
                    [&](const Pixel& px) { return map->at(px.x, px.y) == OcclusionMap::Visible; });
    for (int insertion = 0; visibleStretch && insertion < 6; ++insertion) {
      float worst = 1.5f;
      std::size_t at = 0, farthest = 0;
      for (std::size_t m = 0; m + 1 < stretch.size(); ++m) {
        const Eigen::Vector2f a = view.project(stretch[m].position);
        const Eigen::Vector2f b = view.project(stretch[m + 1].position);
        for (std::size_t q = stretch[m].pixel + 1; q < stretch[m + 1].pixel; ++q) {
          const Eigen::Vector2f c(pixels[q].x + 0.5f, pixels[q].y + 0.5f);
          const Eigen::Vector2f ab = b - a;
          const float t = ab.squaredNorm() > 0
                              ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f)
                              : 0.0f;
          if (const float d = (a + t * ab - c).norm(); d > worst) worst = d, at = m, farthest = q;
        }
      }
      if (farthest == 0) break;
      const auto [a, b] = viewSegment(pixels[farthest]);
      const Eigen::Vector3f lifted =
          pullIn(closestToLine(a, b, stretch[at].position, stretch[at + 1].position));
      stretch.insert(stretch.begin() + at + 1, {farthest, lifted, true, PathPoint::Kind::Inserted});
      ++_statistics.insertedPoints;
    }
    refined.insert(refined.end(), stretch.begin() + 1, stretch.end());
  }
  // Emit the points between entry and exit; all segments lie in this sphere.
  for (std::size_t k = 1; k + 1 < refined.size(); ++k) {
    PathPoint point;
    point.position = refined[k].position;
    point.kind = refined[k].kind;
    point.visibility = refined[k].visible ? 1.0f : 0.0f;
    point.sphere = sphereIndex;
    out.push_back(point);
  }
}

}  // namespace camctl
