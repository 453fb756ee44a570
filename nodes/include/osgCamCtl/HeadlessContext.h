#pragma once
// A headless OpenGL context for OSG: EGL on Mesa's surfaceless platform (falling back
// to the EGL device platform), desktop GL compatibility profile, no X server. Owns an
// osgViewer::Viewer set up as embedded in a window and rendering into an FBO whose
// color (RGBA8) and depth (float) are read back into osg::Images every frame.
// Several contexts may exist one after another (or side by side) in one process.
#include <memory>
#include <string>

#include <osg/Camera>
#include <osg/Image>
#include <osg/ref_ptr>
#include <osgViewer/Viewer>

namespace osgCamCtl {

class HeadlessContext {
 public:
  struct Options {
    int width = 640;
    int height = 480;
    int depthBits = 24;
    bool readDepth = true;  // also read the depth buffer back every frame
  };

  explicit HeadlessContext(const Options& options);
  HeadlessContext(int width, int height) : HeadlessContext(Options{width, height}) {}
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  int width() const { return _options.width; }
  int height() const { return _options.height; }

  osgViewer::Viewer& viewer() { return *_viewer; }
  osg::Camera* camera() { return _viewer->getCamera(); }
  void setSceneData(osg::Node* scene) { _viewer->setSceneData(scene); }

  // Makes this context current on the calling thread (frame() does it too).
  void makeCurrent();
  // Renders one frame; color() and depth() hold the result afterwards.
  void frame();

  // Rows are bottom-up (OpenGL order), as glReadPixels returns them.
  osg::Image* color() const { return _color.get(); }
  osg::Image* depth() const { return _depth.get(); }  // window depth in [0, 1]

  const std::string& platform() const { return _platform; }  // "surfaceless" or "device"
  std::string renderer();                                    // GL_RENDERER string

 private:
  struct Egl;
  Options _options;
  std::unique_ptr<Egl> _egl;
  std::string _platform;
  osg::ref_ptr<osgViewer::Viewer> _viewer;
  osg::ref_ptr<osg::Image> _color;
  osg::ref_ptr<osg::Image> _depth;
};

}  // namespace osgCamCtl
