#include "camctl/planning/PathRefiner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "camctl/geometry/ClosestPoint.h"

namespace camctl {

namespace {

// The breakdown of the refinement's time is taken on the monotonic clock: a thread-CPU
// clock read is a system call (about 2 µs on a virtual machine), which at a few hundred
// reads per path would cost more than the stretches it times.
double nowMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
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
      const double t0 = nowMs();
      map = _source.render(*view);
      _statistics.mapMs += nowMs() - t0;
      ++_statistics.occlusionMaps;
    }
    it = _maps.emplace(sphere, std::move(map)).first;
  }
  return it->second ? &*it->second : nullptr;
}

std::vector<int> PathRefiner::pixelPath(std::uint32_t sphere, int from, int to) {
  const OcclusionMap* m = map(sphere);
  const int cells = m ? m->size() * m->size() : 0;
  if (!m || from < 0 || to < 0 || from >= cells || to >= cells) return {};
  return route(sphere, *m, from, to);
}

// A* on 8-connected pixels (ch. 3 §2.2): step cost = 2D length · (1 + α₂(1 − ū)), ū the
// mean of the two pixel visibilities. α₂ exceeds any pixel path's length, so the path
// minimizes the hidden distance first. Among equal estimates the deeper pixel (larger
// cost so far) goes first, then the lower pixel index, so paths are deterministic.
const std::vector<int>& PathRefiner::route(std::uint32_t sphere, const OcclusionMap& map, int from,
                                           int to) {
  const RouteKey key{sphere,
                     (static_cast<std::uint64_t>(from) << 20) | static_cast<std::uint64_t>(to)};
  if (const auto it = _routes.find(key); it != _routes.end()) return it->second;
  ++_statistics.mapSearches;
  const double t0 = nowMs();
  const int n = map.size(), w = n + 2;
  SearchGrid& grid = searchGrid(sphere, map);
  std::vector<std::uint8_t>& state = grid.state;
  const auto padded = [n, w](int id) { return (id / n + 1) * w + id % n + 1; };
  const int start = padded(from), goal = padded(to);
  // An end outside the sphere counts as hidden (for this search only).
  const std::uint8_t startState = state[start], goalState = state[goal];
  if (state[start] == 0) state[start] = 1;
  if (state[goal] == 0) state[goal] = 1;
  // Step costs by (state here, state there, diagonal).
  const double alpha = 4.0 * n * n;
  double step[3][3][2] = {};
  for (int a = 1; a <= 2; ++a)
    for (int b = 1; b <= 2; ++b)
      for (int d = 0; d < 2; ++d) {
        const double u = 0.5 * ((a == 2 ? 1.0 : 0.0) + (b == 2 ? 1.0 : 0.0));
        step[a][b][d] = (d ? std::numbers::sqrt2 : 1.0) * (1.0 + alpha * (1.0 - u));
      }
  // Around the pixel, diagonals at even k.
  const int offsets[8] = {-w - 1, -w, -w + 1, 1, w + 1, w, w - 1, -1};
  // The heuristic: the octile distance (the exact 8-connected length on a free grid) plus a
  // lower bound of the hidden cost. Leaving a non-visible pixel x costs at least
  // α·b(D(x)), D(x) the octile distance to the nearest visible pixel (of the map, walls
  // ignored) and b(D) = max(D/2, D − √2/2): the steps up to the first visible pixel are
  // hidden except the last, which is half hidden. Entering a non-visible goal costs the
  // same at the goal's end. A path from a non-visible pixel either reaches a visible pixel
  // (≥ B(x) + B(goal)) or stays hidden (≥ α·octile). Both terms change by at most a
  // step's cost between neighbours, so the heuristic is admissible and consistent and the
  // search finds the same cost as with the Euclidean distance, expanding far fewer pixels
  // where the hidden cost dominates. The bounds are scaled by 1 − 10⁻⁹ against rounding
  // only: α ≈ 4n² turns any looser scale into pixels of slack, and the search then
  // expands whole visible regions before it pays the hidden cost to the goal.
  constexpr double kSafe = 1.0 - 1e-9;
  const std::vector<double>& distance = grid.distance;
  const auto octile = [](int dx, int dy) {
    dx = std::abs(dx), dy = std::abs(dy);
    return std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
  };
  const auto bound = [&](int id) {
    if (state[id] == 2) return 0.0;
    const double d = distance[id];
    return kSafe * alpha * std::max(0.5 * d, d - 0.5 * std::numbers::sqrt2);
  };
  // Per-search buffers by generation stamps (no clearing): a pixel's cost and parent are
  // valid if it was reached in this search, and it is closed if closed in this search.
  const std::size_t cells = state.size();
  if (_reached.size() != cells || _generation >= 0xFFFFFFFEu) {
    _reached.assign(cells, 0);
    _closedIn.assign(cells, 0);
    _cost.resize(cells);
    _estimate.resize(cells);
    _parent.resize(cells);
    _column.resize(cells);
    _row.resize(cells);
    for (std::size_t i = 0; i < cells; ++i)
      _column[i] = static_cast<std::int16_t>(i % w), _row[i] = static_cast<std::int16_t>(i / w);
    _generation = 0;
  }
  const int ex = goal % w, ey = goal / w;
  const double goalBound = bound(goal);
  const auto h = [&](int id) {
    const double length = octile(ex - _column[id], ey - _row[id]);
    if (state[id] == 2) return length + goalBound;
    return length + std::min(kSafe * alpha * length, bound(id) + goalBound);
  };
  const std::uint32_t generation = ++_generation;
  // h is computed once per pixel and search (a pixel may be reached several times).
  const auto reach = [&](int id, double cost, int parent) {
    if (_reached[id] != generation) _estimate[id] = h(id);
    _reached[id] = generation;
    _cost[id] = cost;
    _parent[id] = parent;
    _open.push_back({cost + _estimate[id], cost, id});
    std::push_heap(_open.begin(), _open.end(), Later{});
  };
  _open.clear();
  reach(start, 0.0, -1);
  while (!_open.empty()) {
    std::pop_heap(_open.begin(), _open.end(), Later{});
    const int current = _open.back().id;
    _open.pop_back();
    if (_closedIn[current] == generation) continue;
    _closedIn[current] = generation;
    if (current == goal) break;
    const int here = state[current];
    for (int k = 0; k < 8; ++k) {
      const int id = current + offsets[k];
      const int there = state[id];
      if (there == 0 || _closedIn[id] == generation) continue;
      const double candidate =
          _cost[current] + step[here][there][k & 1 ? 0 : 1];  // even k: diagonal
      if (_reached[id] != generation || candidate < _cost[id]) reach(id, candidate, current);
    }
  }
  std::vector<int> path;
  if (_closedIn[goal] == generation)
    for (int c = goal; c >= 0; c = _parent[c]) path.push_back((c / w - 1) * n + c % w - 1);
  std::reverse(path.begin(), path.end());
  state[start] = startState;
  state[goal] = goalState;
  _statistics.searchMs += nowMs() - t0;
  return _routes.emplace(key, std::move(path)).first->second;
}

// The map padded by a wall ring (no bounds tests): 0 wall (outside the sphere), 1 hidden,
// 2 visible, in row-major order; and the octile distance of every padded pixel to the
// nearest visible pixel (two raster passes of the 3×3 chamfer mask with weights 1 and √2
// give the exact 8-connected distances on a grid without obstacles). Built on the
// sphere's first search and kept with its map.
PathRefiner::SearchGrid& PathRefiner::searchGrid(std::uint32_t sphere, const OcclusionMap& map) {
  SearchGrid& grid = _searchGrids[sphere];
  if (!grid.state.empty()) return grid;
  const int n = map.size(), w = n + 2;
  const std::uint8_t* pixels = map.pixels().data();
  grid.state.assign(static_cast<std::size_t>(w) * w, 0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::uint8_t p = pixels[y * n + x];
      grid.state[(y + 1) * w + x + 1] = p == OcclusionMap::Visible  ? 2
                                        : p == OcclusionMap::Hidden ? 1
                                                                    : 0;
    }
  const double inf = std::numeric_limits<double>::infinity();
  const double diagonal = std::numbers::sqrt2;
  std::vector<double>& d = grid.distance;
  d.assign(grid.state.size(), inf);
  for (std::size_t i = 0; i < grid.state.size(); ++i)
    if (grid.state[i] == 2) d[i] = 0.0;
  // Only the map's pixels (the wall ring is never searched from): the octile distance
  // within the map's square equals the one on an unbounded grid (a square is convex).
  for (int y = 1; y < w - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const int i = y * w + x;
      d[i] = std::min(
          {d[i], d[i - 1] + 1.0, d[i - w] + 1.0, d[i - w - 1] + diagonal, d[i - w + 1] + diagonal});
    }
  for (int y = w - 2; y >= 1; --y)
    for (int x = w - 2; x >= 1; --x) {
      const int i = y * w + x;
      d[i] = std::min(
          {d[i], d[i + 1] + 1.0, d[i + w] + 1.0, d[i + w + 1] + diagonal, d[i + w - 1] + diagonal});
    }
  return grid;
}

bool PathRefiner::straightVisible(std::uint32_t sphere, const OcclusionMapView& view,
                                  const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const int n = view.size;
  const auto cached = _maps.find(sphere);
  const OcclusionMap* map = cached != _maps.end() && cached->second ? &*cached->second : nullptr;
  std::vector<std::uint8_t>* probes = nullptr;
  const auto visible = [&](int x, int y) {
    if (map) return map->at(x, y) == OcclusionMap::Visible;
    if (!probes) {
      probes = &_probes[sphere];
      if (probes->empty()) probes->assign(static_cast<std::size_t>(n) * n, kUnknown);
    }
    std::uint8_t& p = (*probes)[static_cast<std::size_t>(y) * n + x];
    if (p == kUnknown) {
      const std::optional<OcclusionMap::Pixel> classified = _source.pixel(view, x, y);
      if (!classified) {
        // A source of whole maps only: decide on the map (the A* needs it anyway).
        map = this->map(sphere);
        return map && map->at(x, y) == OcclusionMap::Visible;
      }
      p = *classified;
    }
    return p == OcclusionMap::Visible;
  };
  // The pixels the segment crosses (2D grid traversal), clamped into the map.
  const auto clampCoordinate = [n](float v) {
    return std::clamp(v, 0.0f, std::nextafter(static_cast<float>(n), 0.0f));
  };
  const Eigen::Vector2f from(clampCoordinate(a.x()), clampCoordinate(a.y()));
  const Eigen::Vector2f to(clampCoordinate(b.x()), clampCoordinate(b.y()));
  int x = static_cast<int>(from.x()), y = static_cast<int>(from.y());
  const int endX = static_cast<int>(to.x()), endY = static_cast<int>(to.y());
  const Eigen::Vector2f d = to - from;
  const int stepX = d.x() > 0 ? 1 : -1, stepY = d.y() > 0 ? 1 : -1;
  const float inf = std::numeric_limits<float>::infinity();
  const float deltaX = d.x() != 0.0f ? std::abs(1.0f / d.x()) : inf;
  const float deltaY = d.y() != 0.0f ? std::abs(1.0f / d.y()) : inf;
  float nextX = d.x() != 0.0f ? ((stepX > 0 ? x + 1 - from.x() : from.x() - x) * deltaX) : inf;
  float nextY = d.y() != 0.0f ? ((stepY > 0 ? y + 1 - from.y() : from.y() - y) * deltaY) : inf;
  for (int guard = 0; guard < 4 * n; ++guard) {
    if (!visible(x, y)) return false;
    if (x == endX && y == endY) return true;
    // At a corner both neighbours count (the segment may touch either).
    if (std::abs(nextX - nextY) < 1e-6f) {
      if (!visible(std::clamp(x + stepX, 0, n - 1), y) ||
          !visible(x, std::clamp(y + stepY, 0, n - 1)))
        return false;
      x += stepX, y += stepY, nextX += deltaX, nextY += deltaY;
    } else if (nextX < nextY) {
      x += stepX, nextX += deltaX;
    } else {
      y += stepY, nextY += deltaY;
    }
    if (x < 0 || y < 0 || x >= n || y >= n) return false;
  }
  return false;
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
  // Ends in one pixel: the 2D path is that pixel, nothing to refine (and no map needed).
  const auto around = OcclusionMapView::around(_focus, _spheres.spheres()[sphereIndex], _mapSize);
  if (!around) return;
  const int n = around->size;
  const Eigen::Vector2f s2 = around->project(entry.position), e2 = around->project(exit.position);
  const Pixel s = clampedPixel(s2, n);
  const Pixel e = clampedPixel(e2, n);
  if (s.x == e.x && s.y == e.y) return;
  // Timed as a whole (single probes are too short to time).
  const double t0 = nowMs();
  const bool straight = straightVisible(sphereIndex, *around, s2, e2);
  _statistics.probeMs += nowMs() - t0;
  if (straight) {
    ++_statistics.straightStretches;
    return;
  }
  const OcclusionMap* map = this->map(sphereIndex);
  if (!map) return;
  const OcclusionMapView& view = map->view();
  const std::vector<int>& ids = route(sphereIndex, *map, s.y * n + s.x, e.y * n + e.x);
  if (ids.size() < 2) return;
  std::vector<Pixel> pixels(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) pixels[k] = {ids[k] % n, ids[k] / n};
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
    const Eigen::Vector3f towardPrevious = closestPointOnSegment(previous, a, b);
    const Eigen::Vector3f towardExit = closestPointOnSegment(exit.position, a, b);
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
