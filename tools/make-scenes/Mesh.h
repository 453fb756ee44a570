#pragma once
// Shared mesh helpers of camctl-make-scenes. A Mesh gathers all triangles of one material
// into one indexed vertex array, so e.g. every facade of a colour in the town becomes one
// osg::Geometry (small files, few draw calls). The shape functions add closed solids with
// counter-clockwise (outward) winding and per-vertex normals, ready for OSG's headlight.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <osg/Geometry>
#include <osg/Group>
#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>

namespace camctl::scenes {

class Mesh {
 public:
  // A colour with alpha < 1 makes the mesh blended (drawn in the transparent bin).
  Mesh(std::string name, const osg::Vec4& color);

  // Positions are rounded to millimetres, normals and colours to 1e-3: the ascii files stay
  // short, and identical even where two libm's differ in the last bit of a sine.
  unsigned addVertex(const osg::Vec3& position, const osg::Vec3& normal);
  // Per-vertex colour instead of the mesh colour (use for all vertices or none).
  unsigned addVertex(const osg::Vec3& position, const osg::Vec3& normal, const osg::Vec4& color);
  // Vertices counter-clockwise as seen from outside.
  void addTriangle(unsigned a, unsigned b, unsigned c);
  void addQuad(unsigned a, unsigned b, unsigned c, unsigned d);

  std::size_t vertexCount() const { return _positions.size(); }
  std::size_t triangleCount() const { return _indices.size() / 3; }

  // One osg::Geometry: vertex, normal and colour arrays plus one DrawElements of triangles;
  // colours drive the lit material (ColorMode AMBIENT_AND_DIFFUSE).
  osg::ref_ptr<osg::Geometry> toGeometry() const;
  // Adds toGeometry() to `group` unless the mesh is empty.
  void addTo(osg::Group& group) const;

 private:
  std::string _name;
  osg::Vec4 _color;
  std::vector<osg::Vec3> _positions;
  std::vector<osg::Vec3> _normals;
  std::vector<osg::Vec4> _colors;
  std::vector<unsigned> _indices;
};

// The root group of a scene: named, with a light model whose ambient term keeps faces
// seen at grazing angles (alley walls, ground ahead) readable under OSG's headlight,
// which alone lights only what faces the camera.
osg::ref_ptr<osg::Group> sceneRoot(const std::string& name);

// Right prism over a convex planar polygon (either orientation) swept by `extrusion`.
void addPrism(Mesh& mesh, std::span<const osg::Vec3> polygon, const osg::Vec3& extrusion);
// Axis-aligned box, 24 vertices (flat faces), 12 triangles.
void addBox(Mesh& mesh, const osg::Vec3& min, const osg::Vec3& max);

// Solid of revolution about the vertical axis through `base`: profile points are (radius,
// height above base), ordered so the solid lies to their left (e.g. up the outside from
// the bottom centre to the top centre). Endpoints on the axis close the solid; a profile
// that starts where it ends (a ring) is closed too. Bends sharper than 45° stay creased.
void addLathe(Mesh& mesh, const osg::Vec3& base, std::span<const osg::Vec2> profile, int segments);
void addCylinder(Mesh& mesh, const osg::Vec3& base, float radius, float height, int segments);
void addCone(Mesh& mesh, const osg::Vec3& base, float radius, float height, int segments);
void addSphere(Mesh& mesh, const osg::Vec3& center, float radius, int segments, int stacks);
// Thick-walled open cylinder (a well, a pipe) standing on `base`.
void addRing(Mesh& mesh, const osg::Vec3& base, float innerRadius, float outerRadius, float height,
             int segments);

// Tube swept along a smooth polyline with a radius per point; both ends capped.
void addTube(Mesh& mesh, std::span<const osg::Vec3> path, std::span<const float> radii, int sides);

}  // namespace camctl::scenes
