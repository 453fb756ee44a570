#include "camctl/planning/VisibilityEstimator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace camctl {
namespace {

std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitMix64(state) >> 11) * 0x1.0p-53;
}

// Kronecker sequence in 4D: alpha_k = phi^-k with phi the positive root of x^5 = x + 1,
// the d = 4 generalisation of the golden ratio (low discrepancy for every prefix).
constexpr double kPhi4 = 1.1673039782614187;
constexpr double kAlpha[4] = {1.0 / kPhi4, 1.0 / (kPhi4 * kPhi4), 1.0 / (kPhi4 * kPhi4 * kPhi4),
                              1.0 / (kPhi4 * kPhi4 * kPhi4 * kPhi4)};

// Two unit vectors completing `axis` to an orthonormal frame.
void frame(const Eigen::Vector3f& axis, Eigen::Vector3f& e1, Eigen::Vector3f& e2) {
  const Eigen::Vector3f helper =
      std::abs(axis.x()) < 0.6f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  e1 = axis.cross(helper).normalized();
  e2 = axis.cross(e1);
}

// Area-uniform point on the hemisphere of `s` around `axis`: the height z along the axis
// is uniform in [0, 1] (Archimedes' hat-box theorem), the azimuth (cos, sin) uniform.
Eigen::Vector3f hemispherePoint(const Sphere& s, const Eigen::Vector3f& axis,
                                const Eigen::Vector3f& e1, const Eigen::Vector3f& e2, double z,
                                double cosPhi, double sinPhi) {
  const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
  const Eigen::Vector3f dir = static_cast<float>(z) * axis +
                              static_cast<float>(ring * cosPhi) * e1 +
                              static_cast<float>(ring * sinPhi) * e2;
  return s.center + s.radius * dir;
}

// cos and sin of 2π·(shift + n·alpha), n = 0, 1, ...: the azimuths of the Kronecker
// samples by complex rotation (the fractional part does not change the angle).
class Azimuth {
 public:
  Azimuth(double shift, double alpha)
      : _c(std::cos(2.0 * std::numbers::pi * shift)),
        _s(std::sin(2.0 * std::numbers::pi * shift)),
        _stepC(std::cos(2.0 * std::numbers::pi * alpha)),
        _stepS(std::sin(2.0 * std::numbers::pi * alpha)) {}
  double cos() const { return _c; }
  double sin() const { return _s; }
  void next() {
    const double c = _c * _stepC - _s * _stepS;
    _s = _s * _stepC + _c * _stepS;
    _c = c;
  }

 private:
  double _c, _s, _stepC, _stepS;
};

}  // namespace

VisibilityEstimator::VisibilityEstimator(const CollisionScene& scene, const OccupancyGrid* grid)
    : _scene(scene), _grid(grid && grid->cellCount() > 0 ? grid : nullptr) {}

std::uint64_t VisibilityEstimator::pairSeed(std::uint64_t seed, std::uint32_t i, std::uint32_t j) {
  if (i > j) std::swap(i, j);
  std::uint64_t state = seed ^ 0x5DEECE66Dull;
  splitMix64(state);
  state ^= (static_cast<std::uint64_t>(i) << 32) | j;
  return splitMix64(state);
}

bool VisibilityEstimator::blocked(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                  std::uint32_t* bulletQueries) const {
  std::uint32_t queries = 0;
  bool hit = false;
  if (_grid && _grid->hasTriangleLists()) {
    // Exact test against the triangles of the occupied cells along the segment.
    const std::optional<bool> grid = _grid->anyHit(from, to);
    if (grid) {
      hit = *grid;
    } else {
      queries = 1;
      hit = _scene.anyHit(from, to);
    }
  } else if (_grid) {
    // Bullet on each stretch of consecutive occupied cells, front to back, padded by a few
    // dilation widths so a hit on a stretch's boundary is not lost.
    const Eigen::Vector3f d = to - from;
    const float length = d.norm();
    const float pad =
        length > 0.0f ? 4.0f * OccupancyGrid::kDilation * _grid->cellSize() / length : 0.0f;
    bool inRun = false;
    float runStart = 0.0f, runEnd = 0.0f;
    auto flush = [&] {
      ++queries;
      const float a = std::max(0.0f, runStart - pad), b = std::min(1.0f, runEnd + pad);
      return _scene.anyHit(from + a * d, from + b * d);
    };
    const auto result = _grid->traverse(from, to, [&](std::size_t, float t0, float t1) {
      if (inRun && t0 <= runEnd + pad) {
        runEnd = t1;
        return false;
      }
      if (inRun && flush()) return true;
      inRun = true;
      runStart = t0;
      runEnd = t1;
      return false;
    });
    if (result == OccupancyGrid::Traversal::Stopped) {
      hit = true;
    } else if (result == OccupancyGrid::Traversal::Unbounded) {
      ++queries;
      hit = _scene.anyHit(from, to);
    } else if (inRun) {
      hit = flush();
    }
  } else {
    queries = 1;
    hit = _scene.anyHit(from, to);
  }
  if (bulletQueries) *bulletQueries += queries;
  return hit;
}

namespace {

// The segments of one pair, in order: sample n of the shifted Kronecker sequence gives
// (height, azimuth) on the hemisphere of a facing b and on the hemisphere of b facing a.
class PairSegments {
 public:
  PairSegments(const Sphere& a, const Sphere& b, std::uint64_t pairSeed)
      : _a(a), _b(b), _azimuthA(0.0, 0.0), _azimuthB(0.0, 0.0) {
    _axis = b.center - a.center;
    const float distance = _axis.norm();
    _axis = distance > 0.0f ? Eigen::Vector3f(_axis / distance) : Eigen::Vector3f::UnitZ();
    frame(_axis, _e1, _e2);
    std::uint64_t state = pairSeed;
    for (double& s : _shift) s = uniform01(state);
    _azimuthA = Azimuth(_shift[1], kAlpha[1]);
    _azimuthB = Azimuth(_shift[3], kAlpha[3]);
  }

  // The next segment (call in order n = 0, 1, ...).
  Ray next() {
    double height[2];
    for (int k = 0; k < 2; ++k) {
      const double x = _shift[2 * k] + _n * kAlpha[2 * k];
      height[k] = x - std::floor(x);
    }
    Ray ray;
    ray.from = hemispherePoint(_a, _axis, _e1, _e2, height[0], _azimuthA.cos(), _azimuthA.sin());
    // The opposing hemisphere of b faces a: its axis is -axis (frame e1, -e2 keeps it
    // right-handed).
    ray.to = hemispherePoint(_b, -_axis, _e1, -_e2, height[1], _azimuthB.cos(), _azimuthB.sin());
    ++_n;
    _azimuthA.next();
    _azimuthB.next();
    return ray;
  }

 private:
  const Sphere& _a;
  const Sphere& _b;
  Eigen::Vector3f _axis, _e1, _e2;
  double _shift[4];
  Azimuth _azimuthA, _azimuthB;
  std::uint32_t _n = 0;
};

}  // namespace

std::vector<Ray> VisibilityEstimator::segments(const Sphere& a, const Sphere& b, std::uint32_t rays,
                                               std::uint64_t pairSeed) {
  PairSegments sampler(a, b, pairSeed);
  std::vector<Ray> out(rays);
  for (Ray& ray : out) ray = sampler.next();
  return out;
}

VisibilitySample VisibilityEstimator::estimate(const Sphere& a, const Sphere& b, std::uint32_t rays,
                                               std::uint32_t earlyOutRays,
                                               std::uint64_t pairSeed) const {
  VisibilitySample sample;
  PairSegments sampler(a, b, pairSeed);
  for (std::uint32_t n = 0; n < rays; ++n) {
    const Ray ray = sampler.next();
    std::uint32_t queries = 0;
    const bool hit = blocked(ray.from, ray.to, &queries);
    ++sample.rays;
    if (!hit) ++sample.unblocked;
    if (queries == 0) ++sample.withoutBullet;
    sample.bulletQueries += queries;
    if (earlyOutRays > 0 && sample.rays == earlyOutRays &&
        (sample.unblocked == 0 || sample.unblocked == sample.rays))
      break;
  }
  return sample;
}

}  // namespace camctl
