#pragma once
// A video (.mp4, .mkv or .avi) encoded with FFmpeg's libavcodec (H.264 through libx264 by
// default, MPEG-4 part 2 for old players) and muxed with libavformat into the temporary of
// an AtomicOutput. The one video writer of the programs (camctl-view, camctl-ar,
// camctl-make-sample-video).
//
// Write errors are detected where they happen: every av_* write and close is checked
// (libavformat's I/O layer retries short writes and keeps the first error, which the next
// write, the trailer and the flush return), so a full disk or RLIMIT_FSIZE is a
// camctl::Error ("the video is incomplete (disk full?): ...") and the AtomicOutput then
// removes the file. That makes the old reopen-and-decode check after closing redundant;
// what is kept of it is the cheap test that an MP4's boxes tile the file and include the
// index (no decoding).
//
// The frames' timestamps are the caller's (camctl-ar passes the input's, in its time base,
// so variable frame rate clips keep their timing) or a constant frame rate. Streams of a
// VideoFileReader can be copied unchanged alongside (camctl-ar's audio passthrough:
// packets interleaved by timestamp with av_interleaved_write_frame).
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camctl/AtomicOutput.h"
#include "common/VideoFileReader.h"

struct AVFormatContext;
struct AVCodecContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct SwsContext;

namespace camctl::common {

enum class VideoCodec { H264, Mpeg4 };
const char* videoCodecName(VideoCodec codec);  // "h264", "mpeg4"

struct VideoEncoding {
  VideoCodec codec = VideoCodec::H264;
  int crf = 20;                     // h264: x264's constant rate factor (0 lossless ... 51)
  std::string preset = "veryfast";  // h264: x264's speed preset
  int mpeg4Quality = 3;             // mpeg4: the constant quantizer (2 best ... 31)
};

struct VideoWriterSettings {
  VideoEncoding encoding;
  double fps = 30.0;  // the frame rate (the nominal one when the frames carry timestamps)
  // > 0: write(frame, pts) takes timestamps in this time base (seconds = pts * num / den);
  // not in AVI, which stores a constant rate only.
  int timeBaseNum = 0, timeBaseDen = 0;
  // Copies these streams (audio) of the reader unchanged, and its video's rotation.
  const VideoFileReader* copyFrom = nullptr;
};

class VideoFileWriter {
 public:
  // Opens output.temporary(); throws camctl::Error (output.fail) for odd sides (4:2:0 chroma
  // works on 2x2 blocks), a container that cannot hold the codec or a copied stream's codec
  // (e.g. PCM audio in .mp4), or an encoder this FFmpeg lacks.
  VideoFileWriter(const AtomicOutput& output, cv::Size size, const VideoWriterSettings& settings);
  // Constant frame rate, no copied streams.
  VideoFileWriter(const AtomicOutput& output, double fps, cv::Size size,
                  const VideoEncoding& encoding = {});
  ~VideoFileWriter();
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;

  // `bgr` is 8-bit, 3 channels, of the constructor's size. Without a time base the frame
  // is shown at frames() / fps; with one, at `pts` (made to grow strictly).
  void write(const cv::Mat& bgr);
  void write(const cv::Mat& bgr, std::int64_t pts);
  // Writes the copied streams' packets (VideoFileReader::takeCopiedPackets); callable from
  // another thread than write()'s (the muxer is locked).
  void copy(std::vector<CopiedPacket> packets);
  // Flushes the encoder and writes the container's index: the file is complete only now.
  // Throws camctl::Error (output.fail: "the video is incomplete (disk full?) ...").
  void finish();
  // Closes the file without finishing it (before the temporary is removed after an error).
  void close() noexcept;

  long frames() const { return _frames; }
  long copiedPackets() const { return _copiedPackets; }

 private:
  void openEncoder(cv::Size size, const VideoWriterSettings& settings);
  void addCopiedStreams(const VideoFileReader& reader);
  void encode(const AVFrame* frame);
  void mux(AVPacket* packet);
  [[noreturn]] void writeFailed(const std::string& what, int code) const;

  const AtomicOutput& _output;
  AVFormatContext* _format = nullptr;
  AVCodecContext* _encoder = nullptr;
  AVStream* _video = nullptr;
  AVFrame* _frame = nullptr;
  AVPacket* _packet = nullptr;
  SwsContext* _scaler = nullptr;
  std::mutex _muxing;
  struct Copied {
    int input, output;
    int inNum, inDen;  // the input stream's time base
  };
  std::vector<Copied> _copied;
  long _frames = 0, _copiedPackets = 0;
  std::int64_t _lastPts = 0;  // in the encoder's time base
  bool _constantRate = true;  // write()'s timestamps ignored (none given, or AVI)
  struct {
    int num = 1, den = 30;
  } _timeBase;  // write()'s timestamps
};

}  // namespace camctl::common
