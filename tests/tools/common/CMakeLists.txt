# camctl_common, the tools' shared code: the command-line conventions (common/CliApp, CLI11
# with the camctl conventions; the strict value parsers; runTool's one-line errors), the
# camera paths, ImageIO and the readers of correspondences, card.json and intrinsics on
# hostile text; runTool's cleanup of output temporaries on signals; the video files
# (VideoFileReader, VideoFileWriter) on clips made with Debian's ffmpeg CLI; PlanarTarget
# (any image as a tag-less card) on a real photograph; PlanningScene (what the tools plan on:
# a level's brushes, opaque faces and seeds; OpenArena data, a declared test dependency).
camctl_add_test(test_tools_common
  SOURCES ValueParsersTest.cpp CliAppTest.cpp CameraPathTest.cpp ImageIOTest.cpp RunToolTest.cpp
          ProgressBarTest.cpp
          CorrespondenceFilesTest.cpp MarkerCardTest.cpp CameraIntrinsicsTest.cpp PlanarTargetTest.cpp
          VideoFileReaderTest.cpp VideoFileWriterTest.cpp PlanningSceneTest.cpp
  LIBS camctl_common camctl_test_support camctl_test_data ${OpenCV_LIBS})
# PlanarTargetTest reads python3-skimage's photographs (tests/support/SkimageData.h).
target_compile_definitions(test_tools_common PRIVATE
  CAMCTL_SKIMAGE_DATA_DIR="${CAMCTL_SKIMAGE_DATA_DIR}")
