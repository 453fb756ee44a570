// Uses the installed kit: collision queries on an OSG box and one headless frame, and the
// installed levels library (its own export): a model that is no .bsp is left alone.
#include <osg/Geode>
#include <osg/ShapeDrawable>
#include <osgCamCtl/HeadlessContext.h>
#include <osgCamCtl/SceneCollision.h>
#include <osgCamCtl/levels/BspRepair.h>

#include <cstdio>

int main() {
  osg::ref_ptr<osg::Geode> box = new osg::Geode;
  box->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(), 2.0f)));
  osg::ref_ptr<osgCamCtl::SceneCollision> collision = new osgCamCtl::SceneCollision(*box);
  const auto hit = collision->scene().closestHit({-5, 0, 0}, {5, 0, 0});

  osgCamCtl::HeadlessContext context(32, 32);
  context.setSceneData(box);
  context.camera()->setViewMatrixAsLookAt({0, -6, 0}, {0, 0, 0}, {0, 0, 1});
  context.camera()->setProjectionMatrixAsPerspective(40, 1, 1, 20);
  context.frame();
  const unsigned char* center = context.color()->data(16, 16);

  std::printf("hit x=%.3f, center pixel %d %d %d\n", hit.point.x(), center[0], center[1], center[2]);
  const bool drewBox = center[0] > 0 || center[1] > 0 || center[2] > 0;
  const osgCamCtl::BspRepair::Report repaired = osgCamCtl::BspRepair::applyIfBsp("box.osgt", *box);
  const bool leftAlone = repaired.patches + repaired.lightmapped + repaired.models == 0;
  return hit.hit && hit.point.x() == -1.0f && drewBox && leftAlone ? 0 : 1;
}
