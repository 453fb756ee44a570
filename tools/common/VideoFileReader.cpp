#include "common/VideoFileReader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <system_error>

#include "camctl/Error.h"
#include "common/FfmpegSupport.h"

namespace camctl::common {

namespace {

bool isFullRangeFormat(int format) {
  return format == AV_PIX_FMT_YUVJ420P || format == AV_PIX_FMT_YUVJ422P ||
         format == AV_PIX_FMT_YUVJ444P || format == AV_PIX_FMT_YUVJ440P ||
         format == AV_PIX_FMT_YUVJ411P;
}

std::string codecDescription(const AVCodecParameters& codec) {
  if (codec.codec_id != AV_CODEC_ID_NONE) return avcodec_get_name(codec.codec_id);
  return "fourcc '" + ffmpeg::fourcc(codec.codec_tag) + "'";
}

}  // namespace

void AvPacketFree::operator()(AVPacket* packet) const noexcept {
  av_packet_free(&packet);
}

VideoFileReader::VideoFileReader(const std::filesystem::path& path) : _path(path) {
  ffmpeg::quietLog();
  // A constructor that throws runs no destructor: what was opened so far is released here.
  try {
    open();
  } catch (...) {
    release();
    throw;
  }
}

void VideoFileReader::open() {
  const std::filesystem::path& path = _path;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) fail("no such file");
  const std::string notVideo = "cannot decode it (not a video, or corrupt";
  if (int r = avformat_open_input(&_format, path.c_str(), nullptr, nullptr); r < 0) {
    _format = nullptr;
    fail(notVideo + ": " + ffmpeg::errorText(r) + ")");
  }
  if (int r = avformat_find_stream_info(_format, nullptr); r < 0)
    fail(notVideo + ": " + ffmpeg::errorText(r) + ")");
  std::string streams;
  for (unsigned i = 0; i < _format->nb_streams; ++i) {
    AVStream* stream = _format->streams[i];
    const AVMediaType type = stream->codecpar->codec_type;
    streams += std::string(streams.empty() ? "" : ", ") + codecDescription(*stream->codecpar) +
               " " + (av_get_media_type_string(type) ? av_get_media_type_string(type) : "data");
    // The first video stream (not a cover picture) is decoded; audio is copied.
    if (type == AVMEDIA_TYPE_VIDEO && _stream < 0 &&
        !(stream->disposition & AV_DISPOSITION_ATTACHED_PIC))
      _stream = static_cast<int>(i);
    else if (type == AVMEDIA_TYPE_AUDIO)
      _copied.push_back(static_cast<int>(i));
    else
      stream->discard = AVDISCARD_ALL;
  }
  if (_stream < 0)
    fail("cannot decode it: it has no video stream" +
         (streams.empty() ? std::string() : " (streams: " + streams + ")"));
  const AVStream* stream = _format->streams[_stream];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec)
    fail("cannot decode it: its video codec (" + codecDescription(*stream->codecpar) +
         ") is not supported by this FFmpeg");
  _decoder = avcodec_alloc_context3(codec);
  _decoded = av_frame_alloc();
  _packet = av_packet_alloc();
  if (!_decoder || !_decoded || !_packet) fail("out of memory");
  if (int r = avcodec_parameters_to_context(_decoder, stream->codecpar); r < 0)
    fail("cannot decode it: " + ffmpeg::errorText(r));
  _decoder->pkt_timebase = stream->time_base;
  _decoder->thread_count = 0;  // as many as the machine has cores
  if (int r = avcodec_open2(_decoder, codec, nullptr); r < 0)
    fail("cannot decode its " + codecDescription(*stream->codecpar) +
         " video: " + ffmpeg::errorText(r));
  _size = cv::Size(stream->codecpar->width, stream->codecpar->height);
  if (_size.width <= 0 || _size.height <= 0)
    fail("cannot decode it: its video stream has no frame size");
  if (const std::uint8_t* matrix =
          av_stream_get_side_data(stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr)) {
    // av_display_rotation_get: counterclockwise degrees; players turn clockwise by it.
    const double degrees = -av_display_rotation_get(reinterpret_cast<const std::int32_t*>(matrix));
    if (std::isfinite(degrees))
      _rotation = ((static_cast<int>(std::lround(degrees)) % 360) + 360) % 360;
  }
}

VideoFileReader::~VideoFileReader() {
  release();
}

void VideoFileReader::release() noexcept {
  sws_freeContext(_scaler);
  _scaler = nullptr;
  av_packet_free(&_packet);
  av_frame_free(&_decoded);
  avcodec_free_context(&_decoder);
  avformat_close_input(&_format);
}

void VideoFileReader::fail(const std::string& why) const {
  throw Error("video '" + _path.string() + "': " + why);
}

int VideoFileReader::timeBaseNum() const {
  return _format->streams[_stream]->time_base.num;
}

int VideoFileReader::timeBaseDen() const {
  return _format->streams[_stream]->time_base.den;
}

double VideoFileReader::seconds(std::int64_t pts) const {
  return static_cast<double>(pts) * av_q2d(_format->streams[_stream]->time_base);
}

double VideoFileReader::fps() const {
  const AVStream* stream = _format->streams[_stream];
  const AVRational rate =
      stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
  return rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0.0;
}

long VideoFileReader::frameCount() const {
  return static_cast<long>(_format->streams[_stream]->nb_frames);
}

std::string VideoFileReader::codecName() const {
  return codecDescription(*_format->streams[_stream]->codecpar);
}

std::vector<CopiedPacket> VideoFileReader::takeCopiedPackets() {
  return std::exchange(_pending, {});
}

bool VideoFileReader::read(VideoFrame& frame) {
  for (;;) {
    if (receiveFrame(frame)) return true;
    if (_drained) return false;
    const int r = av_read_frame(_format, _packet);
    if (r < 0) {
      // The end of the file, or an unreadable tail: the frames decoded so far stand.
      sendPacket(nullptr);
      _drained = true;
      continue;
    }
    if (_packet->stream_index == _stream) {
      sendPacket(_packet);
    } else if (_format->streams[_packet->stream_index]->discard != AVDISCARD_ALL) {
      _pending.emplace_back(av_packet_clone(_packet));
      if (!_pending.back()) fail("out of memory");
    }
    av_packet_unref(_packet);
  }
}

bool VideoFileReader::sendPacket(AVPacket* packet) {
  const int r = avcodec_send_packet(_decoder, packet);
  if (r == AVERROR(ENOMEM)) fail("out of memory");
  // A packet the decoder rejects (corrupt data) is a frame skipped; EOF: already flushed.
  if (r < 0 && r != AVERROR_EOF) ++_skipped;
  return r >= 0;
}

bool VideoFileReader::receiveFrame(VideoFrame& frame) {
  for (;;) {
    const int r = avcodec_receive_frame(_decoder, _decoded);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return false;
    if (r == AVERROR(ENOMEM)) fail("out of memory");
    if (r < 0) {  // a frame that failed to decode (threaded decoders report it here)
      ++_skipped;
      continue;
    }
    if (_decoded->decode_error_flags || (_decoded->flags & AV_FRAME_FLAG_CORRUPT)) {
      ++_skipped;  // decoded with errors concealed: damaged, so skipped too
      av_frame_unref(_decoded);
      continue;
    }
    convert(*_decoded, frame);
    std::int64_t pts = _decoded->best_effort_timestamp;
    // Timestamps must grow: a frame without one, or out of order, follows the last.
    if (pts == AV_NOPTS_VALUE) pts = _anyFrame ? _lastPts + 1 : 0;
    if (_anyFrame && pts <= _lastPts) pts = _lastPts + 1;
    frame.pts = _lastPts = pts;
    _anyFrame = true;
    av_frame_unref(_decoded);
    return true;
  }
}

void VideoFileReader::convert(const AVFrame& decoded, VideoFrame& frame) {
  const auto format = static_cast<AVPixelFormat>(decoded.format);
  _scaler = sws_getCachedContext(_scaler, decoded.width, decoded.height, format, decoded.width,
                                 decoded.height, AV_PIX_FMT_BGR24, SWS_BILINEAR, nullptr, nullptr,
                                 nullptr);
  if (!_scaler) {
    const char* name = av_get_pix_fmt_name(format);
    fail("cannot convert its " + std::string(name ? name : "unknown") + " frames to BGR");
  }
  // The frame's own matrix (BT.709 for most HD video) and range; BT.601 when it says none.
  const int matrix = decoded.colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
  const int fullRange = decoded.color_range == AVCOL_RANGE_JPEG || isFullRangeFormat(format);
  sws_setColorspaceDetails(_scaler, sws_getCoefficients(matrix), fullRange,
                           sws_getCoefficients(SWS_CS_DEFAULT), 1, 0, 1 << 16, 1 << 16);
  frame.bgr = cv::Mat(decoded.height, decoded.width, CV_8UC3);  // never a caller's old buffer
  std::uint8_t* planes[1] = {frame.bgr.data};
  const int strides[1] = {static_cast<int>(frame.bgr.step)};
  sws_scale(_scaler, decoded.data, decoded.linesize, 0, decoded.height, planes, strides);
}

}  // namespace camctl::common
