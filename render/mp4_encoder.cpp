#include "mp4_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include <system_error>

#include "yuv420.hpp"

namespace gp::render {
namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct Mp4Encoder::Impl {
  std::filesystem::path path, tmp;
  int width = 0, height = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  long frames = 0;
  bool header_written = false;
  bool done = false;

  [[noreturn]] void fail(const std::string& what, int code) {
    throw Mp4Error("MP4 " + path.string() + ": " + what + (code ? ": " + av_error(code) : std::string()));
  }

  void release() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
      fmt = nullptr;
    }
  }

  // Sends one frame (nullptr = flush) and muxes every packet that comes out.
  void encode(const AVFrame* f) {
    int ret = avcodec_send_frame(enc, f);
    if (ret < 0) fail("sending a frame to the encoder", ret);
    while (true) {
      ret = avcodec_receive_packet(enc, packet);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      if (ret < 0) fail("encoding", ret);
      if (packet->duration == 0) packet->duration = 1;  // one frame, in the encoder's 1/fps time base
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      ret = av_interleaved_write_frame(fmt, packet);  // takes ownership of the packet's data
      if (ret < 0) fail("writing a packet", ret);
    }
  }

  void open(const Mp4Options& opt) {
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
      throw Mp4Error("MP4 " + path.string() + ": width and height must be positive and even for H.264 yuv420p, got " +
                     std::to_string(width) + "x" + std::to_string(height) + " (set render.size to even numbers)");
    if (!(opt.fps > 0)) throw Mp4Error("MP4 " + path.string() + ": fps must be positive");

    // x264 chats at AV_LOG_INFO ("using cpu capabilities…"); keep stderr for errors
    // unless the program chose a level itself.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) throw Mp4Error("MP4 " + path.string() + ": this FFmpeg has no libx264 encoder");

    // The container follows the real name's extension (the temp name ends in ".tmp"); the scene
    // accepts only extensions whose muxer takes H.264 (scene.hpp's kMovieExtensions), and this
    // refuses the rest for callers that bypass it.
    const AVOutputFormat* container = av_guess_format(nullptr, path.c_str(), nullptr);
    if (!container)
      throw Mp4Error("movie " + path.string() + ": libavformat knows no container for the extension '" +
                     path.extension().string() + "'");
    if (avformat_query_codec(container, AV_CODEC_ID_H264, FF_COMPLIANCE_NORMAL) != 1)
      throw Mp4Error("movie " + path.string() + ": the " + container->name + " container does not take H.264");
    int ret = avformat_alloc_output_context2(&fmt, container, nullptr, tmp.c_str());
    if (ret < 0 || !fmt) fail(std::string("creating the ") + container->name + " muxer", ret);
    stream = avformat_new_stream(fmt, nullptr);
    if (!stream) fail("creating the video stream", 0);

    enc = avcodec_alloc_context3(codec);
    if (!enc) fail("allocating the encoder", 0);
    const AVRational rate = av_d2q(opt.fps, 1 << 20);
    enc->width = width;
    enc->height = height;
    enc->pix_fmt = AV_PIX_FMT_YUV420P;
    enc->framerate = rate;
    enc->time_base = av_inv_q(rate);  // one tick per frame: pts = frame number
    enc->gop_size = std::max(1, static_cast<int>(2 * opt.fps));
    enc->thread_count = std::max(1, opt.threads);
    enc->colorspace = AVCOL_SPC_BT709;
    enc->color_primaries = AVCOL_PRI_BT709;
    enc->color_trc = AVCOL_TRC_BT709;
    enc->color_range = AVCOL_RANGE_MPEG;
    enc->chroma_sample_location = AVCHROMA_LOC_CENTER;  // rgba_to_yuv420_bt709 averages 2×2 blocks
    if (fmt->oformat->flags & AVFMT_GLOBALHEADER) enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

    AVDictionary* enc_opts = nullptr;
    av_dict_set(&enc_opts, "preset", opt.preset.c_str(), 0);
    av_dict_set_int(&enc_opts, "crf", opt.crf, 0);
    ret = avcodec_open2(enc, codec, &enc_opts);
    av_dict_free(&enc_opts);
    if (ret < 0) fail("opening libx264", ret);

    ret = avcodec_parameters_from_context(stream->codecpar, enc);
    if (ret < 0) fail("copying codec parameters", ret);
    stream->time_base = enc->time_base;  // a hint; the muxer may change it in write_header
    stream->avg_frame_rate = rate;
    stream->r_frame_rate = rate;

    ret = avio_open(&fmt->pb, tmp.c_str(), AVIO_FLAG_WRITE);
    if (ret < 0) fail("opening " + tmp.string(), ret);
    AVDictionary* mux_opts = nullptr;
    if (std::string(container->name) == "mp4" || std::string(container->name) == "mov")
      av_dict_set(&mux_opts, "movflags", "+faststart", 0);  // index first: playable while streaming
    ret = avformat_write_header(fmt, &mux_opts);
    av_dict_free(&mux_opts);
    if (ret < 0) fail("writing the header", ret);
    header_written = true;

    frame = av_frame_alloc();
    packet = av_packet_alloc();
    if (!frame || !packet) fail("allocating frame buffers", 0);
    frame->format = AV_PIX_FMT_YUV420P;
    frame->width = width;
    frame->height = height;
    ret = av_frame_get_buffer(frame, 0);
    if (ret < 0) fail("allocating the frame", ret);
  }
};

Mp4Encoder::Mp4Encoder(const std::filesystem::path& path, int width, int height, const Mp4Options& opt)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->tmp = path;
  impl_->tmp += ".tmp";
  impl_->width = width;
  impl_->height = height;
  try {
    impl_->open(opt);
  } catch (...) {
    impl_->release();
    std::error_code ec;
    std::filesystem::remove(impl_->tmp, ec);
    impl_->done = true;
    throw;
  }
}

Mp4Encoder::~Mp4Encoder() {
  try {
    finish();
  } catch (...) {
    // Destructors must not throw; finish() already removed what it could not complete.
  }
}

void Mp4Encoder::add_frame(const std::uint8_t* rgba) {
  Impl& m = *impl_;
  if (m.done) throw Mp4Error("MP4 " + m.path.string() + ": add_frame after finish");
  int ret = av_frame_make_writable(m.frame);
  if (ret < 0) m.fail("making the frame writable", ret);
  rgba_to_yuv420_bt709(rgba, m.width, m.height,
                       {m.frame->data[0], m.frame->data[1], m.frame->data[2], m.frame->linesize[0], m.frame->linesize[1]});
  m.frame->pts = m.frames;
  m.encode(m.frame);
  ++m.frames;
}

void Mp4Encoder::finish() {
  Impl& m = *impl_;
  if (m.done) return;
  m.done = true;  // first, so an error below can't make a later call retry half-way
  std::error_code ec;
  if (m.frames == 0) {
    m.release();
    std::filesystem::remove(m.tmp, ec);
    return;
  }
  try {
    m.encode(nullptr);  // drain the frames x264 is still holding (lookahead, B-frames)
    const int ret = av_write_trailer(m.fmt);
    if (ret < 0) m.fail("writing the trailer", ret);
  } catch (...) {
    m.release();
    std::filesystem::remove(m.tmp, ec);
    throw;
  }
  m.release();  // closes the file
  std::filesystem::rename(m.tmp, m.path, ec);
  if (ec) throw Mp4Error("MP4: could not rename " + m.tmp.string() + " to " + m.path.string() + ": " + ec.message());
}

long Mp4Encoder::frames() const { return impl_->frames; }
bool Mp4Encoder::finished() const { return impl_->done; }
const std::filesystem::path& Mp4Encoder::path() const { return impl_->path; }

}  // namespace gp::render
