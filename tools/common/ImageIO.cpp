#include "common/ImageIO.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <osg/GL>

#include <string>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace {

// The cv::cvtColor code that turns a top-down view of `pixelFormat` rows into BGR.
int toBgrConversion(GLenum pixelFormat, int& channels) {
  switch (pixelFormat) {
    case GL_RGBA:
      channels = 4;
      return cv::COLOR_RGBA2BGR;
    case GL_RGB:
      channels = 3;
      return cv::COLOR_RGB2BGR;
    case GL_BGRA:
      channels = 4;
      return cv::COLOR_BGRA2BGR;
    case GL_BGR:
      channels = 3;
      return -1;  // already BGR: copy only
    case GL_LUMINANCE:
      channels = 1;
      return cv::COLOR_GRAY2BGR;
    default:
      channels = 0;
      return -1;
  }
}

}  // namespace

cv::Mat ImageIO::toBgr(const osg::Image& image) {
  int channels = 0;
  const int conversion = toBgrConversion(image.getPixelFormat(), channels);
  if (channels == 0 || image.getDataType() != GL_UNSIGNED_BYTE || image.r() != 1 || !image.data()) {
    throw camctl::Error("ImageIO: cannot convert image '" + image.getFileName() +
                        "' to BGR (need a 2D 8-bit RGBA, RGB, BGRA, BGR or luminance image)");
  }
  // Wrap the OSG rows without copying (respecting OSG's row packing), then flip into a
  // fresh buffer: OpenGL stores the bottom row first, OpenCV the top row.
  const cv::Mat rows(image.t(), image.s(), CV_8UC(channels),
                     const_cast<unsigned char*>(image.data()), image.getRowStepInBytes());
  cv::Mat flipped;
  cv::flip(rows, flipped, 0);
  if (conversion < 0) return flipped;
  cv::Mat bgr;
  cv::cvtColor(flipped, bgr, conversion);
  return bgr;
}

osg::ref_ptr<osg::Image> ImageIO::toImage(const cv::Mat& mat) {
  int conversion = -1;
  if (mat.type() == CV_8UC3)
    conversion = cv::COLOR_BGR2RGBA;
  else if (mat.type() == CV_8UC4)
    conversion = cv::COLOR_BGRA2RGBA;
  else if (mat.type() == CV_8UC1)
    conversion = cv::COLOR_GRAY2RGBA;
  if (conversion < 0 || mat.empty() || mat.dims != 2) {
    throw camctl::Error("ImageIO: cannot convert a cv::Mat of type " +
                        cv::typeToString(mat.type()) + " and size " + std::to_string(mat.cols) +
                        "x" + std::to_string(mat.rows) +
                        " to an osg::Image (need a non-empty 8-bit BGR, BGRA or gray mat)");
  }
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(mat.cols, mat.rows, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  cv::Mat rgba(mat.rows, mat.cols, CV_8UC4, image->data(), image->getRowStepInBytes());
  cv::Mat converted;
  cv::cvtColor(mat, converted, conversion);
  cv::flip(converted, rgba, 0);  // writes into the image's buffer, bottom row first
  return image;
}

}  // namespace osgCamCtl
