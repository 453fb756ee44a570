#pragma once
// Writes rendered frames as one image, one image per frame (a printf-style pattern such as
// out_%04d.png) or a video (.mp4/.mkv/.avi, H.264 at 30 fps, common/VideoFileWriter: checked
// before the rename, so a full disk is an error, not a broken file).
//
// Atomic: every file is first written under a hidden temporary name in its final folder
// (".out.tmp-Ab12Cd.png", keeping the extension so that OpenCV picks the encoder or
// container) and renamed only by commit(). A writer destroyed without commit() - an
// exception, a failed frame - removes all its temporaries, so a failed run never leaves a
// partial or half-written output behind. The first temporary is created by the
// constructor, so an unwritable output is reported before anything is rendered.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <osg/Image>

#include "camctl/AtomicOutput.h"
#include "common/ImageSize.h"

namespace camctl::common {
class VideoFileWriter;
}

namespace camctl::view {

class FrameWriter {
 public:
  static constexpr double kVideoFps = 30.0;

  // Throws camctl::Error("cannot write output 'NAME': WHY") for an unsupported extension,
  // a malformed pattern, a missing or read-only folder, or a video OpenCV cannot encode.
  // With a single image name and frameCount > 1 only the last frame is written.
  FrameWriter(const std::string& output, ImageSize size, int frameCount);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Frames must come in order 0, 1, ..., frameCount - 1; `image` is 8-bit RGBA, bottom-up.
  void write(int frame, const osg::Image& image);
  // Moves every file to its final name; throws (and leaves nothing) if that fails.
  void commit();
  // Throws camctl::Error when the output (its first file) is the existing file `input`
  // (camctl::AtomicOutput::refuseInput); empty names are skipped.
  void refuseInput(const std::string& input) const;

  // The final name of frame `frame` (for a pattern), or of the single output file.
  std::string outputName(int frame) const;

 private:
  enum class Kind { Image, Pattern, Video };
  [[noreturn]] void fail(const std::string& why);
  void parsePattern();
  void createTemporary(const std::filesystem::path& final);
  void writeImage(const camctl::AtomicOutput& file, const osg::Image& image);
  void removeTemporaries() noexcept;

  std::string _output;
  ImageSize _size;
  int _frameCount;
  Kind _kind = Kind::Image;
  // Pattern: the text before and after the one %d conversion, %% already unescaped.
  std::string _prefix, _suffix;
  int _digits = 0;
  bool _zeroPad = false;
  std::vector<std::unique_ptr<camctl::AtomicOutput>> _pending;  // one per output file
  std::unique_ptr<common::VideoFileWriter> _video;
  bool _committed = false;
};

}  // namespace camctl::view
