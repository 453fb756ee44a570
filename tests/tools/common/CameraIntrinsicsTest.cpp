// CameraIntrinsics::parseOpenCv (OpenCV FileStorage text) on hostile input: one test per
// corruption class, each naming the problem.
#include "common/CameraIntrinsics.h"

#include <gtest/gtest.h>

#include <string>

#include "camctl/Error.h"

namespace {

using camctl::common::CameraIntrinsics;

// YAML with a camera_matrix whose header lines are `header` and data `data`.
std::string yaml(const std::string& header = "rows: 3\n   cols: 3\n   dt: d",
                 const std::string& data = "[ 500., 0., 319.5, 0., 500., 179.5, 0., 0., 1. ]",
                 const std::string& size = "image_width: 640\nimage_height: 360\n") {
  return "%YAML:1.0\n---\n" + size + "camera_matrix: !!opencv-matrix\n   " + header +
         "\n   data: " + data + "\n";
}

std::string errorOf(const std::string& text) {
  try {
    CameraIntrinsics::parseOpenCv(text, "k.yml", 640, 360);
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

const std::string kFile = "intrinsics 'k.yml': ";

}  // namespace

TEST(CameraIntrinsics, ParsesYamlXmlAndJsonFromMemory) {
  const CameraIntrinsics k = CameraIntrinsics::parseOpenCv(yaml(), "k.yml", 1280, 720);
  EXPECT_DOUBLE_EQ(k.fx, 1000.0);  // calibrated at 640 × 360: scaled
  EXPECT_DOUBLE_EQ(k.cx, 639.5);
  const std::string json = R"({"K": {"type_id": "opencv-matrix", "rows": 3, "cols": 3,
    "dt": "d", "data": [400, 0, 160, 0, 400, 120, 0, 0, 1]}})";
  EXPECT_DOUBLE_EQ(CameraIntrinsics::parseOpenCv(json, "k.json", 320, 240).fy, 400.0);
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<opencv_storage><cameraMatrix "
      "type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>f</dt>"
      "<data>9 0 4 0 9 3 0 0 1</data></cameraMatrix></opencv_storage>\n";
  EXPECT_DOUBLE_EQ(CameraIntrinsics::parseOpenCv(xml, "k.xml", 8, 6).cy, 3.0);
}

TEST(CameraIntrinsics, EmptyAndTruncatedTextAreNamed) {
  EXPECT_EQ(errorOf("").rfind(kFile, 0), 0u) << errorOf("");
  const std::string cut = yaml().substr(0, yaml().size() - 20);
  EXPECT_EQ(errorOf(cut).rfind(kFile + "cannot parse it (", 0), 0u) << errorOf(cut);
  EXPECT_EQ(errorOf("%YAML:1.0\n---\nfocal: 5\n"), kFile + "no camera_matrix in it");
}

// Inputs OpenCV 4.6's parsers crash or throw std::string errors on (found by fuzzing).
TEST(CameraIntrinsics, InputThatBreaksOpenCvIsRefused) {
  EXPECT_EQ(errorOf("<?xml version="), kFile + "truncated XML: no closing </opencv_storage>");
  EXPECT_EQ(errorOf("  <?xml version=\"1.0\"?>\n<opencv_storage>\n<a b=\n"),
            kFile + "truncated XML: no closing </opencv_storage>");
  EXPECT_EQ(errorOf(yaml() + std::string(1, '\0') + "x"), kFile + "not a text file (NUL byte)");
  // YAML that OpenCV's parser loops forever on: content after the marker, an indented top
  // level dedented later.
  EXPECT_EQ(errorOf("%YAML:1.0\n--- --0\nx\n "),
            kFile + "line 2: content after the YAML '---' marker is not supported");
  const std::string indented = ": YAML keys of the top level must start in column 1";
  EXPECT_EQ(errorOf("%YAML:1.\n L:0\n--\n-"), kFile + "line 2" + indented);
  EXPECT_EQ(errorOf("%YAML:1.0\n---\n# c\n\n s: 3\ni-\n-"), kFile + "line 5" + indented);
  EXPECT_EQ(errorOf("%YAML:1.0\n---\n t: d\n-0\n-0"), kFile + "line 3" + indented);
  // What OpenCV writes passes: the lone marker, sequences, wrapped negative numbers.
  EXPECT_EQ(errorOf("%YAML:1.0\n---  \r\nfocal: 5\nlist:\n  - 1\n  -\n    a: 2\n"
                    "data: [ 1.,\n   -2., -.5 ]\n"),
            kFile + "no camera_matrix in it");
  // An empty key in a map: std::length_error inside OpenCV.
  const std::string emptyKey =
      errorOf("%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   :1\n");
  EXPECT_EQ(emptyKey.rfind(kFile + "cannot parse it (", 0), 0u) << emptyKey;
  // A complete XML file still parses.
  EXPECT_EQ(errorOf("<?xml version=\"1.0\"?>\n<opencv_storage>\n</opencv_storage>\n"),
            kFile + "no camera_matrix in it");
}

TEST(CameraIntrinsics, HugeDeclaredMatrixFailsBeforeAllocating) {
  // OpenCV would allocate rows × cols doubles (here 80 GB) before counting the data.
  EXPECT_EQ(errorOf(yaml("rows: 100000\n   cols: 100000\n   dt: d", "[ 1. ]")),
            kFile + "camera_matrix must be a 3x3 opencv-matrix");
  EXPECT_EQ(errorOf(yaml("sizes: [ 3000, 3000, 3000 ]\n   rows: 3\n   cols: 3\n   dt: d")),
            kFile + "camera_matrix must be a 3x3 opencv-matrix");
}

TEST(CameraIntrinsics, WrongShapesAndTypesAreNamed) {
  const std::string wrong = kFile + "camera_matrix must be a 3x3 opencv-matrix";
  EXPECT_EQ(errorOf(yaml("rows: 2\n   cols: 3\n   dt: d", "[ 1., 0., 1., 0., 1., 1. ]")), wrong);
  EXPECT_EQ(errorOf(yaml("rows: \"3\"\n   cols: 3\n   dt: d")), wrong);
  EXPECT_EQ(errorOf("%YAML:1.0\n---\ncamera_matrix: [ 1, 2, 3 ]\n"), wrong);
  EXPECT_EQ(errorOf("%YAML:1.0\n---\ncamera_matrix: 5\n"), wrong);
  // Three channels: 27 values that would otherwise pass as a 3 × 3 matrix.
  std::string ones = "1";
  for (int i = 1; i < 27; ++i) ones += ", 1";
  EXPECT_EQ(errorOf(R"({"K": {"type_id": "opencv-matrix", "rows": 3, "cols": 3, "dt": "3d",
                "data": [)" +
                    ones + "]}}"),
            wrong);
  // Fewer values than the declared size: OpenCV's own check, reported as a parse error.
  const std::string few = errorOf(yaml("rows: 3\n   cols: 3\n   dt: d", "[ 1., 2. ]"));
  EXPECT_EQ(few.rfind(kFile + "cannot parse it (", 0), 0u) << few;
  const std::string matrix = "[ 5., 0., 1., 0., 5., 1., 0., 0., 1. ]";
  EXPECT_EQ(errorOf(yaml("rows: 3\n   cols: 3\n   dt: d", matrix,
                         "image_width: \"640\"\nimage_height: 360\n")),
            kFile + "image_width must be a positive integer");
  EXPECT_EQ(errorOf(yaml("rows: 3\n   cols: 3\n   dt: d", matrix,
                         "image_width: 640\nimage_height: -360\n")),
            kFile + "image_height must be a positive integer");
}

TEST(CameraIntrinsics, NanInfAndNegativeFocalLengthsAreRejected) {
  const std::string bad = kFile + "camera_matrix needs positive, finite focal lengths";
  for (const char* fx : {".nan", ".inf", "-500.", "0."}) {
    EXPECT_EQ(errorOf(yaml("rows: 3\n   cols: 3\n   dt: d",
                           std::string("[ ") + fx + ", 0., 319.5, 0., 500., 179.5, 0., 0., 1. ]")),
              bad)
        << fx;
  }
}
