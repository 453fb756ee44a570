#include "Mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <osg/BlendFunc>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/PrimitiveSet>
#include <osg/StateSet>

namespace camctl::scenes {
namespace {

// Rounds to a multiple of `step`; "+ 0.0f" turns -0 into 0 so it prints as "0".
float quantize(float v, double step) {
  return static_cast<float>(std::round(static_cast<double>(v) / step) * step) + 0.0f;
}
osg::Vec3 quantize(const osg::Vec3& v, double step) {
  return {quantize(v.x(), step), quantize(v.y(), step), quantize(v.z(), step)};
}
osg::Vec4 quantize(const osg::Vec4& v, double step) {
  return {quantize(v.x(), step), quantize(v.y(), step), quantize(v.z(), step),
          quantize(v.w(), step)};
}

osg::Vec3 normalized(osg::Vec3 v) {
  v.normalize();
  return v;
}
osg::Vec2 normalized(osg::Vec2 v) {
  v.normalize();
  return v;
}

// Adjacent profile segments whose normals differ by less than this angle share a vertex
// ring with the averaged normal (smooth shading); sharper bends get two rings (a crease).
const float kSmoothCos = std::cos(static_cast<float>(std::numbers::pi / 4.0));

}  // namespace

Mesh::Mesh(std::string name, const osg::Vec4& color)
    : _name(std::move(name)), _color(quantize(color, 1e-3)) {}

unsigned Mesh::addVertex(const osg::Vec3& position, const osg::Vec3& normal) {
  _positions.push_back(quantize(position, 1e-3));
  _normals.push_back(quantize(normalized(normal), 1e-3));
  return static_cast<unsigned>(_positions.size() - 1);
}

unsigned Mesh::addVertex(const osg::Vec3& position, const osg::Vec3& normal,
                         const osg::Vec4& color) {
  _colors.push_back(quantize(color, 1e-3));
  return addVertex(position, normal);
}

void Mesh::addTriangle(unsigned a, unsigned b, unsigned c) {
  _indices.insert(_indices.end(), {a, b, c});
}

void Mesh::addQuad(unsigned a, unsigned b, unsigned c, unsigned d) {
  addTriangle(a, b, c);
  addTriangle(a, c, d);
}

osg::ref_ptr<osg::Geometry> Mesh::toGeometry() const {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setName(_name);
  geometry->setVertexArray(new osg::Vec3Array(_positions.begin(), _positions.end()));
  geometry->setNormalArray(new osg::Vec3Array(_normals.begin(), _normals.end()),
                           osg::Array::BIND_PER_VERTEX);
  if (_colors.size() == _positions.size())
    geometry->setColorArray(new osg::Vec4Array(_colors.begin(), _colors.end()),
                            osg::Array::BIND_PER_VERTEX);
  else
    geometry->setColorArray(new osg::Vec4Array(1, &_color), osg::Array::BIND_OVERALL);
  // 16-bit indices where they suffice: half the memory on the GPU.
  if (_positions.size() <= 65536)
    geometry->addPrimitiveSet(
        new osg::DrawElementsUShort(GL_TRIANGLES, _indices.begin(), _indices.end()));
  else
    geometry->addPrimitiveSet(
        new osg::DrawElementsUInt(GL_TRIANGLES, _indices.begin(), _indices.end()));

  // The colour array feeds ambient and diffuse, so the same file looks right lit (OSG's
  // headlight) and unlit; a little specular keeps flat walls from looking like paper.
  osg::StateSet* state = geometry->getOrCreateStateSet();
  auto* material = new osg::Material;
  material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
  material->setShininess(osg::Material::FRONT_AND_BACK, 16.0f);
  state->setAttributeAndModes(material);
  if (_color.w() < 1.0f) {
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  }
  return geometry;
}

void Mesh::addTo(osg::Group& group) const {
  if (!_indices.empty()) group.addChild(toGeometry());
}

osg::ref_ptr<osg::Group> sceneRoot(const std::string& name) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName(name);
  auto* lightModel = new osg::LightModel;
  lightModel->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.35f, 1.0f));
  root->getOrCreateStateSet()->setAttributeAndModes(lightModel);
  return root;
}

void addPrism(Mesh& mesh, std::span<const osg::Vec3> polygon, const osg::Vec3& extrusion) {
  const std::size_t n = polygon.size();
  // Newell's normal; walk the polygon counter-clockwise about the extrusion direction.
  osg::Vec3 normal;
  for (std::size_t i = 0; i < n; ++i) normal += polygon[i] ^ polygon[(i + 1) % n];
  const bool reversed = normal * extrusion < 0.0f;
  auto corner = [&](std::size_t i) { return polygon[reversed ? n - 1 - i : i]; };
  normal = normalized(reversed ? -normal : normal);

  const unsigned bottom = static_cast<unsigned>(mesh.vertexCount());
  for (std::size_t i = 0; i < n; ++i) mesh.addVertex(corner(i), -normal);
  for (std::size_t i = 1; i + 1 < n; ++i)
    mesh.addTriangle(bottom, bottom + static_cast<unsigned>(i + 1),
                     bottom + static_cast<unsigned>(i));
  const unsigned top = static_cast<unsigned>(mesh.vertexCount());
  for (std::size_t i = 0; i < n; ++i) mesh.addVertex(corner(i) + extrusion, normal);
  for (std::size_t i = 1; i + 1 < n; ++i)
    mesh.addTriangle(top, top + static_cast<unsigned>(i), top + static_cast<unsigned>(i + 1));
  for (std::size_t i = 0; i < n; ++i) {
    const osg::Vec3 a = corner(i), b = corner((i + 1) % n);
    const osg::Vec3 side = (b - a) ^ extrusion;
    const unsigned first = mesh.addVertex(a, side);
    mesh.addVertex(b, side);
    mesh.addVertex(b + extrusion, side);
    mesh.addVertex(a + extrusion, side);
    mesh.addQuad(first, first + 1, first + 2, first + 3);
  }
}

void addBox(Mesh& mesh, const osg::Vec3& min, const osg::Vec3& max) {
  const osg::Vec3 footprint[] = {
      {min.x(), min.y(), min.z()},
      {max.x(), min.y(), min.z()},
      {max.x(), max.y(), min.z()},
      {min.x(), max.y(), min.z()},
  };
  addPrism(mesh, footprint, osg::Vec3(0.0f, 0.0f, max.z() - min.z()));
}

void addLathe(Mesh& mesh, const osg::Vec3& base, std::span<const osg::Vec2> profile, int segments) {
  const std::size_t n = profile.size();
  // Outward normal of each profile segment: its direction turned clockwise.
  std::vector<osg::Vec2> segmentNormal(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const osg::Vec2 d = profile[i + 1] - profile[i];
    segmentNormal[i] = normalized(osg::Vec2(d.y(), -d.x()));
  }
  // At an axis endpoint a mostly vertical normal is made exactly vertical: the surface is
  // smooth there (a sphere's pole, a flat cap), the facet normal is only an approximation.
  auto endNormal = [](const osg::Vec2& point, const osg::Vec2& normal) {
    if (point.x() <= 0.0f && std::abs(normal.y()) >= 0.5f)
      return osg::Vec2(0.0f, normal.y() > 0.0f ? 1.0f : -1.0f);
    return normal;
  };

  // One ring of vertices per profile point, two at creases; segment i runs from ring
  // start[i] to ring end[i].
  struct Ring {
    osg::Vec2 point, normal;
  };
  std::vector<Ring> rings;
  std::vector<std::size_t> start(n - 1), end(n - 1);
  for (std::size_t j = 0; j < n; ++j) {
    const bool in = j > 0, out = j + 1 < n;
    if (in && out && segmentNormal[j - 1] * segmentNormal[j] >= kSmoothCos) {
      rings.push_back({profile[j], normalized(segmentNormal[j - 1] + segmentNormal[j])});
      end[j - 1] = start[j] = rings.size() - 1;
      continue;
    }
    if (in) {
      rings.push_back({profile[j], endNormal(profile[j], segmentNormal[j - 1])});
      end[j - 1] = rings.size() - 1;
    }
    if (out) {
      rings.push_back({profile[j], endNormal(profile[j], segmentNormal[j])});
      start[j] = rings.size() - 1;
    }
  }

  std::vector<float> cosines(segments), sines(segments);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    cosines[k] = static_cast<float>(std::cos(angle));
    sines[k] = static_cast<float>(std::sin(angle));
  }
  const unsigned first = static_cast<unsigned>(mesh.vertexCount());
  for (const Ring& ring : rings)
    for (int k = 0; k < segments; ++k) {
      const float r = ring.point.x(), nr = ring.normal.x();
      mesh.addVertex(base + osg::Vec3(r * cosines[k], r * sines[k], ring.point.y()),
                     osg::Vec3(nr * cosines[k], nr * sines[k], ring.normal.y()));
    }
  auto vertex = [&](std::size_t ring, int k) {
    return first + static_cast<unsigned>(ring * segments + k % segments);
  };
  // Quads between consecutive rings; at the axis one of their triangles collapses.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const bool startOnAxis = profile[i].x() <= 0.0f, endOnAxis = profile[i + 1].x() <= 0.0f;
    for (int k = 0; k < segments; ++k) {
      const unsigned a = vertex(start[i], k), b = vertex(start[i], k + 1);
      const unsigned c = vertex(end[i], k + 1), d = vertex(end[i], k);
      if (!startOnAxis) mesh.addTriangle(a, b, c);
      if (!endOnAxis) mesh.addTriangle(a, c, d);
    }
  }
}

void addCylinder(Mesh& mesh, const osg::Vec3& base, float radius, float height, int segments) {
  const osg::Vec2 profile[] = {{0, 0}, {radius, 0}, {radius, height}, {0, height}};
  addLathe(mesh, base, profile, segments);
}

void addCone(Mesh& mesh, const osg::Vec3& base, float radius, float height, int segments) {
  const osg::Vec2 profile[] = {{0, 0}, {radius, 0}, {0, height}};
  addLathe(mesh, base, profile, segments);
}

void addSphere(Mesh& mesh, const osg::Vec3& center, float radius, int segments, int stacks) {
  std::vector<osg::Vec2> profile;
  for (int j = 0; j <= stacks; ++j) {
    const double polar = std::numbers::pi * j / stacks;  // from the south pole up
    profile.emplace_back(static_cast<float>(radius * std::sin(polar)),
                         static_cast<float>(-radius * std::cos(polar)));
  }
  profile.front().x() = profile.back().x() = 0.0f;  // exactly on the axis
  addLathe(mesh, center, profile, segments);
}

void addRing(Mesh& mesh, const osg::Vec3& base, float innerRadius, float outerRadius, float height,
             int segments) {
  const osg::Vec2 profile[] = {{innerRadius, 0},
                               {outerRadius, 0},
                               {outerRadius, height},
                               {innerRadius, height},
                               {innerRadius, 0}};
  addLathe(mesh, base, profile, segments);
}

void addTube(Mesh& mesh, std::span<const osg::Vec3> path, std::span<const float> radii, int sides) {
  const std::size_t n = path.size();
  std::vector<float> cosines(sides), sines(sides);
  for (int k = 0; k < sides; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / sides;
    cosines[k] = static_cast<float>(std::cos(angle));
    sines[k] = static_cast<float>(std::sin(angle));
  }
  // Parallel-transport frames: each ring's "normal" axis is the previous one with its
  // component along the new tangent removed, so the tube does not twist.
  auto tangent = [&](std::size_t i) {
    return normalized(path[std::min(i + 1, n - 1)] - path[i > 0 ? i - 1 : 0]);
  };
  const osg::Vec3 t0 = tangent(0);
  const osg::Vec3 helper = std::abs(t0.z()) < 0.9f ? osg::Vec3(0, 0, 1) : osg::Vec3(1, 0, 0);
  osg::Vec3 axisN = normalized(helper - t0 * (helper * t0));

  std::vector<std::array<osg::Vec3, 2>> frames(n);  // (N, B) per ring
  const unsigned first = static_cast<unsigned>(mesh.vertexCount());
  for (std::size_t i = 0; i < n; ++i) {
    const osg::Vec3 t = tangent(i);
    axisN = normalized(axisN - t * (axisN * t));
    const osg::Vec3 axisB = t ^ axisN;
    frames[i] = {axisN, axisB};
    for (int k = 0; k < sides; ++k) {
      const osg::Vec3 radial = axisN * cosines[k] + axisB * sines[k];
      mesh.addVertex(path[i] + radial * radii[i], radial);
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (int k = 0; k < sides; ++k) {
      const unsigned k1 = static_cast<unsigned>((k + 1) % sides);
      const unsigned a = first + static_cast<unsigned>(i * sides + k);
      const unsigned b = first + static_cast<unsigned>(i * sides) + k1;
      mesh.addQuad(a, b, b + static_cast<unsigned>(sides), a + static_cast<unsigned>(sides));
    }
  // Flat caps (own vertices: their normal is the tangent, not the radial direction).
  for (const std::size_t i : {std::size_t{0}, n - 1}) {
    const osg::Vec3 normal = i == 0 ? -tangent(0) : tangent(n - 1);
    const unsigned center = mesh.addVertex(path[i], normal);
    for (int k = 0; k < sides; ++k)
      mesh.addVertex(path[i] + (frames[i][0] * cosines[k] + frames[i][1] * sines[k]) * radii[i],
                     normal);
    for (int k = 0; k < sides; ++k) {
      const unsigned a = center + 1 + static_cast<unsigned>(k);
      const unsigned b = center + 1 + static_cast<unsigned>((k + 1) % sides);
      if (i == 0)
        mesh.addTriangle(center, b, a);
      else
        mesh.addTriangle(center, a, b);
    }
  }
}

}  // namespace camctl::scenes
