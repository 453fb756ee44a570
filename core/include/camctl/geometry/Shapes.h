#pragma once
// Analytic shapes as triangles: the exact-answer scenes of the tests and benchmarks.
#include <Eigen/Core>

#include "camctl/geometry/TriangleSoup.h"

namespace camctl {

// Axis-aligned box, 12 triangles, outward winding.
void addBox(TriangleSoup& soup, const Eigen::Vector3f& min, const Eigen::Vector3f& max);
// Rectangle centred at `center` spanned by the half-axes u and v (2 triangles, normal u×v).
void addQuad(TriangleSoup& soup, const Eigen::Vector3f& center, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v);
// UV sphere whose vertices lie on the sphere (the facets lie inside it).
void addSphere(TriangleSoup& soup, const Eigen::Vector3f& center, float radius, int slices = 32,
               int stacks = 16);

}  // namespace camctl
