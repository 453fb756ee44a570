#include "FullScreenPass.h"

#include <osg/Depth>

#include "osgCamCtl/ShaderSource.h"

namespace osgCamCtl::detail {

osg::ref_ptr<osg::Geode> fullScreenQuad() {
  osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  vertices->push_back({-1.0f, -1.0f, 0.0f});
  vertices->push_back({1.0f, -1.0f, 0.0f});
  vertices->push_back({1.0f, 1.0f, 0.0f});
  vertices->push_back({-1.0f, 1.0f, 0.0f});
  quad->setVertexArray(vertices.get());
  quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  quad->setUseDisplayList(false);
  quad->setCullingActive(false);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad.get());
  geode->setCullingActive(false);
  osg::StateSet* state = geode->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_BLEND, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false),
                              osg::StateAttribute::ON | osg::StateAttribute::PROTECTED);
  return geode;
}

osg::ref_ptr<osg::Program> fullScreenProgram(const std::string& fragment) {
  osg::ref_ptr<osg::Program> program = new osg::Program;
  program->setName(fragment);
  program->addShader(loadShader(osg::Shader::VERTEX, "fullscreen.vert"));
  program->addShader(loadShader(osg::Shader::FRAGMENT, fragment));
  return program;
}

osg::ref_ptr<osg::Texture2D> floatTexture(int width, int height, GLenum internalFormat,
                                          GLenum sourceFormat) {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D;
  texture->setTextureSize(width, height);
  texture->setInternalFormat(internalFormat);
  texture->setSourceFormat(sourceFormat);
  texture->setSourceType(GL_FLOAT);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  texture->setResizeNonPowerOfTwoHint(false);
  texture->setUseHardwareMipMapGeneration(false);
  return texture;
}

osg::ref_ptr<osg::Camera> fullScreenPassCamera(osg::Texture2D* target, osg::Program* program,
                                               int renderOrder) {
  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setRenderOrder(osg::Camera::PRE_RENDER, renderOrder);
  camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera->setProjectionMatrix(osg::Matrixd::ortho2D(-1.0, 1.0, -1.0, 1.0));
  camera->setViewMatrix(osg::Matrixd::identity());
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setCullingMode(osg::CullSettings::NO_CULLING);
  camera->setClearMask(0);
  camera->setViewport(0, 0, target->getTextureWidth(), target->getTextureHeight());
  camera->attach(osg::Camera::COLOR_BUFFER, target);
  camera->addChild(fullScreenQuad().get());
  camera->getOrCreateStateSet()->setAttributeAndModes(program, osg::StateAttribute::ON |
                                                                   osg::StateAttribute::OVERRIDE |
                                                                   osg::StateAttribute::PROTECTED);
  return camera;
}

void CullSubjectChildren::operator()(osg::Node* /*node*/, osg::NodeVisitor* nv) {
  osg::ref_ptr<osg::Group> subject;
  if (_subject.lock(subject)) subject->osg::Group::traverse(*nv);
}

}  // namespace osgCamCtl::detail
