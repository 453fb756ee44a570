#pragma once
// A video file read with FFmpeg (libavformat + libavcodec + libswscale): the first video
// stream decoded into 8-bit BGR frames with their presentation timestamps in the stream's
// time base, so that a variable frame rate clip (a phone's) keeps its timing. The audio
// streams are not decoded: their packets are kept, unchanged, for VideoFileWriter to copy
// (camctl-ar's audio passthrough).
//
// A frame that fails to decode (a corrupt packet mid-video) is skipped and counted, not
// fatal. A file that is not a video, has no video stream, or whose codec this FFmpeg cannot
// decode is a camctl::Error naming the file (and the codec).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

struct AVFormatContext;
struct AVCodecContext;
struct AVFrame;
struct AVPacket;
struct SwsContext;

namespace camctl::common {

struct AvPacketFree {
  void operator()(AVPacket* packet) const noexcept;
};
// A demuxed packet of a copied stream (its stream_index is the input's).
using CopiedPacket = std::unique_ptr<AVPacket, AvPacketFree>;

struct VideoFrame {
  cv::Mat bgr;           // 8-bit, 3 channels
  std::int64_t pts = 0;  // in timeBase() units, strictly increasing
};

class VideoFileReader {
 public:
  // Opens `path` and its first video stream; throws camctl::Error naming it.
  explicit VideoFileReader(const std::filesystem::path& path);
  ~VideoFileReader();
  VideoFileReader(const VideoFileReader&) = delete;
  VideoFileReader& operator=(const VideoFileReader&) = delete;

  // The next frame; false at the end of the stream. Packets of the copied streams demuxed
  // on the way are kept for takeCopiedPackets().
  bool read(VideoFrame& frame);
  // The copied streams' packets demuxed since the last call, in file order.
  std::vector<CopiedPacket> takeCopiedPackets();

  cv::Size size() const { return _size; }
  // The video stream's time base (seconds per pts unit) as num / den.
  int timeBaseNum() const;
  int timeBaseDen() const;
  double seconds(std::int64_t pts) const;
  // Average frame rate (from the container; 0 when unknown).
  double fps() const;
  // The container's frame count (0 when it does not say).
  long frameCount() const;
  // Clockwise rotation a player applies (display matrix metadata), degrees; frames are
  // returned as stored.
  int rotation() const { return _rotation; }
  std::string codecName() const;
  // Frames (packets) that failed to decode and were skipped.
  long skippedFrames() const { return _skipped; }
  const std::filesystem::path& path() const { return _path; }

  // For VideoFileWriter's stream copy: the container and the indices of the copied (audio)
  // streams in it.
  const AVFormatContext* format() const { return _format; }
  const std::vector<int>& copiedStreams() const { return _copied; }

 private:
  void open();
  void release() noexcept;
  [[noreturn]] void fail(const std::string& why) const;
  bool receiveFrame(VideoFrame& frame);
  bool sendPacket(AVPacket* packet);
  void convert(const AVFrame& decoded, VideoFrame& frame);

  std::filesystem::path _path;
  AVFormatContext* _format = nullptr;
  AVCodecContext* _decoder = nullptr;
  AVFrame* _decoded = nullptr;
  AVPacket* _packet = nullptr;
  SwsContext* _scaler = nullptr;
  int _stream = -1;
  std::vector<int> _copied;
  std::vector<CopiedPacket> _pending;
  cv::Size _size;
  int _rotation = 0;
  long _skipped = 0;
  bool _drained = false;  // the decoder was sent the end of stream
  std::int64_t _lastPts = 0;
  bool _anyFrame = false;
};

}  // namespace camctl::common
