#include "mp4_probe.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace mesen::broadcast::testing {
namespace {

struct Decoder {
  AVCodecContext* codec = nullptr;
  int stream = -1;
  ~Decoder() { avcodec_free_context(&codec); }
};

void open_decoder(AVFormatContext* format, AVMediaType type, Decoder& d, const std::string& path) {
  d.stream = av_find_best_stream(format, type, -1, -1, nullptr, 0);
  if (d.stream < 0) return;
  const AVCodecParameters* parameters = format->streams[d.stream]->codecpar;
  const AVCodec* codec = avcodec_find_decoder(parameters->codec_id);
  if (!codec) throw std::runtime_error(path + ": no decoder");
  d.codec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(d.codec, parameters);
  d.codec->pkt_timebase = format->streams[d.stream]->time_base;
  if (avcodec_open2(d.codec, codec, nullptr) < 0) throw std::runtime_error(path + ": the decoder would not open");
}

}  // namespace

Probed probe_mp4(const std::string& path) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error(path + ": cannot open");
  struct Closer {
    AVFormatContext** f;
    ~Closer() { avformat_close_input(f); }
  } closer{&format};
  if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error(path + ": no stream info");
  Decoder video, audio;
  open_decoder(format, AVMEDIA_TYPE_VIDEO, video, path);
  open_decoder(format, AVMEDIA_TYPE_AUDIO, audio, path);
  Probed probed;
  SwsContext* sws = nullptr;
  if (video.codec) {
    probed.video_codec = video.codec->codec->name;
    probed.width_px = video.codec->width;
    probed.height_px = video.codec->height;
    probed.fps = av_q2d(format->streams[video.stream]->r_frame_rate);
  }
  if (audio.codec) {
    probed.audio_codec = audio.codec->codec->name;
    probed.audio_rate_hz = audio.codec->sample_rate;
  }
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto take = [&](Decoder& d) {
    while (avcodec_receive_frame(d.codec, frame) >= 0) {
      if (&d == &video) {
        ProbedFrame f;
        const AVRational tb = format->streams[d.stream]->time_base;
        f.time_s = frame->best_effort_timestamp == AV_NOPTS_VALUE ? 0.0 : double(frame->best_effort_timestamp) * av_q2d(tb);
        f.thumb_rgb.resize(size_t(kThumbWidth) * kThumbHeight * 3);
        sws = sws_getCachedContext(sws, frame->width, frame->height, AVPixelFormat(frame->format), kThumbWidth, kThumbHeight,
                                   AV_PIX_FMT_RGB24, SWS_AREA, nullptr, nullptr, nullptr);
        uint8_t* out[1] = {f.thumb_rgb.data()};
        const int stride[1] = {kThumbWidth * 3};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, out, stride);
        probed.frames.push_back(std::move(f));
      } else if (frame->format == AV_SAMPLE_FMT_FLTP || frame->format == AV_SAMPLE_FMT_FLT) {
        if (probed.audio.empty() && frame->best_effort_timestamp != AV_NOPTS_VALUE)
          probed.audio_start_s = double(frame->best_effort_timestamp) * av_q2d(format->streams[d.stream]->time_base);
        const float* samples = reinterpret_cast<const float*>(frame->data[0]);
        const int step = frame->format == AV_SAMPLE_FMT_FLT ? frame->ch_layout.nb_channels : 1;
        for (int i = 0; i < frame->nb_samples; ++i) probed.audio.push_back(samples[i * step]);
      }
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    Decoder* d = packet->stream_index == video.stream ? &video : packet->stream_index == audio.stream ? &audio : nullptr;
    if (d && d->codec && avcodec_send_packet(d->codec, packet) >= 0) take(*d);
    av_packet_unref(packet);
  }
  for (Decoder* d : {&video, &audio}) {
    if (!d->codec) continue;
    avcodec_send_packet(d->codec, nullptr);
    take(*d);
  }
  av_frame_free(&frame);
  av_packet_free(&packet);
  sws_freeContext(sws);
  return probed;
}

double thumb_difference(const ProbedFrame& a, const ProbedFrame& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.thumb_rgb.size() && i < b.thumb_rgb.size(); ++i) sum += std::abs(int(a.thumb_rgb[i]) - int(b.thumb_rgb[i]));
  return a.thumb_rgb.empty() ? 0.0 : sum / double(a.thumb_rgb.size());
}

}  // namespace mesen::broadcast::testing
