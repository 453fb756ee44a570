#include "camctl/geometry/TriangleSoup.h"

#include <cstring>

namespace camctl {

bool TriangleSoup::addTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                               const Eigen::Vector3f& c) {
  if (!a.allFinite() || !b.allFinite() || !c.allFinite()) return false;
  if ((b - a).cross(c - a).squaredNorm() <= 0.0f) return false;
  const int base = static_cast<int>(_vertices.size());
  for (const auto* v : {&a, &b, &c}) {
    _vertices.push_back(*v);
    _bounds.extend(*v);
  }
  _indices.push_back({base, base + 1, base + 2});
  return true;
}

void TriangleSoup::append(const TriangleSoup& other) {
  for (std::size_t i = 0; i < other.triangleCount(); ++i) {
    const Triangle t = other.triangle(i);
    addTriangle(t[0], t[1], t[2]);
  }
}

TriangleSoup::Triangle TriangleSoup::triangle(std::size_t i) const {
  const auto& idx = _indices[i];
  return {_vertices[idx[0]], _vertices[idx[1]], _vertices[idx[2]]};
}

float TriangleSoup::area() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < triangleCount(); ++i) {
    const Triangle t = triangle(i);
    sum += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  }
  return static_cast<float>(sum);
}

std::uint64_t TriangleSoup::fingerprint() const {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a offset basis
  for (std::size_t i = 0; i < triangleCount(); ++i) {
    for (const Eigen::Vector3f& v : triangle(i)) {
      unsigned char bytes[sizeof(float) * 3];
      std::memcpy(bytes, v.data(), sizeof(bytes));
      for (unsigned char byte : bytes) {
        hash ^= byte;
        hash *= 1099511628211ull;  // FNV-1a prime
      }
    }
  }
  return hash;
}

}  // namespace camctl
