#include "osgCamCtl/OcclusionMapRenderer.h"

#include <EGL/egl.h>
#include <osg/CullFace>
#include <osg/Depth>
#include <osgUtil/CullVisitor>

#include <cmath>
#include <condition_variable>
#include <deque>
#include <sstream>
#include <string>
#include <thread>

#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/HeadlessContext.h"

namespace osgCamCtl {

// One map being made: queued → culled (in flight) → done or failed.
struct OcclusionMapRenderer::Request {
  enum State { Pending, InFlight, Done, Failed };
  camctl::OcclusionMapView view;
  camctl::OcclusionMap map;
  State state = Pending;
  std::string error;
};

// The state shared between planning threads, the cull and the draw thread.
struct OcclusionMapRenderer::Queue {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::shared_ptr<Request>> pending;
  bool shutDown = false;
  std::uint64_t rendered = 0;
  std::thread::id cullThread, drawThread;  // last threads that culled / drew requests

  void fail(Request& request, const std::string& why) {
    request.state = Request::Failed;
    request.error = why;
  }
};

// An RTT camera with its float depth image; busy while `request` is set.
struct OcclusionMapRenderer::Slot : osg::Referenced {
  int size = 0;
  osg::ref_ptr<osg::Camera> camera;
  osg::ref_ptr<osg::Image> depth;
  std::shared_ptr<Request> request;  // guarded by Queue::mutex
  double zNear = 0.0, zFar = 1.0;
};

namespace {

constexpr int kMaxSize = 4096;

// The calling thread's current EGL context, restored on scope exit (none: released), so a
// synchronous render never steals the context of the caller's own viewer.
class CurrentEglContext {
 public:
  CurrentEglContext()
      : _display(eglGetCurrentDisplay()),
        _context(eglGetCurrentContext()),
        _draw(eglGetCurrentSurface(EGL_DRAW)),
        _read(eglGetCurrentSurface(EGL_READ)) {}
  ~CurrentEglContext() {
    if (_context != EGL_NO_CONTEXT) {
      eglMakeCurrent(_display, _draw, _read, _context);
    } else if (EGLDisplay display = eglGetCurrentDisplay(); display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
  }
  CurrentEglContext(const CurrentEglContext&) = delete;
  CurrentEglContext& operator=(const CurrentEglContext&) = delete;

 private:
  EGLDisplay _display;
  EGLContext _context;
  EGLSurface _draw, _read;
};

bool finite(const Eigen::Vector3f& v) {
  return v.allFinite();
}

void validate(const camctl::OcclusionMapView& view) {
  std::ostringstream message;
  if (view.size < 1 || view.size > kMaxSize) {
    message << "OcclusionMapRenderer: map size " << view.size << " must be 1.." << kMaxSize;
  } else if (!finite(view.eye) || !finite(view.forward) || !finite(view.right) ||
             !finite(view.up) || !std::isfinite(view.tanHalfAngle) || !(view.tanHalfAngle > 0) ||
             !finite(view.sphere.center) || !std::isfinite(view.sphere.radius) ||
             !(view.sphere.radius > 0)) {
    message << "OcclusionMapRenderer: bad view (eye " << view.eye.transpose() << ", sphere "
            << view.sphere.center.transpose() << " r " << view.sphere.radius << ", tan half angle "
            << view.tanHalfAngle << "): not finite or not positive";
  } else {
    return;
  }
  throw camctl::Error(message.str());
}

// Converts the depth read back into the map and completes the request (draw thread).
class Completion : public osg::Camera::DrawCallback {
 public:
  Completion(OcclusionMapRenderer::Slot* slot, std::shared_ptr<OcclusionMapRenderer::Queue> queue,
             const float* tolerance)
      : _slot(slot), _queue(std::move(queue)), _tolerance(tolerance) {}

  void operator()(osg::RenderInfo&) const override {
    std::shared_ptr<OcclusionMapRenderer::Request> request;
    {
      std::lock_guard<std::mutex> lock(_queue->mutex);
      _queue->drawThread = std::this_thread::get_id();
      request = _slot->request;
    }
    if (!request) return;
    // The slot stays busy (request set) while its image is read.
    camctl::OcclusionMap map = OcclusionMapRenderer::classify(
        request->view, reinterpret_cast<const float*>(_slot->depth->data()), _slot->zNear,
        _slot->zFar, *_tolerance);
    {
      std::lock_guard<std::mutex> lock(_queue->mutex);
      _slot->request = nullptr;
      if (request->state == OcclusionMapRenderer::Request::InFlight) {
        request->map = std::move(map);
        request->state = OcclusionMapRenderer::Request::Done;
        ++_queue->rendered;
      }
    }
    _queue->changed.notify_all();
  }

 private:
  OcclusionMapRenderer::Slot* _slot;  // owns the camera that owns this callback
  std::shared_ptr<OcclusionMapRenderer::Queue> _queue;
  const float* _tolerance;  // the renderer's
};

}  // namespace

OcclusionMapRenderer::OcclusionMapRenderer() : _queue(std::make_shared<Queue>()) {
  setCullingActive(false);
}

OcclusionMapRenderer::OcclusionMapRenderer(osg::Node* scene, Mode mode)
    : _scene(scene), _mode(mode), _queue(std::make_shared<Queue>()) {
  setCullingActive(false);
}

OcclusionMapRenderer::OcclusionMapRenderer(const OcclusionMapRenderer& other,
                                           const osg::CopyOp& copyop)
    : osg::Node(other, copyop),
      camctl::OcclusionMapSource(),
      _scene(other._scene),
      _mode(other._mode),
      _traversalMask(other._traversalMask),
      _tolerance(other._tolerance),
      _queue(std::make_shared<Queue>()) {
  setCullingActive(false);
}

OcclusionMapRenderer::~OcclusionMapRenderer() {
  shutdown();
  if (_ownContext) {
    CurrentEglContext restore;
    _ownContext->makeCurrent();
    osg::State* state = _ownContext->camera()->getGraphicsContext()
                            ? _ownContext->camera()->getGraphicsContext()->getState()
                            : nullptr;
    if (state) forEachCamera([&](osg::Camera& camera) { camera.releaseGLObjects(state); });
    _ownContext.reset();
  }
}

void OcclusionMapRenderer::setScene(osg::Node* scene) {
  std::lock_guard<std::mutex> lock(_queue->mutex);
  _scene = scene;
}

void OcclusionMapRenderer::setTolerance(float tolerance) {
  if (!(tolerance >= 0.0f && tolerance <= 0.1f)) {
    std::ostringstream message;
    message << "OcclusionMapRenderer: tolerance " << tolerance << " must be in [0, 0.1]";
    throw camctl::Error(message.str());
  }
  _tolerance = tolerance;
}

void OcclusionMapRenderer::setContext(HeadlessContext* context) {
  std::lock_guard<std::mutex> lock(_syncMutex);
  _context = context;
}

void OcclusionMapRenderer::clipPlanes(const camctl::OcclusionMapView& view, double& zNear,
                                      double& zFar) {
  const double distance = (view.sphere.center - view.eye).norm();
  zFar = (distance + view.sphere.radius) * 1.01 + 1e-6;
  zNear = zFar * 1e-3;
}

camctl::OcclusionMap OcclusionMapRenderer::classify(const camctl::OcclusionMapView& view,
                                                    const float* depth, double zNear, double zFar,
                                                    float tolerance) {
  camctl::OcclusionMap map(view);
  const double slack = static_cast<double>(tolerance) * zFar;
  for (int y = 0; y < view.size; ++y)
    for (int x = 0; x < view.size; ++x) {
      const Eigen::Vector3f direction = view.direction(x + 0.5f, y + 0.5f);
      const auto chord = view.chord(direction);
      if (!chord) continue;  // Outside
      const double d = depth[static_cast<std::size_t>(y) * view.size + x];
      bool visible = true;
      if (d < 1.0) {
        // Window depth → linear eye depth (glDepthRange [0, 1], perspective frustum),
        // → distance along the pixel's ray.
        const double eyeDepth = zNear * zFar / (zFar - d * (zFar - zNear));
        const double hit = eyeDepth / static_cast<double>(direction.dot(view.forward));
        visible = hit >= static_cast<double>((*chord)[0]) - slack;
      }
      map.set(x, y, visible ? camctl::OcclusionMap::Visible : camctl::OcclusionMap::Hidden);
    }
  return map;
}

camctl::OcclusionMap OcclusionMapRenderer::render(const camctl::OcclusionMapView& view) {
  validate(view);
  auto request = std::make_shared<Request>();
  request->view = view;
  if (_mode == Synchronous) return renderSynchronously(request);
  // The queue stays alive while we wait: the renderer may be released meanwhile (its
  // destructor fails the request), so nothing of `this` is touched after the push.
  std::shared_ptr<Queue> queue = _queue;
  std::unique_lock<std::mutex> lock(queue->mutex);
  if (queue->shutDown) throw camctl::Error("OcclusionMapRenderer: render() after shutdown()");
  const std::thread::id self = std::this_thread::get_id();
  if (self == queue->cullThread || self == queue->drawThread)
    throw camctl::Error(
        "OcclusionMapRenderer: queued render() called from the thread that renders the "
        "maps would wait for itself; call it from a planning thread or use Synchronous mode");
  queue->pending.push_back(request);
  queue->changed.wait(
      lock, [&] { return request->state == Request::Done || request->state == Request::Failed; });
  if (request->state == Request::Failed) throw camctl::Error(request->error);
  return std::move(request->map);
}

camctl::OcclusionMap OcclusionMapRenderer::renderSynchronously(
    const std::shared_ptr<Request>& request) {
  std::lock_guard<std::mutex> sync(_syncMutex);
  CurrentEglContext restore;
  HeadlessContext* context = _context;
  if (!context) {
    if (!_ownContext) {
      HeadlessContext::Options options;
      options.width = options.height = 1;
      options.readDepth = false;
      _ownContext = std::make_unique<HeadlessContext>(options);
    }
    context = _ownContext.get();
  }
  {
    std::lock_guard<std::mutex> lock(_queue->mutex);
    if (_queue->shutDown) throw camctl::Error("OcclusionMapRenderer: render() after shutdown()");
    _queue->pending.push_back(request);
  }
  osg::ref_ptr<osg::Camera> camera = context->camera();
  camera->addChild(this);
  try {
    context->frame();
  } catch (...) {
    camera->removeChild(this);
    std::lock_guard<std::mutex> lock(_queue->mutex);
    std::erase(_queue->pending, request);
    throw;
  }
  camera->removeChild(this);
  {
    std::lock_guard<std::mutex> lock(_queue->mutex);
    if (request->state == Request::Done) return std::move(request->map);
    if (request->state == Request::Failed) throw camctl::Error(request->error);
    std::erase(_queue->pending, request);
    for (const osg::ref_ptr<Slot>& slot : _slots)
      if (slot->request == request) slot->request = nullptr;
  }
  throw camctl::Error(
      "OcclusionMapRenderer: the frame did not render the occlusion map (is the context's "
      "camera culled or inactive?)");
}

void OcclusionMapRenderer::shutdown() {
  {
    std::lock_guard<std::mutex> lock(_queue->mutex);
    if (!_queue->shutDown) {
      _queue->shutDown = true;
      const std::string why = "OcclusionMapRenderer: shut down before the map was rendered";
      for (const std::shared_ptr<Request>& request : _queue->pending) _queue->fail(*request, why);
      _queue->pending.clear();
      for (const osg::ref_ptr<Slot>& slot : _slots)
        if (slot->request && slot->request->state == Request::InFlight)
          _queue->fail(*slot->request, why);
    }
  }
  _queue->changed.notify_all();
}

bool OcclusionMapRenderer::isShutDown() const {
  std::lock_guard<std::mutex> lock(_queue->mutex);
  return _queue->shutDown;
}

std::size_t OcclusionMapRenderer::pendingRequests() const {
  std::lock_guard<std::mutex> lock(_queue->mutex);
  return _queue->pending.size();
}

std::uint64_t OcclusionMapRenderer::renderedMaps() const {
  std::lock_guard<std::mutex> lock(_queue->mutex);
  return _queue->rendered;
}

OcclusionMapRenderer::Slot* OcclusionMapRenderer::acquireSlot(int size) {
  for (const osg::ref_ptr<Slot>& slot : _slots)
    if (!slot->request && slot->size == size) return slot.get();
  osg::ref_ptr<Slot> slot = new Slot;
  slot->size = size;
  slot->depth = new osg::Image;
  slot->depth->allocateImage(size, size, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
  slot->depth->setInternalTextureFormat(GL_DEPTH_COMPONENT32F);  // float depth renderbuffer

  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setName("OcclusionMapRenderer map");
  camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 0.0f));
  camera->setClearDepth(1.0);
  camera->setViewport(0, 0, size, size);
  camera->attach(osg::Camera::COLOR_BUFFER, GL_RGBA8);
  camera->attach(osg::Camera::DEPTH_BUFFER, slot->depth.get());
  camera->setFinalDrawCallback(new Completion(slot.get(), _queue, &_tolerance));
  // Every surface occludes, seen from either side, whatever the scene's own state says (the
  // CPU source's rays hit both sides too); transparent bins still write depth.
  osg::StateSet* state = camera->getOrCreateStateSet();
  const auto forced = osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED;
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF | forced);
  state->setMode(GL_BLEND, osg::StateAttribute::OFF | forced);
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | forced);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, true),
                              osg::StateAttribute::ON | forced);
  slot->camera = camera;
  _slots.push_back(slot);
  return slot.get();
}

void OcclusionMapRenderer::cull(osgUtil::CullVisitor& cv) {
  // The map cameras cull the scene, which may contain this node: no second batch then.
  static thread_local const OcclusionMapRenderer* culling = nullptr;
  if (culling == this) return;

  std::vector<std::pair<Slot*, std::shared_ptr<Request>>> batch;
  osg::ref_ptr<osg::Node> scene;
  {
    std::lock_guard<std::mutex> lock(_queue->mutex);
    _queue->cullThread = std::this_thread::get_id();
    if (_queue->pending.empty()) return;
    scene = _scene;
    while (!_queue->pending.empty()) {
      std::shared_ptr<Request> request = std::move(_queue->pending.front());
      _queue->pending.pop_front();
      Slot* slot = acquireSlot(request->view.size);
      request->state = Request::InFlight;
      slot->request = request;
      batch.emplace_back(slot, std::move(request));
    }
  }

  const OcclusionMapRenderer* outer = culling;
  culling = this;
  for (const auto& [slot, request] : batch) {
    const camctl::OcclusionMapView& view = request->view;
    clipPlanes(view, slot->zNear, slot->zFar);
    osg::Camera& camera = *slot->camera;
    // Pixel x along view.right, y along view.up: lookAt's side vector forward × up is
    // view.right for the orthonormal (right, up, forward) of OcclusionMapView::around().
    const osg::Vec3d eye = toOsg(Eigen::Vector3d(view.eye.cast<double>()));
    camera.setViewMatrixAsLookAt(eye, eye + toOsg(Eigen::Vector3d(view.forward.cast<double>())),
                                 toOsg(Eigen::Vector3d(view.up.cast<double>())));
    const double half = slot->zNear * view.tanHalfAngle;
    camera.setProjectionMatrixAsFrustum(-half, half, -half, half, slot->zNear, slot->zFar);
    camera.setCullMask(_traversalMask);
    if (camera.getNumChildren() != 1 || camera.getChild(0) != scene.get()) {
      camera.removeChildren(0, camera.getNumChildren());
      if (scene) camera.addChild(scene.get());
    }
    camera.setRenderOrder(osg::Camera::PRE_RENDER, 0);
    camera.accept(cv);
  }
  culling = outer;
}

void OcclusionMapRenderer::traverse(osg::NodeVisitor& nv) {
  if (osgUtil::CullVisitor* cv = nv.asCullVisitor()) cull(*cv);
}

// The map cameras' children are the scene, which may contain this node: each call visits
// the cameras once (the guard stops the cycle), outside the queue's lock.
template <typename F>
void OcclusionMapRenderer::forEachCamera(F&& f) const {
  static thread_local const OcclusionMapRenderer* visiting = nullptr;
  if (visiting == this) return;
  std::vector<osg::ref_ptr<osg::Camera>> cameras;
  {
    std::lock_guard<std::mutex> lock(_queue->mutex);
    for (const osg::ref_ptr<Slot>& slot : _slots) cameras.push_back(slot->camera);
  }
  const OcclusionMapRenderer* outer = visiting;
  visiting = this;
  for (const osg::ref_ptr<osg::Camera>& camera : cameras) f(*camera);
  visiting = outer;
}

void OcclusionMapRenderer::resizeGLObjectBuffers(unsigned int maxSize) {
  osg::Node::resizeGLObjectBuffers(maxSize);
  forEachCamera([&](osg::Camera& camera) { camera.resizeGLObjectBuffers(maxSize); });
}

void OcclusionMapRenderer::releaseGLObjects(osg::State* state) const {
  osg::Node::releaseGLObjects(state);
  forEachCamera([&](osg::Camera& camera) { camera.releaseGLObjects(state); });
}

}  // namespace osgCamCtl
