#include "HeadlessHud.h"

#include <osg/Camera>
#include <osg/GraphicsContext>
#include <osg/View>

namespace camctl::viewer {

bool HeadlessHud::handle(const osgGA::GUIEventAdapter&, osgGA::GUIActionAdapter& aa) {
  osg::View* view = aa.asView();
  if (!view || !_hud.valid()) return false;
  osg::GraphicsContext* context = view->getCamera()->getGraphicsContext();
  if (!context) return false;
  // A copy: adopting a camera removes it from the context's list.
  const osg::GraphicsContext::Cameras cameras = context->getCameras();
  for (osg::Camera* camera : cameras)
    if (camera != view->getCamera() && !view->findSlaveForCamera(camera)) adopt(*camera);
  return false;
}

void HeadlessHud::adopt(osg::Camera& camera) {
  osg::ref_ptr<osg::Camera> keep = &camera;
  camera.setGraphicsContext(nullptr);
  camera.setRenderOrder(osg::Camera::NESTED_RENDER);
  camera.setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  osg::StateSet* state = camera.getOrCreateStateSet();
  state->setRenderBinDetails(kRenderBin, "RenderBin", osg::StateSet::OVERRIDE_RENDERBIN_DETAILS);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  _hud->addChild(&camera);
}

}  // namespace camctl::viewer
