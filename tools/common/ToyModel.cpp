#include "common/ToyModel.h"

#include <osg/Geode>
#include <osg/Material>
#include <osg/ShapeDrawable>

namespace camctl::common {

namespace {

osg::ref_ptr<osg::ShapeDrawable> part(osg::Shape* shape, const osg::Vec4& color) {
  osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
  hints->setDetailRatio(1.5f);
  osg::ref_ptr<osg::ShapeDrawable> drawable = new osg::ShapeDrawable(shape, hints.get());
  drawable->setColor(color);
  return drawable;
}

}  // namespace

osg::ref_ptr<osg::Node> makeToyModel() {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->setName("camctl AR toy");
  // Plinth: a flat light-gray cylinder.
  geode->addDrawable(part(new osg::Cylinder(osg::Vec3(0, 0, 0.003f), 0.032f, 0.006f),
                          osg::Vec4(0.80f, 0.78f, 0.74f, 1)));
  geode->addDrawable(part(new osg::Box(osg::Vec3(-0.013f, -0.010f, 0.018f), 0.020f),
                          osg::Vec4(0.82f, 0.20f, 0.16f, 1)));  // red box
  geode->addDrawable(part(new osg::Sphere(osg::Vec3(0.014f, -0.008f, 0.017f), 0.011f),
                          osg::Vec4(0.30f, 0.68f, 0.22f, 1)));  // frog green ball
  geode->addDrawable(part(new osg::Cone(osg::Vec3(0.010f, 0.016f, 0.010f), 0.009f, 0.028f),
                          osg::Vec4(0.18f, 0.32f, 0.78f, 1)));  // blue cone
  geode->addDrawable(part(new osg::Cylinder(osg::Vec3(-0.014f, 0.015f, 0.014f), 0.007f, 0.016f),
                          osg::Vec4(0.95f, 0.78f, 0.12f, 1)));  // yellow cylinder
  // Colors drive ambient and diffuse; a little specular for shape.
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.15f, 0.15f, 0.15f, 1));
  material->setShininess(osg::Material::FRONT_AND_BACK, 32.0f);
  geode->getOrCreateStateSet()->setAttributeAndModes(material.get());
  return geode;
}

}  // namespace camctl::common
