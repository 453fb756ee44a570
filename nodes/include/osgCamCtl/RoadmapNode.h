#pragma once
// RoadmapNode: the visibility-aware roadmap of a level (thesis ch. 3 §2.1, Fig. 2) as an
// OSG node, so that it travels with the scene graph: built from a subgraph, read from a
// .camroadmap file through the osgdb_camroadmap plugin, or referenced from .osgt/.osgb
// scenes through its serializer. The run-time planner reads getRoadmap() (and getCollision(),
// the Bullet scene it was built from, for CPU occlusion maps).
//
//   osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap =
//       osgCamCtl::RoadmapNode::build(*level, camctl::RoadmapSettings{.cellSize = 1.0f});
//   roadmap->saveRoadmap("level.camroadmap");      // or osgDB::writeNodeFile(*roadmap, ...)
//   auto again = osgDB::readRefNodeFile("level.camroadmap");  // a RoadmapNode
//
// Visualization (default None: the node draws nothing in a normal scene): the spheres,
// the portals (overlap circles) and the graph edges, colored by the precomputed visibility
// p(S, S_f) of each sphere S from the focus sphere S_f, the sphere containing the focus
// point (ch. 3 Fig. 2/3): red = hidden (p = 0), yellow = half, green = visible (p = 1);
// grey without a focus. Portals take the mean of their two spheres' p, edges blend the
// colors of the portals they join. A highlighted path (e.g. the planner's) is drawn on
// top as a thick polyline. The geometry is built lazily (on the next update or cull
// traversal after a change, or by updateVisualization()) into internal drawables that are
// not scene children: one merged mesh (or line set) for all spheres, one GL_LINES
// geometry for all portal circles, one indexed GL_LINES geometry over the portal centres
// for all edges, and one line strip for the path. The setters may be called from another
// thread than the traversals (e.g. a planner thread setting the highlighted path): they
// and the rebuild share a mutex, and a rebuild replaces the drawables, never edits them.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/Vec3>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/TriangleSoup.h"
#include "camctl/planning/Roadmap.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapSettings.h"

namespace osgCamCtl {

class RoadmapNode : public osg::Group {
 public:
  // Bit mask of what the visualization draws.
  enum Visualization : unsigned int { None = 0, Spheres = 1, Portals = 2, Edges = 4, All = 7 };
  enum SphereStyle { Translucent, Wireframe };

  static constexpr float kDefaultSphereOpacity = 0.3f;
  static constexpr float kDefaultPathWidth = 4.0f;
  static osg::Vec4 defaultPathColor() { return {0.2f, 0.6f, 1.0f, 1.0f}; }

  RoadmapNode();
  explicit RoadmapNode(std::shared_ptr<const camctl::Roadmap> roadmap);
  // The roadmap, collision scene and settings are shared (the roadmap is immutable);
  // the visualization drawables are rebuilt for the copy.
  RoadmapNode(const RoadmapNode& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Node(osgCamCtl, RoadmapNode);

  // Builds the roadmap of `scene`'s triangles (osgCamCtl::SceneCollision, world
  // coordinates) with camctl::RoadmapBuilder; keeps the collision scene. Throws
  // camctl::Error for bad settings or a scene without triangles.
  static osg::ref_ptr<RoadmapNode> build(osg::Node& scene, const camctl::RoadmapSettings& settings,
                                         camctl::RoadmapBuilder::Progress progress = {});
  // The same from triangles: `collision` bounds the camera (steps 1–3 of ch. 3 §2.1),
  // `occluders` block the view (step 4), e.g. a game level whose invisible clip brushes
  // are solid and whose glass is not (levels/). getCollision() is the collision scene,
  // getOccluders() the occluder scene.
  static osg::ref_ptr<RoadmapNode> build(camctl::TriangleSoup collision,
                                         camctl::TriangleSoup occluders,
                                         const camctl::RoadmapSettings& settings,
                                         camctl::RoadmapBuilder::Progress progress = {});
  // The same from a collision scene already built (e.g. one camctl::RoadmapBudget has
  // measured); `occluders` null: the collision scene.
  static osg::ref_ptr<RoadmapNode> build(
      std::shared_ptr<const camctl::CollisionScene> collision,
      const camctl::RoadmapSettings& settings, camctl::RoadmapBuilder::Progress progress = {},
      std::shared_ptr<const camctl::CollisionScene> occluders = nullptr);
  // build() with the Δx camctl::RoadmapBudget chooses for about `spheres` spheres (the
  // settings' cellSize is ignored), the rule camctl-roadmap uses without --dx.
  static osg::ref_ptr<RoadmapNode> buildForSpheres(
      osg::Node& scene, const camctl::RoadmapSettings& settings,
      std::size_t spheres = camctl::RoadmapBudget::kDefaultSpheres,
      camctl::RoadmapBuilder::Progress progress = {});

  // --- the roadmap -----------------------------------------------------------------------
  const std::shared_ptr<const camctl::Roadmap>& getRoadmap() const { return _roadmap; }
  void setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap);
  // The .camroadmap file the roadmap was read from or saved to ("" if none). Scenes
  // written with the serializer keep this reference (the roadmap itself is not written
  // unless getEmbedRoadmap() is set).
  const std::string& getFileName() const { return _fileName; }
  void setFileName(const std::string& fileName) { _fileName = fileName; }
  // The collision scene the roadmap was built from (null if read from a file).
  const std::shared_ptr<const camctl::CollisionScene>& getCollision() const { return _collision; }
  void setCollision(std::shared_ptr<const camctl::CollisionScene> collision) {
    _collision = std::move(collision);
  }
  // The scene the visibility was computed against: a separate occluder scene given to
  // build(), else getCollision().
  std::shared_ptr<const camctl::CollisionScene> getOccluders() const {
    return _occluders ? _occluders : _collision;
  }
  void setOccluders(std::shared_ptr<const camctl::CollisionScene> occluders) {
    _occluders = std::move(occluders);
  }
  // For a roadmap read from a file: finds the part of `scene` it was built from (`scene`
  // itself, else a descendant, breadth first, at most kMaxCollisionDepth levels down and
  // kMaxCollisionCandidates subgraphs; roadmap nodes skipped) by the triangle fingerprint
  // of its build info, and keeps that part's collision scene. False if no part matches
  // (the node is left unchanged).
  bool attachCollision(const osg::Node& scene);
  static constexpr int kMaxCollisionDepth = 3;
  static constexpr int kMaxCollisionCandidates = 64;
  // Reads `path` (camctl::RoadmapFile) and sets roadmap and file name; with a collision
  // scene, also checks that the file was built for it. Throws camctl::Error (and keeps
  // the node unchanged) for a bad file.
  void loadRoadmap(const std::filesystem::path& path);
  // Writes the roadmap to `path` (atomically) and sets the file name. Throws
  // camctl::Error without a roadmap or if the file cannot be written.
  void saveRoadmap(const std::filesystem::path& path);
  // Serializer option: write the roadmap's bytes into .osgt/.osgb scenes (instead of only
  // the file reference).
  void setEmbedRoadmap(bool embed) { _embedRoadmap = embed; }
  bool getEmbedRoadmap() const { return _embedRoadmap; }

  // --- visualization settings ------------------------------------------------------------
  void setVisualization(unsigned int mask);  // Visualization bits
  unsigned int getVisualization() const { return _visualization; }
  // The point whose visibility colors the roadmap (e.g. the avatar the camera follows).
  void setFocus(const osg::Vec3& focus);
  void clearFocus();
  const std::optional<osg::Vec3>& getFocus() const { return _focus; }
  // Alpha of the spheres in [0, 1] (Translucent style; wireframe circles are opaque).
  void setSphereOpacity(float opacity);  // clamped to [0, 1]; NaN leaves it unchanged
  float getSphereOpacity() const { return _sphereOpacity; }
  // Translucent: lit, alpha-blended low-poly meshes. Wireframe: three great circles each.
  void setSphereStyle(SphereStyle style);
  SphereStyle getSphereStyle() const { return _sphereStyle; }
  // A polyline drawn on top of everything (no depth test), e.g. the planned path.
  void setHighlightedPath(std::vector<osg::Vec3> path);
  void clearHighlightedPath() { setHighlightedPath({}); }
  const std::vector<osg::Vec3>& getHighlightedPath() const { return _path; }
  void setPathWidth(float pixels);  // > 0
  float getPathWidth() const { return _pathWidth; }
  void setPathColor(const osg::Vec4& color);
  const osg::Vec4& getPathColor() const { return _pathColor; }

  // --- what the visualization shows ------------------------------------------------------
  // S_f: the sphere containing the focus (deepest), else the one whose surface is
  // nearest to it; nothing without a focus or a roadmap.
  std::optional<std::uint32_t> getFocusSphere() const;
  // p(S_i, S_f) for every sphere i (ch. 3 §2.1; 1 for S_f); empty without a focus sphere.
  std::vector<float> getFocusVisibility() const;
  // The color of visibility p: red (0) → yellow (0.5) → green (1), alpha 1.
  static osg::Vec4 visibilityColor(float p);
  static osg::Vec4 noFocusColor() { return {0.6f, 0.6f, 0.6f, 1.0f}; }

  // Builds the drawables now if a setting or the roadmap changed (traversals do it too).
  void updateVisualization();
  // The internal drawables (after updateVisualization(); null when not shown).
  osg::Geometry* getSphereGeometry() const { return _spheres.get(); }
  osg::Geometry* getPortalGeometry() const { return _portals.get(); }
  osg::Geometry* getEdgeGeometry() const { return _edges.get(); }
  osg::Geometry* getPathGeometry() const { return _pathGeometry.get(); }
  // Sphere mesh resolution of the Translucent style (an icosphere subdivided once) and
  // segments of each portal / wireframe circle.
  static constexpr int kSphereVertices = 42;
  static constexpr int kSphereTriangles = 80;
  static constexpr int kCircleSegments = 16;

  void traverse(osg::NodeVisitor& nv) override;
  void resizeGLObjectBuffers(unsigned int maxSize) override;
  void releaseGLObjects(osg::State* state = nullptr) const override;
  // The children's bound, plus the roadmap's spheres and the path while shown.
  osg::BoundingSphere computeBound() const override;

 protected:
  ~RoadmapNode() override;

 private:
  void markDirty();
  void rebuild();  // with _mutex held
  osg::ref_ptr<osg::Geometry> buildSpheres(const std::vector<osg::Vec4ub>& colors) const;
  osg::ref_ptr<osg::Geometry> buildPortals(const std::vector<osg::Vec4ub>& colors) const;
  osg::ref_ptr<osg::Geometry> buildEdges(const std::vector<osg::Vec4ub>& colors) const;
  osg::ref_ptr<osg::Geometry> buildPath() const;

  std::shared_ptr<const camctl::Roadmap> _roadmap;
  std::shared_ptr<const camctl::CollisionScene> _collision;
  std::shared_ptr<const camctl::CollisionScene> _occluders;  // null: _collision
  std::string _fileName;
  bool _embedRoadmap = false;

  unsigned int _visualization = None;
  std::optional<osg::Vec3> _focus;
  float _sphereOpacity = kDefaultSphereOpacity;
  SphereStyle _sphereStyle = Translucent;
  std::vector<osg::Vec3> _path;
  float _pathWidth = kDefaultPathWidth;
  osg::Vec4 _pathColor = defaultPathColor();

  // Visualization state: rebuilt as a whole (new objects, never edited in place) when
  // _dirty, so a draw still using the previous drawables is unaffected.
  mutable std::mutex _mutex;
  std::atomic<bool> _dirty{true};
  osg::ref_ptr<osg::Geode> _visual;
  osg::ref_ptr<osg::Geometry> _spheres, _portals, _edges, _pathGeometry;
};

}  // namespace osgCamCtl
