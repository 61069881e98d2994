// Video packets in an MP4, read back with libavformat: how many frames a movie really holds
// (-1 when the file does not open, i.e. it is not playable). Shared by the movie tests.
#pragma once

#include <filesystem>

extern "C" {
#include <libavformat/avformat.h>
}

namespace gp::test {

inline long mp4_video_frames(const std::filesystem::path& mp4) {
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, mp4.c_str(), nullptr, nullptr) < 0) return -1;
  avformat_find_stream_info(fmt, nullptr);
  long frames = 0;
  AVPacket* pkt = av_packet_alloc();
  while (av_read_frame(fmt, pkt) >= 0) {
    if (fmt->streams[pkt->stream_index]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) ++frames;
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  avformat_close_input(&fmt);
  return frames;
}

}  // namespace gp::test
