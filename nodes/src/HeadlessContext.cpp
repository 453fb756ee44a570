#include "osgCamCtl/HeadlessContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <osg/GL>

#include <vector>

#include "camctl/Error.h"

namespace osgCamCtl {

struct HeadlessContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglErrorText() {
  switch (eglGetError()) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error";
  }
}

// Surfaceless Mesa first (works on llvmpipe with no GPU), then every EGL device.
EGLDisplay openDisplay(std::string& platform) {
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) return EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  EGLDisplay display =
      getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
    platform = "surfaceless";
    return display;
  }
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLint count = 0;
  if (!queryDevices || !queryDevices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(count);
  queryDevices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
      platform = "device";
      return display;
    }
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

HeadlessContext::HeadlessContext(const Options& options) : _options(options) {
  if (options.width <= 0 || options.height <= 0 || options.width > 16384 || options.height > 16384)
    throw camctl::Error("HeadlessContext: bad size " + std::to_string(options.width) + "x" +
                        std::to_string(options.height) + " (each side must be 1..16384)");

  _egl = std::make_unique<Egl>();
  _egl->display = openDisplay(_platform);
  if (_egl->display == EGL_NO_DISPLAY) {
    throw camctl::Error(
        "HeadlessContext: no EGL display (tried Mesa surfaceless and EGL devices: " +
        eglErrorText() + "); is libegl-mesa0 installed?");
  }

  const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,  //
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     options.depthBits,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(_egl->display, configAttributes, &config, 1, &configs) || configs < 1) {
    throw camctl::Error("HeadlessContext: no EGL config with RGBA8, " +
                        std::to_string(options.depthBits) + "-bit depth and desktop GL on the " +
                        _platform + " platform (" + eglErrorText() + ")");
  }
  // Debian's OSG is built for GL1/GL2: ask for desktop GL, compatibility profile (default).
  eglBindAPI(EGL_OPENGL_API);
  _egl->context = eglCreateContext(_egl->display, config, EGL_NO_CONTEXT, nullptr);
  if (_egl->context == EGL_NO_CONTEXT) {
    throw camctl::Error("HeadlessContext: eglCreateContext failed (" + eglErrorText() + ")");
  }
  makeCurrent();

  _viewer = new osgViewer::Viewer;
  _viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
  _viewer->setUpViewerAsEmbeddedInWindow(0, 0, options.width, options.height);
  _viewer->setKeyEventSetsDone(0);

  // There is no default framebuffer: render into an FBO and read it back into images.
  osg::Camera* cam = _viewer->getCamera();
  cam->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  cam->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  _color = new osg::Image;
  _color->allocateImage(options.width, options.height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  cam->attach(osg::Camera::COLOR_BUFFER, _color.get());
  _depth = new osg::Image;
  _depth->allocateImage(options.width, options.height, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
  if (options.readDepth)
    cam->attach(osg::Camera::DEPTH_BUFFER, _depth.get());
  else
    cam->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
}

HeadlessContext::~HeadlessContext() {
  // GL objects must be released while their context is current.
  makeCurrent();
  if (osg::GraphicsContext* gc = _viewer->getCamera()->getGraphicsContext()) gc->close(true);
  _viewer = nullptr;
  eglMakeCurrent(_egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(_egl->display, _egl->context);
  // No eglTerminate: the display is shared by every context of the process.
  eglReleaseThread();
}

void HeadlessContext::makeCurrent() {
  if (!eglMakeCurrent(_egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, _egl->context))
    throw camctl::Error("HeadlessContext: eglMakeCurrent failed (" + eglErrorText() + ")");
}

void HeadlessContext::frame() {
  makeCurrent();
  _viewer->frame();
}

std::string HeadlessContext::renderer() {
  makeCurrent();
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "unknown";
}

}  // namespace osgCamCtl
