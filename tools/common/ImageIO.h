#pragma once
// Conversions between osg::Image (OpenGL conventions: RGB(A) channel order, rows bottom-up
// as glReadPixels returns them) and cv::Mat (OpenCV conventions: BGR order, rows top-down).
// Everything that hands rendered frames to OpenCV (image/video writers, the AR compositor)
// or uploads video frames to OSG goes through here, so the flip and the channel swap are
// done in exactly one place. It lives with the programs (camctl_common), not in the node
// kit, so that libosgCamCtl's link interface stays OSG + core, without OpenCV.
#include <opencv2/core/mat.hpp>
#include <osg/Image>
#include <osg/ref_ptr>

namespace osgCamCtl {

class ImageIO {
 public:
  // An 8-bit, 3-channel BGR copy of `image`, top row first. Accepts 8-bit RGBA, RGB, BGRA,
  // BGR and luminance images (alpha is dropped); throws camctl::Error for anything else.
  static cv::Mat toBgr(const osg::Image& image);

  // An RGBA osg::Image (rows bottom-up, alpha 255 unless `mat` has one) from an 8-bit
  // BGR, BGRA or gray cv::Mat; throws camctl::Error for other types or an empty mat.
  static osg::ref_ptr<osg::Image> toImage(const cv::Mat& mat);
};

}  // namespace osgCamCtl
