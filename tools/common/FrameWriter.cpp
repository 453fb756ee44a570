#include "common/FrameWriter.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "camctl/Error.h"
#include "common/ImageIO.h"

namespace fs = std::filesystem;

namespace camctl::view {

namespace {

std::string lowerExtension(const std::string& name) {
  std::string extension = fs::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension;
}

bool isVideoExtension(const std::string& extension) {
  return extension == ".mp4" || extension == ".avi";
}

}  // namespace

FrameWriter::FrameWriter(const std::string& output, ImageSize size, int frameCount)
    : _output(output), _size(size), _frameCount(frameCount) {
  const std::string extension = lowerExtension(output);
  if (output.find('%') != std::string::npos) {
    _kind = Kind::Pattern;
    parsePattern();
  } else if (isVideoExtension(extension)) {
    _kind = Kind::Video;
  } else {
    _kind = Kind::Image;
  }
  if (_kind != Kind::Video && (extension.empty() || !cv::haveImageWriter(output))) {
    fail(std::string(_kind == Kind::Pattern ? "a frame pattern needs an image extension"
                                            : "unsupported output format") +
         " (use .png or .jpg, a pattern such as out_%04d.png, .mp4 or .avi)");
  }

  const fs::path first = outputName(0);
  const fs::path temporary = createTemporary(first);
  if (_kind != Kind::Video) return;

  // mp4v (MPEG-4 part 2) is in every FFmpeg build and plays everywhere; the encoder works
  // on 2x2 chroma blocks, so it needs even sides.
  if (size.width % 2 || size.height % 2)
    fail("video needs an even width and height, not " + std::to_string(size.width) + "x" +
         std::to_string(size.height));
  try {
    _video = std::make_unique<cv::VideoWriter>(temporary.string(),
                                               cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                               kVideoFps, cv::Size(size.width, size.height));
  } catch (const cv::Exception& e) {
    fail(std::string("OpenCV cannot create the video: ") + e.what());
  }
  if (!_video->isOpened())
    fail("OpenCV cannot encode MPEG-4 ('mp4v') video into '" + extension + "' files");
}

FrameWriter::~FrameWriter() {
  if (!_committed) removeTemporaries();
}

void FrameWriter::fail(const std::string& why) {
  // The destructor does not run for a constructor that throws: clean up here as well.
  removeTemporaries();
  throw camctl::Error("cannot write output '" + _output + "': " + why);
}

void FrameWriter::parsePattern() {
  // Only "%[0][width]d" and "%%": the pattern is formatted here, never handed to printf,
  // so a stray %s or %n in a file name cannot do harm.
  int conversions = 0;
  std::string* part = &_prefix;
  for (std::size_t i = 0; i < _output.size(); ++i) {
    if (_output[i] != '%') {
      *part += _output[i];
      continue;
    }
    if (i + 1 < _output.size() && _output[i + 1] == '%') {
      *part += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    _zeroPad = j < _output.size() && _output[j] == '0';
    if (_zeroPad) ++j;
    const std::size_t digitsStart = j;
    while (j < _output.size() && std::isdigit(static_cast<unsigned char>(_output[j]))) ++j;
    if (j >= _output.size() || _output[j] != 'd' || j - digitsStart > 2) {
      fail("bad frame pattern: use one %d conversion such as %04d (and %% for a literal %)");
    }
    _digits = digitsStart < j ? std::stoi(_output.substr(digitsStart, j - digitsStart)) : 0;
    ++conversions;
    part = &_suffix;
    i = j;
  }
  if (conversions != 1)
    fail("bad frame pattern: use exactly one %d conversion such as %04d (and %% for a literal %)");
}

std::string FrameWriter::outputName(int frame) const {
  if (_kind != Kind::Pattern) return _output;
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < _digits)
    number.insert(0, _digits - number.size(), _zeroPad ? '0' : ' ');
  return _prefix + number + _suffix;
}

fs::path FrameWriter::createTemporary(const fs::path& final) {
  // Errors name the output as given (a pattern, not one of its frames).
  _pending.push_back(std::make_unique<camctl::AtomicOutput>(final, "output", _output));
  return _pending.back()->temporary();
}

void FrameWriter::refuseInput(const std::string& input) const {
  if (!input.empty()) _pending.front()->refuseInput(input);
}

void FrameWriter::writeImage(const fs::path& file, const osg::Image& image) {
  bool written = false;
  std::string why = "the image encoder failed (disk full?)";
  try {
    written = cv::imwrite(file.string(), osgCamCtl::ImageIO::toBgr(image));
  } catch (const cv::Exception& e) {
    why = e.what();
  }
  if (!written) fail(why);
}

void FrameWriter::write(int frame, const osg::Image& image) {
  if (image.s() != _size.width || image.t() != _size.height)
    fail("frame " + std::to_string(frame) + " has the wrong size");
  switch (_kind) {
    case Kind::Image:
      if (frame == _frameCount - 1) writeImage(_pending.front()->temporary(), image);
      break;
    case Kind::Pattern: {
      const fs::path temporary =
          frame == 0 ? _pending.front()->temporary() : createTemporary(outputName(frame));
      writeImage(temporary, image);
      break;
    }
    case Kind::Video:
      _video->write(osgCamCtl::ImageIO::toBgr(image));
      break;
  }
}

void FrameWriter::commit() {
  if (_kind == Kind::Video) {
    _video->release();  // writes the container's index; the file is complete only now
    std::error_code error;
    if (fs::file_size(_pending.front()->temporary(), error) == 0 || error)
      fail("the video encoder wrote nothing");
  }
  for (std::size_t i = 0; i < _pending.size(); ++i) {
    try {
      _pending[i]->commit();
    } catch (const camctl::Error&) {
      // All or nothing: take back what was already renamed.
      for (std::size_t j = 0; j < i; ++j) {
        std::error_code error;
        fs::remove(_pending[j]->final(), error);
      }
      removeTemporaries();
      throw;
    }
  }
  _committed = true;
  _pending.clear();
}

void FrameWriter::removeTemporaries() noexcept {
  if (_video) _video->release();  // close the file before removing it
  _pending.clear();               // each AtomicOutput removes its temporary
}

}  // namespace camctl::view
