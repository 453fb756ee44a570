#pragma once
// The window's picture for --out in a windowed run: read from the back buffer just before
// each swap, so it holds everything drawn into the window that frame (the scene and the
// handlers' on-screen displays), 8-bit RGBA, rows bottom-up as FrameWriter expects.
#include <osg/GraphicsContext>
#include <osg/Image>
#include <osg/ref_ptr>

namespace camctl::viewer {

class WindowCapture : public osg::GraphicsContext::SwapCallback {
 public:
  WindowCapture() : _image(new osg::Image) {}
  void swapBuffersImplementation(osg::GraphicsContext* context) override;
  // The last frame (empty before the first swap).
  const osg::Image& image() const { return *_image; }

 private:
  osg::ref_ptr<osg::Image> _image;
};

}  // namespace camctl::viewer
