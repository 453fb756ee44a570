#pragma once
// OcclusionMapRenderer: occlusion maps of roadmap spheres rendered on the GPU (thesis ch. 3
// §2.2 "Path Refinement", Fig. 4), the GPU peer of camctl::RayCastOcclusionMapSource with
// the same pixel semantics (camctl/planning/OcclusionMap.h): a square perspective frustum
// from the focus (view.eye) along view.forward, tight around the sphere, renders the depth
// of a scene subgraph into a float depth FBO (near plane 1e-3 of the far plane, far plane
// just behind the sphere's far side, no near/far computation). A pixel whose centre ray
// misses the sphere is Outside; otherwise it is Visible iff the linear distance along the
// ray to the first depth hit is at least the distance where the ray enters the sphere
// (minus a small tolerance), else Hidden.
//
// Each request is one PRE_RENDER RTT camera culled by this node and drawn before the scene
// of that frame; the camera's final draw callback converts the depth read back into the
// map. Two ways to drive it:
//
//   Synchronous (tools, tests, a planner in the main loop): render() frames a
//   HeadlessContext itself: its own 1x1 context (created on first use; safe anywhere, even
//   inside another viewer's frame: the calling thread's EGL context is restored), or one
//   given with setContext() (then not from inside that context's own frame).
//
//       osg::ref_ptr<OcclusionMapRenderer> maps = new OcclusionMapRenderer(level);
//       camctl::TransitionPlanner planner(roadmap, settings, maps.get());
//
//   Queued (ch. 3 §3.1, dynamic planning): a planning thread calls render(), which queues
//   the request and blocks until the draw thread executed it. Put the renderer into the
//   rendered scene graph (anywhere: its cameras are absolute); pending requests are taken
//   by its next cull traversal and rendered before the scene is drawn, so the main loop
//   stays the pacemaker. shutdown() (also the destructor) fails every waiting request with
//   camctl::Error; render() never waits for a frame that can no longer come. Calling
//   render() from the thread that culls or draws the renderer would wait for itself and
//   throws camctl::Error instead.
//
//       osg::ref_ptr<OcclusionMapRenderer> maps =
//           new OcclusionMapRenderer(level, OcclusionMapRenderer::Queued);
//       root->addChild(maps);            // root: the viewer's scene data
//       std::thread planning([&] { planner.plan(request); });  // maps->render() inside
//       while (!done) viewer.frame();
//       maps->shutdown(); planning.join();
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <osg/Camera>
#include <osg/Image>
#include <osg/Node>
#include <osg/ref_ptr>

#include "camctl/planning/OcclusionMapSource.h"

namespace osgUtil {
class CullVisitor;
}

namespace osgCamCtl {

class HeadlessContext;

class OcclusionMapRenderer : public osg::Node, public camctl::OcclusionMapSource {
 public:
  enum Mode { Synchronous, Queued };

  OcclusionMapRenderer();
  explicit OcclusionMapRenderer(osg::Node* scene, Mode mode = Synchronous);
  // Copies the scene, mode, mask and tolerance; not the context, queue or cameras.
  OcclusionMapRenderer(const OcclusionMapRenderer& other,
                       const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Node(osgCamCtl, OcclusionMapRenderer);

  // --- settings ----------------------------------------------------------------------
  // The occluders (world coordinates: the subgraph is drawn with absolute matrices). Held
  // by reference: a scene that contains this node is a reference cycle, so set it to null
  // before letting both go.
  void setScene(osg::Node* scene);
  osg::Node* getScene() const { return _scene.get(); }
  void setMode(Mode mode) { _mode = mode; }
  Mode getMode() const { return _mode; }
  // Nodes whose mask shares no bit with it are not occluders (e.g. the roadmap display).
  void setTraversalMask(osg::Node::NodeMask mask) { _traversalMask = mask; }
  osg::Node::NodeMask getTraversalMask() const { return _traversalMask; }
  // Depth tolerance as a fraction of the far plane. Throws camctl::Error unless in [0, 0.1].
  void setTolerance(float tolerance);
  float getTolerance() const { return _tolerance; }
  // Synchronous mode renders through `context` (not owned; it must outlive the renderer or
  // be reset to nullptr), or through an own 1x1 context when null (default).
  void setContext(HeadlessContext* context);
  HeadlessContext* getContext() const { return _context; }

  // --- camctl::OcclusionMapSource ----------------------------------------------------
  // The map for `view`. Throws camctl::Error for a bad view (size outside 1..4096, not
  // finite), after shutdown(), when the frame could not render it, or (queued) when called
  // from the renderer's cull or draw thread.
  camctl::OcclusionMap render(const camctl::OcclusionMapView& view) override;

  // Fails the waiting requests and refuses new ones (queued and synchronous). Idempotent.
  void shutdown();
  bool isShutDown() const;
  std::size_t pendingRequests() const;  // queued, not yet culled
  std::uint64_t renderedMaps() const;   // maps delivered so far

  // The map of `view` from a depth buffer rendered with its frustum (window depth in
  // [0, 1], rows bottom-up, size x size; near/far planes zNear, zFar): the classification
  // step on its own.
  static camctl::OcclusionMap classify(const camctl::OcclusionMapView& view, const float* depth,
                                       double zNear, double zFar, float tolerance);
  // The near and far planes used for `view`.
  static void clipPlanes(const camctl::OcclusionMapView& view, double& zNear, double& zFar);

  void traverse(osg::NodeVisitor& nv) override;
  // No bound of its own: never culled, never counted in a scene's bound.
  osg::BoundingSphere computeBound() const override { return osg::BoundingSphere(); }
  void resizeGLObjectBuffers(unsigned int maxSize) override;
  void releaseGLObjects(osg::State* state = nullptr) const override;

  struct Request;
  struct Queue;
  struct Slot;

 protected:
  ~OcclusionMapRenderer() override;

 private:
  void cull(osgUtil::CullVisitor& cv);
  Slot* acquireSlot(int size);  // with the queue mutex held
  template <typename F>
  void forEachCamera(F&& f) const;
  camctl::OcclusionMap renderSynchronously(const std::shared_ptr<Request>& request);

  osg::ref_ptr<osg::Node> _scene;
  Mode _mode = Synchronous;
  osg::Node::NodeMask _traversalMask = ~0u;
  float _tolerance = 1e-3f;
  HeadlessContext* _context = nullptr;

  std::shared_ptr<Queue> _queue;           // shared with waiting threads: they may outlive us
  std::vector<osg::ref_ptr<Slot>> _slots;  // one RTT camera each, reused
  std::mutex _syncMutex;                   // one synchronous render at a time
  std::unique_ptr<HeadlessContext> _ownContext;
};

}  // namespace osgCamCtl
