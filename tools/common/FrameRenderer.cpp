#include "common/FrameRenderer.h"

#include <chrono>

#include "camctl/Error.h"
#include "common/MemoryBudget.h"

namespace camctl::view {

osgCamCtl::HeadlessContext::Options FrameRenderer::contextOptions(ImageSize size) {
  // Color and depth buffers, llvmpipe's tiles, the read-back and its BGR copy: 1.4 GiB
  // were measured at 8192x8192, about 22 bytes a pixel.
  constexpr double kBytesPerPixel = 24.0;
  cli::MemoryBudget::require(
      kBytesPerPixel * size.width * size.height,
      "a " + std::to_string(size.width) + "x" + std::to_string(size.height) + " frame",
      "choose a smaller --size");
  // Only color is written out; skipping the depth read-back saves a glReadPixels a frame.
  return {size.width, size.height, 24, /*readDepth*/ false};
}

// Constructing the context is where a missing EGL/GL shows up: say what was attempted.

FrameRenderer::FrameRenderer(ImageSize size, osg::Node* scene) try
    : _context(contextOptions(size)) {
  osg::Camera* camera = _context.camera();
  camera->setProjectionMatrixAsPerspective(kFovy, aspect(), 1.0, 10000.0);
  // osgviewer's default background (osg::DisplaySettings / osgViewer::View), so pictures
  // look like the interactive viewer's.
  camera->setClearColor(osg::Vec4(0.2f, 0.2f, 0.4f, 1.0f));
  _context.setSceneData(scene);
} catch (const camctl::Error& e) {
  throw camctl::Error("cannot create a " + std::to_string(size.width) + "x" +
                      std::to_string(size.height) + " headless GL context (" + e.what() + ")");
}

double FrameRenderer::render(const osg::Matrixd& view, int frame) {
  const auto start = std::chrono::steady_clock::now();
  _context.camera()->setViewMatrix(view);
  _context.makeCurrent();
  // viewer().frame(time) instead of HeadlessContext::frame(): the same traversals, but on
  // a simulation clock tied to the frame index instead of the wall clock.
  _context.viewer().frame(simulationTime(frame));
  const auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(end - start).count();
}

}  // namespace camctl::view
