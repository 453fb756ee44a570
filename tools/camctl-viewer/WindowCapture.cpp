#include "WindowCapture.h"

namespace camctl::viewer {

void WindowCapture::swapBuffersImplementation(osg::GraphicsContext* context) {
  const osg::GraphicsContext::Traits* traits = context->getTraits();
  if (traits && traits->width > 0 && traits->height > 0) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    _image->readPixels(0, 0, traits->width, traits->height, GL_RGBA, GL_UNSIGNED_BYTE);
  }
  context->swapBuffersImplementation();
}

}  // namespace camctl::viewer
