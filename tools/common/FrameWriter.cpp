#include "common/FrameWriter.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "camctl/Error.h"
#include "common/ImageIO.h"
#include "common/VideoFileWriter.h"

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
  return extension == ".mp4" || extension == ".mkv" || extension == ".avi";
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

  createTemporary(outputName(0));
  if (_kind == Kind::Video)
    _video = std::make_unique<common::VideoFileWriter>(*_pending.front(), kVideoFps,
                                                       cv::Size(size.width, size.height));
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

void FrameWriter::createTemporary(const fs::path& final) {
  // Errors name the output as given (a pattern, not one of its frames).
  _pending.push_back(std::make_unique<camctl::AtomicOutput>(final, "output", _output));
}

void FrameWriter::refuseInput(const std::string& input) const {
  if (!input.empty()) _pending.front()->refuseInput(input);
}

void FrameWriter::writeImage(const camctl::AtomicOutput& file, const osg::Image& image) {
  // Encoded in memory and written by AtomicOutput, which checks that every byte reaches
  // the disk: cv::imwrite reports success for a PNG cut short by a full disk.
  std::vector<unsigned char> bytes;
  std::string why = "the image encoder failed";
  try {
    if (cv::imencode(file.final().extension().string(), osgCamCtl::ImageIO::toBgr(image), bytes))
      why.clear();
  } catch (const cv::Exception& e) {
    why = e.what();
  }
  if (!why.empty()) fail(why);
  try {
    file.write({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  } catch (const camctl::Error&) {
    removeTemporaries();
    throw;
  }
}

void FrameWriter::write(int frame, const osg::Image& image) {
  if (image.s() != _size.width || image.t() != _size.height)
    fail("frame " + std::to_string(frame) + " has the wrong size");
  switch (_kind) {
    case Kind::Image:
      if (frame == _frameCount - 1) writeImage(*_pending.front(), image);
      break;
    case Kind::Pattern: {
      if (frame > 0) createTemporary(outputName(frame));
      writeImage(*_pending.back(), image);
      break;
    }
    case Kind::Video:
      _video->write(osgCamCtl::ImageIO::toBgr(image));
      break;
  }
}

void FrameWriter::commit() {
  if (_kind == Kind::Video) {
    try {
      _video->finish();
    } catch (const camctl::Error&) {
      removeTemporaries();
      throw;
    }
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
  if (_video) _video->close();  // close the file before removing it
  _pending.clear();             // each AtomicOutput removes its temporary
}

}  // namespace camctl::view
