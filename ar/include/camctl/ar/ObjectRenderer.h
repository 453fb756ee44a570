#pragma once
// Renders the virtual object at the marker pose with the video camera's intrinsics
// (OSG, headless through osgCamCtl::HeadlessContext), balanced toward the video's colors
// by osgCamCtl::ColorBalancePass in field mode (thesis ch. 5 §3, Algorithm 2, with the
// tracker's references of §5.2 step 4).
//
// Only the part of the frame the object covers is rendered: the model's bounding box is
// projected and a renderSize × renderSize window around it is drawn at the frame's
// resolution (an off-centre frustum), or, for an object larger than that, the window is
// drawn at a reduced resolution and scaled up when composited. The per-pixel cost of the
// balancing shader is thus bounded by renderSize², independent of the video size.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <osg/MatrixTransform>
#include <osg/Node>
#include <osg/ref_ptr>

#include "camctl/ar/MarkerDetector.h"
#include "camctl/color/ColorField.h"
#include "common/CameraIntrinsics.h"

namespace osgCamCtl {
class ColorBalancePass;
class HeadlessContext;
}  // namespace osgCamCtl

namespace camctl::ar {

// The rendered object for one frame: BGRA (straight alpha), covering `rect` of the frame
// (rect may reach outside the frame); empty when the object is not in view.
struct ObjectLayer {
  cv::Mat bgra;
  cv::Rect rect;
  bool empty() const { return bgra.empty(); }
};

class ObjectRenderer {
 public:
  // Loads a model (anything osgDB reads); `scale` and `offset` (card frame, metres) place
  // it on the card: X_card = scale · X_model + offset. Throws camctl::Error naming the
  // file when it is missing, unreadable or empty.
  static osg::ref_ptr<osg::MatrixTransform> loadModel(const std::string& path, double scale,
                                                      const Eigen::Vector3d& offset);

  // `lutSize` > 0: ColorBalancePass's Lut3d mode, the field baked into a lutSize³ LUT on
  // the CPU whenever it changes (once per frame) and looked up per pixel, instead of the
  // per-pixel field evaluation over every reference (Field mode, lutSize 0), which is what
  // dominates the render on a software rasterizer (llvmpipe).
  ObjectRenderer(osg::Node* placedModel, const common::CameraIntrinsics& intrinsics,
                 int renderSize = 512, int lutSize = 0);
  ~ObjectRenderer();
  ObjectRenderer(const ObjectRenderer&) = delete;
  ObjectRenderer& operator=(const ObjectRenderer&) = delete;

  // Renders with the given field (nullptr or an identity field: unbalanced).
  ObjectLayer render(const MarkerPose& pose, const camctl::ColorField* field);

  int renderWidth() const { return _width; }
  int renderHeight() const { return _height; }
  std::string glRenderer();

 private:
  common::CameraIntrinsics _intrinsics;
  int _width = 0, _height = 0;
  Eigen::Vector3d _boxMin, _boxMax;  // the placed model's bounding box, card frame
  std::unique_ptr<osgCamCtl::HeadlessContext> _context;
  osg::ref_ptr<osgCamCtl::ColorBalancePass> _balance;
};

// Alpha-composites `layer` over the 8-bit BGR `frame` in place (the layer is resized to
// its rect first when it was rendered at a reduced resolution).
void compositeLayer(cv::Mat& frame, const ObjectLayer& layer);

}  // namespace camctl::ar
