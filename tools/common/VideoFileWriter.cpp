#include "common/VideoFileWriter.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

#include "camctl/Error.h"
#include "common/FfmpegSupport.h"

namespace camctl::common {

namespace {

// An MP4's top-level boxes must tile the file exactly, one of them the index ('moov', which
// FFmpeg writes last): checked here first, so that a truncated file is named without
// FFmpeg's own "moov atom not found" on stderr. Empty when whole, or for other containers.
std::string mp4Incompleteness(const std::filesystem::path& path) {
  if (path.extension() != ".mp4" && path.extension() != ".MP4") return {};
  std::ifstream in(path, std::ios::binary);
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  bool index = false;
  for (std::uint64_t at = 0; at < size;) {
    unsigned char header[16];
    if (size - at < 8 ||
        !in.seekg(static_cast<std::streamoff>(at)).read(reinterpret_cast<char*>(header), 8))
      return "it ends inside a box header";
    auto bigEndian = [&](int from, int count) {
      std::uint64_t value = 0;
      for (int i = from; i < from + count; ++i) value = value << 8 | header[i];
      return value;
    };
    std::uint64_t box = bigEndian(0, 4);
    if (box == 1) {  // a 64-bit size follows the type
      if (!in.read(reinterpret_cast<char*>(header + 8), 8)) return "it ends inside a box header";
      box = bigEndian(8, 8);
    } else if (box == 0) {
      box = size - at;  // the last box runs to the end of the file
    }
    if (box < 8 || box > size - at) return "it ends inside a box (no index written)";
    index = index || std::memcmp(header + 4, "moov", 4) == 0;
    at += box;
  }
  return index ? std::string() : "it has no index (no 'moov' box written)";
}

}  // namespace

const char* videoCodecName(VideoCodec codec) {
  return codec == VideoCodec::H264 ? "h264" : "mpeg4";
}

VideoFileWriter::VideoFileWriter(const AtomicOutput& output, double fps, cv::Size size,
                                 const VideoEncoding& encoding)
    : VideoFileWriter(output, size, VideoWriterSettings{encoding, fps, 0, 0, nullptr}) {}

VideoFileWriter::VideoFileWriter(const AtomicOutput& output, cv::Size size,
                                 const VideoWriterSettings& settings)
    : _output(output) {
  ffmpeg::quietLog();
  if (size.width % 2 || size.height % 2)
    output.fail("video needs an even width and height, not " + std::to_string(size.width) + "x" +
                std::to_string(size.height));
  const std::string extension = output.final().extension().string();
  // The container from the name (the temporary keeps the extension).
  if (avformat_alloc_output_context2(&_format, nullptr, nullptr, output.temporary().c_str()) < 0)
    output.fail("FFmpeg cannot write '" + extension + "' files");
  try {
    openEncoder(size, settings);
    if (settings.copyFrom) addCopiedStreams(*settings.copyFrom);
    if (int r = avio_open(&_format->pb, output.temporary().c_str(), AVIO_FLAG_WRITE); r < 0)
      output.fail("cannot open it for writing: " + ffmpeg::errorText(r));
    if (int r = avformat_write_header(_format, nullptr); r < 0) {
      if (r == AVERROR(EINVAL))
        output.fail("a '" + extension + "' file cannot hold these streams (" +
                    ffmpeg::errorText(r) + ")");
      writeFailed("writing the header failed", r);
    }
  } catch (...) {
    close();
    throw;
  }
}

void VideoFileWriter::openEncoder(cv::Size size, const VideoWriterSettings& settings) {
  const VideoEncoding& encoding = settings.encoding;
  const bool h264 = encoding.codec == VideoCodec::H264;
  const std::string extension = _output.final().extension().string();
  // AVI stores no timestamps, only a frame rate (a gap becomes empty frames): constant there.
  const bool avi = extension == ".avi" || extension == ".AVI";
  const AVCodec* codec = avcodec_find_encoder_by_name(h264 ? "libx264" : "mpeg4");
  if (!codec)
    _output.fail(std::string("this FFmpeg has no ") + (h264 ? "libx264" : "mpeg4") + " encoder");
  if (avformat_query_codec(_format->oformat, codec->id, FF_COMPLIANCE_NORMAL) == 0)
    _output.fail("a '" + extension + "' file cannot hold " + videoCodecName(encoding.codec) +
                 " video");
  _encoder = avcodec_alloc_context3(codec);
  _frame = av_frame_alloc();
  _packet = av_packet_alloc();
  if (!_encoder || !_frame || !_packet) _output.fail("out of memory");
  const AVRational rate = av_d2q(settings.fps > 0.0 ? settings.fps : 30.0, 1 << 20);
  _encoder->width = size.width;
  _encoder->height = size.height;
  _encoder->pix_fmt = AV_PIX_FMT_YUV420P;
  _encoder->framerate = rate;
  _constantRate = avi || settings.timeBaseNum <= 0 || settings.timeBaseDen <= 0;
  if (_constantRate)
    _timeBase = {rate.den, rate.num};  // pts = frame index
  else
    _timeBase = {settings.timeBaseNum, settings.timeBaseDen};
  _encoder->time_base = AVRational{_timeBase.num, _timeBase.den};
  // MPEG-4 part 2 stores the time base in 16 bits: a finer one (e.g. 1/90000) is rounded.
  if (!h264 && _encoder->time_base.den > 65535) _encoder->time_base = {1, 60000};
  // The frames are converted with BT.601's matrix, limited range: say so in the stream.
  _encoder->colorspace = AVCOL_SPC_SMPTE170M;
  _encoder->color_range = AVCOL_RANGE_MPEG;
  _encoder->thread_count = 0;  // x264's frame threads: as many as the machine has cores
  if (_format->oformat->flags & AVFMT_GLOBALHEADER) _encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (h264) {
    av_dict_set(&options, "preset", encoding.preset.c_str(), 0);
    av_dict_set(&options, "crf", std::to_string(encoding.crf).c_str(), 0);
    // AVI stores no timestamps, only an order: no B-frames (their reordering needs them).
    if (avi) av_dict_set(&options, "bf", "0", 0);
  } else {
    _encoder->flags |= AV_CODEC_FLAG_QSCALE;
    _encoder->global_quality = FF_QP2LAMBDA * encoding.mpeg4Quality;
  }
  const int opened = avcodec_open2(_encoder, codec, &options);
  av_dict_free(&options);
  if (opened < 0)
    _output.fail(std::string("cannot open the ") + videoCodecName(encoding.codec) +
                 " encoder: " + ffmpeg::errorText(opened));
  _video = avformat_new_stream(_format, nullptr);
  if (!_video || avcodec_parameters_from_context(_video->codecpar, _encoder) < 0)
    _output.fail("out of memory");
  _video->time_base = _encoder->time_base;
  _video->avg_frame_rate = rate;
  _frame->format = AV_PIX_FMT_YUV420P;
  _frame->width = size.width;
  _frame->height = size.height;
  if (av_frame_get_buffer(_frame, 0) < 0) _output.fail("out of memory");
  _scaler = sws_getContext(size.width, size.height, AV_PIX_FMT_BGR24, size.width, size.height,
                           AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!_scaler) _output.fail("cannot convert BGR frames to YUV 4:2:0");
  const int* bt601 = sws_getCoefficients(SWS_CS_DEFAULT);
  sws_setColorspaceDetails(_scaler, bt601, 1, bt601, 0, 0, 1 << 16, 1 << 16);
}

void VideoFileWriter::addCopiedStreams(const VideoFileReader& reader) {
  const AVFormatContext* input = reader.format();
  const std::string extension = _output.final().extension().string();
  for (int index : reader.copiedStreams()) {
    const AVStream* in = input->streams[index];
    if (avformat_query_codec(_format->oformat, in->codecpar->codec_id, FF_COMPLIANCE_NORMAL) == 0)
      _output.fail("a '" + extension + "' file cannot hold the " +
                   avcodec_get_name(in->codecpar->codec_id) + " audio of '" +
                   reader.path().string() + "' (copied unchanged; write .mkv instead)");
    AVStream* out = avformat_new_stream(_format, nullptr);
    if (!out || avcodec_parameters_copy(out->codecpar, in->codecpar) < 0)
      _output.fail("out of memory");
    out->codecpar->codec_tag = 0;  // the output container's own tag for the codec
    out->time_base = in->time_base;
    out->disposition = in->disposition;
    av_dict_copy(&out->metadata, in->metadata, 0);
    _copied.push_back({index, out->index, in->time_base.num, in->time_base.den});
  }
  // The rotation a player applies to the input applies to the output too.
  const AVStream* video = nullptr;
  for (unsigned i = 0; i < input->nb_streams && !video; ++i)
    if (input->streams[i]->discard != AVDISCARD_ALL &&
        input->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO)
      video = input->streams[i];
  std::size_t bytes = 0;
  if (const std::uint8_t* matrix =
          video ? av_stream_get_side_data(video, AV_PKT_DATA_DISPLAYMATRIX, &bytes) : nullptr) {
    if (std::uint8_t* copy = av_stream_new_side_data(_video, AV_PKT_DATA_DISPLAYMATRIX, bytes))
      std::memcpy(copy, matrix, bytes);
  }
}

VideoFileWriter::~VideoFileWriter() {
  close();
}

void VideoFileWriter::writeFailed(const std::string& what, int code) const {
  _output.fail("the video is incomplete (disk full?): " + what + ": " + ffmpeg::errorText(code));
}

void VideoFileWriter::write(const cv::Mat& bgr) {
  write(bgr, _frames);
}

void VideoFileWriter::write(const cv::Mat& bgr, std::int64_t pts) {
  if (bgr.type() != CV_8UC3 || bgr.cols != _encoder->width || bgr.rows != _encoder->height)
    _output.fail("frame " + std::to_string(_frames) + " is not an 8-bit BGR image of " +
                 std::to_string(_encoder->width) + "x" + std::to_string(_encoder->height));
  if (int r = av_frame_make_writable(_frame); r < 0) _output.fail("out of memory");
  const std::uint8_t* planes[1] = {bgr.data};
  const int strides[1] = {static_cast<int>(bgr.step)};
  sws_scale(_scaler, planes, strides, 0, bgr.rows, _frame->data, _frame->linesize);
  if (_constantRate) pts = _frames;
  pts = av_rescale_q(pts, AVRational{_timeBase.num, _timeBase.den}, _encoder->time_base);
  if (_frames > 0 && pts <= _lastPts) pts = _lastPts + 1;
  _frame->pts = _lastPts = pts;
  encode(_frame);
  ++_frames;
}

void VideoFileWriter::encode(const AVFrame* frame) {
  if (int r = avcodec_send_frame(_encoder, frame); r < 0) writeFailed("encoding failed", r);
  for (;;) {
    const int r = avcodec_receive_packet(_encoder, _packet);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    if (r < 0) writeFailed("encoding failed", r);
    av_packet_rescale_ts(_packet, _encoder->time_base, _video->time_base);
    _packet->stream_index = _video->index;
    mux(_packet);
  }
}

void VideoFileWriter::mux(AVPacket* packet) {
  const std::lock_guard<std::mutex> lock(_muxing);
  // Takes the packet's data (and resets it), buffering to interleave the streams by time.
  if (int r = av_interleaved_write_frame(_format, packet); r < 0)
    writeFailed("writing a packet failed", r);
}

void VideoFileWriter::copy(std::vector<CopiedPacket> packets) {
  for (CopiedPacket& packet : packets) {
    for (const Copied& stream : _copied) {
      if (packet->stream_index != stream.input) continue;
      av_packet_rescale_ts(packet.get(), AVRational{stream.inNum, stream.inDen},
                           _format->streams[stream.output]->time_base);
      packet->stream_index = stream.output;
      packet->pos = -1;
      mux(packet.get());
      ++_copiedPackets;
      break;
    }
  }
}

void VideoFileWriter::finish() {
  encode(nullptr);  // the frames the encoder still holds (x264's lookahead)
  {
    const std::lock_guard<std::mutex> lock(_muxing);
    // The trailer flushes the interleaving queue and writes the index (MP4's 'moov').
    if (int r = av_write_trailer(_format); r < 0) writeFailed("writing the index failed", r);
    avio_flush(_format->pb);
    if (_format->pb->error < 0) writeFailed("writing failed", _format->pb->error);
    if (int r = avio_closep(&_format->pb); r < 0) writeFailed("closing it failed", r);
  }
  if (std::string why = mp4Incompleteness(_output.temporary()); !why.empty())
    _output.fail("the video is incomplete (disk full?): " + why);
}

void VideoFileWriter::close() noexcept {
  if (_format && _format->pb) avio_closep(&_format->pb);
  sws_freeContext(_scaler);
  _scaler = nullptr;
  av_packet_free(&_packet);
  av_frame_free(&_frame);
  avcodec_free_context(&_encoder);
  avformat_free_context(_format);
  _format = nullptr;
}

}  // namespace camctl::common
