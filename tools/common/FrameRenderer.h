#pragma once
// The rendering path shared by camctl-view and bench_view: a HeadlessContext with an
// osgviewer-like camera (30° vertical field of view, near/far fitted to the scene each
// frame, osgviewer's background and headlight), rendering one frame per view matrix.
#include <string>

#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>

#include "common/ImageSize.h"
#include "osgCamCtl/HeadlessContext.h"

namespace camctl::view {

class FrameRenderer {
 public:
  static constexpr double kFovy = 30.0;  // degrees, osgViewer's default perspective

  // Throws camctl::Error("cannot create a WxH headless GL context (...)") without EGL/GL.
  FrameRenderer(ImageSize size, osg::Node* scene);

  double aspect() const { return double(_context.width()) / _context.height(); }

  // Renders frame `frame` with the given view matrix and returns its wall time in ms
  // (cull, draw and read-back; what a viewer waits for per frame).
  double render(const osg::Matrixd& view, int frame);

  // The last frame, 8-bit RGBA, rows bottom-up (see common/ImageIO.h for OpenCV).
  const osg::Image& color() const { return *_context.color(); }
  std::string renderer() { return _context.renderer(); }
  osgCamCtl::HeadlessContext& context() { return _context; }

  // Scene time of a frame: frames are 1/30 s apart, the rate videos are written at, so
  // animated models move the same way however long a frame takes to render.
  static double simulationTime(int frame) { return frame / 30.0; }

 private:
  static osgCamCtl::HeadlessContext::Options contextOptions(ImageSize size);
  osgCamCtl::HeadlessContext _context;
};

}  // namespace camctl::view
