#include "common/ImageIO.h"

#include <gtest/gtest.h>

#include "camctl/Error.h"

using osgCamCtl::ImageIO;

namespace {

// 3x2 RGBA, bottom row (t = 0) first as OpenGL stores it; every pixel distinct.
osg::ref_ptr<osg::Image> testImage() {
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(3, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      unsigned char* p = image->data(x, y);
      p[0] = static_cast<unsigned char>(10 + x);       // R
      p[1] = static_cast<unsigned char>(100 + y);      // G
      p[2] = static_cast<unsigned char>(200 + x + y);  // B
      p[3] = 77;
    }
  }
  return image;
}

}  // namespace

TEST(ImageIO, FlipsRowsAndSwapsChannels) {
  const cv::Mat bgr = ImageIO::toBgr(*testImage());
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), cv::Size(3, 2));
  for (int row = 0; row < 2; ++row) {
    const int y = 1 - row;  // the top row of the Mat is the last OpenGL row
    for (int x = 0; x < 3; ++x)
      EXPECT_EQ(bgr.at<cv::Vec3b>(row, x), cv::Vec3b(200 + x + y, 100 + y, 10 + x))
          << x << "," << y;
  }
}

TEST(ImageIO, RoundTripsThroughAnOsgImage) {
  const cv::Mat bgr = ImageIO::toBgr(*testImage());
  const osg::ref_ptr<osg::Image> image = ImageIO::toImage(bgr);
  ASSERT_EQ(image->getPixelFormat(), static_cast<GLenum>(GL_RGBA));
  ASSERT_EQ(image->s(), 3);
  ASSERT_EQ(image->t(), 2);
  const osg::ref_ptr<osg::Image> original = testImage();
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(image->data(x, y)[c], original->data(x, y)[c]);
      EXPECT_EQ(image->data(x, y)[3], 255);  // BGR has no alpha: opaque
    }
  }
}

TEST(ImageIO, ConvertsRgbAndLuminance) {
  osg::ref_ptr<osg::Image> rgb = new osg::Image;
  rgb->allocateImage(5, 3, 1, GL_RGB, GL_UNSIGNED_BYTE);  // 15-byte rows: packing matters
  rgb->setPacking(1);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      unsigned char* p = rgb->data(x, y);
      p[0] = 1, p[1] = 2, p[2] = static_cast<unsigned char>(y);
    }
  const cv::Mat fromRgb = ImageIO::toBgr(*rgb);
  EXPECT_EQ(fromRgb.at<cv::Vec3b>(0, 4), cv::Vec3b(2, 2, 1));  // top row is y = 2
  EXPECT_EQ(fromRgb.at<cv::Vec3b>(2, 0), cv::Vec3b(0, 2, 1));

  osg::ref_ptr<osg::Image> gray = new osg::Image;
  gray->allocateImage(2, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
  gray->data(0, 0)[0] = 9;
  EXPECT_EQ(ImageIO::toBgr(*gray).at<cv::Vec3b>(1, 0), cv::Vec3b(9, 9, 9));
}

TEST(ImageIO, RejectsWhatItCannotConvert) {
  osg::ref_ptr<osg::Image> depth = new osg::Image;
  depth->allocateImage(4, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
  EXPECT_THROW(ImageIO::toBgr(*depth), camctl::Error);
  osg::ref_ptr<osg::Image> empty = new osg::Image;
  EXPECT_THROW(ImageIO::toBgr(*empty), camctl::Error);
  EXPECT_THROW(ImageIO::toImage(cv::Mat()), camctl::Error);
  EXPECT_THROW(ImageIO::toImage(cv::Mat(2, 2, CV_32FC3)), camctl::Error);
}
