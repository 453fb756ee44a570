#include "camctl/geometry/Shapes.h"

#include <cmath>
#include <numbers>

namespace camctl {

void addQuad(TriangleSoup& soup, const Eigen::Vector3f& c, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v) {
  const Eigen::Vector3f a = c - u - v, b = c + u - v, d = c + u + v, e = c - u + v;
  soup.addTriangle(a, b, d);
  soup.addTriangle(a, d, e);
}

void addBox(TriangleSoup& soup, const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  const Eigen::Vector3f c = 0.5f * (min + max), h = 0.5f * (max - min);
  const Eigen::Vector3f x(h.x(), 0, 0), y(0, h.y(), 0), z(0, 0, h.z());
  addQuad(soup, c + x, y, z);
  addQuad(soup, c - x, z, y);
  addQuad(soup, c + y, z, x);
  addQuad(soup, c - y, x, z);
  addQuad(soup, c + z, x, y);
  addQuad(soup, c - z, y, x);
}

void addSphere(TriangleSoup& soup, const Eigen::Vector3f& center, float radius, int slices,
               int stacks) {
  auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * j / stacks;        // from +z down
    const double phi = 2.0 * std::numbers::pi * i / slices;
    return Eigen::Vector3f(center + radius * Eigen::Vector3f(std::sin(theta) * std::cos(phi),
                                                             std::sin(theta) * std::sin(phi),
                                                             std::cos(theta)));
  };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      soup.addTriangle(point(i, j), point(i, j + 1), point(i + 1, j + 1));
      soup.addTriangle(point(i, j), point(i + 1, j + 1), point(i + 1, j));
    }
}

}  // namespace camctl
