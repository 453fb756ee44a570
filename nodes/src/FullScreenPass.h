#pragma once
// Internal helpers of the stereo nodes: render-to-texture cameras that draw one
// full-screen quad with a shader (reduction passes, controller update, composite), and
// the cull callback that lets an internal camera render another group's children.
#include <string>

#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/Program>
#include <osg/Texture2D>
#include <osg/observer_ptr>

namespace osgCamCtl::detail {

// A quad covering normalized device coordinates [-1, 1]^2 (fullscreen.vert ignores matrices).
osg::ref_ptr<osg::Geode> fullScreenQuad();

// A program of fullscreen.vert and the fragment shader file `fragment`.
osg::ref_ptr<osg::Program> fullScreenProgram(const std::string& fragment);

// A float texture of `width` x `height` texels, nearest filtering, clamped, exact size.
osg::ref_ptr<osg::Texture2D> floatTexture(int width, int height, GLenum internalFormat,
                                          GLenum sourceFormat);

// A PRE_RENDER FBO camera drawing a full-screen quad with `program` into `target`.
osg::ref_ptr<osg::Camera> fullScreenPassCamera(osg::Texture2D* target, osg::Program* program,
                                               int renderOrder);

// Cull callback for an internal camera: instead of the camera's own children, cull the
// children of `subject` (the osgShadow idiom), so the rig's subgraph is not duplicated.
class CullSubjectChildren : public osg::NodeCallback {
 public:
  explicit CullSubjectChildren(osg::Group* subject) : _subject(subject) {}
  void operator()(osg::Node* node, osg::NodeVisitor* nv) override;
  void setSubject(osg::Group* subject) { _subject = subject; }

 protected:
  ~CullSubjectChildren() override = default;
  osg::observer_ptr<osg::Group> _subject;
};

}  // namespace osgCamCtl::detail
