#pragma once
// DepthRangePass: the scene depth range [c1, c2] of a subgraph, measured on the GPU
// (thesis ch. 4 §5, Fig. 12). The subgraph's depth is rendered from the view of the
// camera that culls the pass (or an existing depth texture is reused), then reduced by
// min-max passes over 2x2 patches (float RG textures, ping-pong, odd sizes rounded up)
// down to one texel holding the (min, max) linear eye depth. The 1x1 result stays on
// the GPU for the GPU-resident stereo controller (StereoRig::GpuResident) and is read
// back to the CPU on request (setReadBack). Background pixels are ignored; a frame with
// nothing rendered gives (0, 0), i.e. no range.
//
// Used on its own, the pass is a group that also draws its children normally
// (setDrawChildren). A StereoRig owns one pass for the environment and one per label;
// a label's pass sees only the nodes matching its traversal mask (node masks).
#include <optional>
#include <vector>

#include <osg/Camera>
#include <osg/Group>
#include <osg/Image>
#include <osg/Texture2D>
#include <osg/Vec2i>

#include "camctl/stereo/DepthRange.h"

namespace osgUtil {
class CullVisitor;
}

namespace osgCamCtl {

class DepthRangePass : public osg::Group {
 public:
  DepthRangePass();
  DepthRangePass(const DepthRangePass& other,
                 const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Node(osgCamCtl, DepthRangePass);

  // --- settings ----------------------------------------------------------------------
  // Size of the depth render in pixels; (0, 0), the default, follows the viewport of the
  // camera that culls the pass. Throws camctl::Error for negative or one-zero sizes.
  void setResolution(const osg::Vec2i& resolution);
  const osg::Vec2i& getResolution() const { return _resolution; }
  // Nodes whose mask shares a bit with this mask are measured (labels, Fig. 15).
  void setTraversalMask(unsigned int mask) { _traversalMask = mask; }
  unsigned int getTraversalMask() const { return _traversalMask; }
  // Near/far planes of the depth render. {0, 0} (default): the subgraph's bounding
  // sphere, intersected with the viewing camera's planes when it does not compute them.
  // Throws camctl::Error unless 0 < near < far < infinity (or {0, 0}).
  void setClipRange(const camctl::DepthRange& range);
  const camctl::DepthRange& getClipRange() const { return _clipRange; }
  // Read the 1x1 result back every frame (sceneRange()); costs a GPU->CPU transfer.
  void setReadBack(bool readBack);
  bool getReadBack() const { return _readBack; }
  // Standalone use: also draw the children in the culling camera (default true).
  void setDrawChildren(bool draw) { _drawChildren = draw; }
  bool getDrawChildren() const { return _drawChildren; }
  // Reduce `depth` (window depth, rendered elsewhere with `projection`) instead of
  // rendering the subgraph again; nullptr returns to rendering. Not serialized.
  void setInputDepthTexture(osg::Texture2D* depth, const osg::Matrixd& projection);

  // --- results -----------------------------------------------------------------------
  // 1x1 GL_RG32F: (c1, c2) in eye units; (0, 0) when nothing was rendered.
  osg::Texture2D* getResultTexture() const { return _result.get(); }
  // The range read back after the last frame; nullopt before the first read-back, when
  // read-back is off, or when nothing was rendered.
  std::optional<camctl::DepthRange> sceneRange() const;
  // Sizes of the reduction chain of the last frame: the depth render first, 1x1 last.
  const std::vector<osg::Vec2i>& reductionSizes() const { return _sizes; }
  // The depth render's camera and projection of the last frame (for tests and tools).
  osg::Camera* getDepthCamera() const { return _depthCamera.get(); }
  const osg::Matrixd& getDepthProjection() const { return _depthProjection; }

  void traverse(osg::NodeVisitor& nv) override;

  // Culls the depth render of `subject`'s children from the current view of `cv` and
  // the reduction passes, as PRE_RENDER cameras numbered from `firstRenderOrder`.
  // Returns the next free render order. Used by StereoRig with the rig as subject.
  int cullPasses(osgUtil::CullVisitor& cv, osg::Group& subject, int firstRenderOrder);

 protected:
  ~DepthRangePass() override;

 private:
  void build(const osg::Vec2i& size);
  osg::Matrixd depthProjection(osgUtil::CullVisitor& cv, osg::Group& subject) const;

  osg::Vec2i _resolution{0, 0};
  unsigned int _traversalMask = 0xffffffffu;
  camctl::DepthRange _clipRange{};
  bool _readBack = false;
  bool _drawChildren = true;
  osg::ref_ptr<osg::Texture2D> _inputDepth;
  osg::Matrixd _inputProjection;

  // Built for one size; rebuilt when the size changes.
  osg::Vec2i _builtSize{0, 0};
  bool _builtWithInput = false;
  std::vector<osg::Vec2i> _sizes;
  osg::ref_ptr<osg::Camera> _depthCamera;
  osg::ref_ptr<osg::Texture2D> _depthTexture;
  std::vector<osg::ref_ptr<osg::Camera>> _reductionCameras;
  std::vector<osg::ref_ptr<osg::Texture2D>> _reductionTextures;
  osg::ref_ptr<osg::Texture2D> _result;
  osg::ref_ptr<osg::Image> _resultImage;
  osg::ref_ptr<osg::Uniform> _depthToEye;
  osg::ref_ptr<osg::Uniform> _orthographic;
  osg::Matrixd _depthProjection;
};

}  // namespace osgCamCtl
