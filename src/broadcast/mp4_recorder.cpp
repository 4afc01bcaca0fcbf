#include "mesen/broadcast/mp4_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <string_view>
#include <system_error>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace mesen::broadcast {
namespace {

// How long the virtual clock waits for room in the queue before it drops a frame after all.
constexpr auto kVirtualClockWait = std::chrono::seconds(30);
constexpr int64_t kAudioBitRate = 128000;

std::string av_message(int error) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(error, text, sizeof text);
  return text;
}

}  // namespace

void check_recording_options(const RecordingOptions& o) {
  if (o.width_px < 16 || o.height_px < 16 || o.width_px % 2 || o.height_px % 2 || o.width_px > 7680 || o.height_px > 4320)
    throw RecordingError("--record-size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                         ": H.264 needs an even width and height, 16 … 7680 by 16 … 4320");
  if (o.fps < 1 || o.fps > 120) throw RecordingError("--record-fps " + std::to_string(o.fps) + ": 1 … 120 frames a second");
  if (o.crf < 0 || o.crf > 51) throw RecordingError("--crf " + std::to_string(o.crf) + ": x264's CRF is 0 … 51");
  if (o.audio_rate_hz < 0) throw RecordingError("recording: a negative audio rate");
  if (o.queue_frames < 1) throw RecordingError("recording: the queue needs at least one frame");
}

struct Mp4Recorder::Codecs {
  AVFormatContext* format = nullptr;
  AVCodecContext* video = nullptr;
  AVCodecContext* audio = nullptr;
  AVStream* video_stream = nullptr;
  AVStream* audio_stream = nullptr;
  AVFrame* yuv = nullptr;
  AVFrame* pcm = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::vector<float> audio_fifo;  // the encoder thread's: samples not yet in an AAC frame
  int64_t audio_pts = 0, last_video_pts = -1;
  bool failed = false;

  ~Codecs() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&pcm);
    av_frame_free(&yuv);
    avcodec_free_context(&audio);
    avcodec_free_context(&video);
    if (format && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
  }

  // Every packet the encoder has ready, into the file. 0, or FFmpeg's error.
  int drain(AVCodecContext* codec, AVStream* stream) {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return 0;
      if (r < 0) return r;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format, packet); w < 0) return w;
    }
  }

  // Whole AAC frames of the fifo (and, at the end, what is left as a short last frame).
  int encode_audio(bool last) {
    if (!audio) return 0;
    const size_t frame = size_t(audio->frame_size);
    size_t used = 0;
    int r = 0;
    while (r == 0 && (audio_fifo.size() - used >= frame || (last && audio_fifo.size() > used))) {
      const size_t n = std::min(frame, audio_fifo.size() - used);
      if ((r = av_frame_make_writable(pcm)) < 0) break;
      pcm->nb_samples = int(n);
      std::copy_n(audio_fifo.begin() + std::ptrdiff_t(used), n, reinterpret_cast<float*>(pcm->data[0]));
      pcm->pts = audio_pts;
      audio_pts += int64_t(n);
      used += n;
      if ((r = avcodec_send_frame(audio, pcm)) < 0) break;
      r = drain(audio, audio_stream);
    }
    audio_fifo.erase(audio_fifo.begin(), audio_fifo.begin() + std::ptrdiff_t(used));
    return r;
  }
};

Mp4Recorder::Mp4Recorder(RecordingOptions options) : options_(std::move(options)), codecs_(std::make_unique<Codecs>()) {
  check_recording_options(options_);
  const std::string path = options_.path.string();
  const auto refuse = [&](const std::string& what) { throw RecordingError(path + ": " + what); };
  av_log_set_level(AV_LOG_ERROR);  // x264's and the muxer's chatter stays out of the show's output
  Codecs& c = *codecs_;
  if (avformat_alloc_output_context2(&c.format, nullptr, "mp4", path.c_str()) < 0 || !c.format)
    refuse("FFmpeg cannot make an MP4 file");

  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) refuse("this FFmpeg has no libx264 encoder");
  c.video = avcodec_alloc_context3(h264);
  c.video->width = int(options_.width_px);
  c.video->height = int(options_.height_px);
  c.video->time_base = AVRational{1, options_.fps};
  c.video->framerate = AVRational{options_.fps, 1};
  c.video->pix_fmt = AV_PIX_FMT_YUV420P;
  c.video->gop_size = options_.fps;  // a key frame, and so a fragment, every second
  c.video->thread_count = 2;
  // No B-frames: a fragmented file has no edit list to take out their reordering delay, and the
  // picture would start two frames after the sound.
  c.video->max_b_frames = 0;
  // swscale's RGB to YUV is BT.601's, in the limited range: say so, so players convert back alike.
  c.video->colorspace = AVCOL_SPC_SMPTE170M;
  c.video->color_primaries = AVCOL_PRI_BT709;
  c.video->color_trc = AVCOL_TRC_IEC61966_2_1;
  c.video->color_range = AVCOL_RANGE_MPEG;
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.video->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* video_options = nullptr;
  av_dict_set(&video_options, "preset", options_.preset.c_str(), 0);
  av_dict_set(&video_options, "crf", std::to_string(options_.crf).c_str(), 0);
  const int opened = avcodec_open2(c.video, h264, &video_options);
  av_dict_free(&video_options);
  if (opened < 0) refuse("x264 would not open (preset '" + options_.preset + "'? x264's are ultrafast … placebo): " + av_message(opened));
  c.video_stream = avformat_new_stream(c.format, nullptr);
  avcodec_parameters_from_context(c.video_stream->codecpar, c.video);
  c.video_stream->time_base = c.video->time_base;

  if (options_.audio_rate_hz > 0) {
    const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (!aac) refuse("this FFmpeg has no AAC encoder");
    c.audio = avcodec_alloc_context3(aac);
    c.audio->sample_fmt = AV_SAMPLE_FMT_FLTP;
    c.audio->sample_rate = options_.audio_rate_hz;
    av_channel_layout_default(&c.audio->ch_layout, 1);
    c.audio->bit_rate = kAudioBitRate;
    c.audio->time_base = AVRational{1, options_.audio_rate_hz};
    if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.audio->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (const int r = avcodec_open2(c.audio, aac, nullptr); r < 0)
      refuse("the AAC encoder would not open at " + std::to_string(options_.audio_rate_hz) + " Hz: " + av_message(r));
    c.audio_stream = avformat_new_stream(c.format, nullptr);
    avcodec_parameters_from_context(c.audio_stream->codecpar, c.audio);
    c.audio_stream->time_base = c.audio->time_base;
    c.pcm = av_frame_alloc();
    c.pcm->format = c.audio->sample_fmt;
    c.pcm->nb_samples = c.audio->frame_size;
    c.pcm->sample_rate = c.audio->sample_rate;
    av_channel_layout_copy(&c.pcm->ch_layout, &c.audio->ch_layout);
    if (av_frame_get_buffer(c.pcm, 0) < 0) refuse("no memory for an audio frame");
  }

  if (const int r = avio_open(&c.format->pb, path.c_str(), AVIO_FLAG_WRITE); r < 0) refuse("cannot write the file: " + av_message(r));
  AVDictionary* mux_options = nullptr;
  // Fragmented: a moof per key frame after an empty moov, so the file plays however it ends.
  av_dict_set(&mux_options, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  const int header = avformat_write_header(c.format, &mux_options);
  av_dict_free(&mux_options);
  if (header < 0) refuse("cannot write the MP4 header: " + av_message(header));

  c.yuv = av_frame_alloc();
  c.yuv->format = AV_PIX_FMT_YUV420P;
  c.yuv->width = c.video->width;
  c.yuv->height = c.video->height;
  if (av_frame_get_buffer(c.yuv, 0) < 0) refuse("no memory for a video frame");
  c.packet = av_packet_alloc();
  c.sws = sws_getContext(c.video->width, c.video->height, AV_PIX_FMT_RGBA, c.video->width, c.video->height,
                         AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!c.packet || !c.sws) refuse("no memory for the encoder");

  const size_t frame_bytes = size_t(options_.width_px) * options_.height_px * 4;
  buffers_.resize(options_.queue_frames);
  for (uint32_t k = 0; k < options_.queue_frames; ++k) {
    buffers_[k].resize(frame_bytes);
    free_.push_back(k);
  }
  queue_.reserve(options_.queue_frames);
  audio_in_.reserve(size_t(options_.audio_rate_hz) * 2);
  c.audio_fifo.reserve(size_t(options_.audio_rate_hz) * 2);
  thread_ = std::thread(&Mp4Recorder::encode_loop, this);
}

Mp4Recorder::~Mp4Recorder() { finish(); }

bool Mp4Recorder::add_video(std::span<const uint8_t> rgba, uint64_t index) {
  if (rgba.size() != buffers_.front().size()) {
    fail("a frame of " + std::to_string(rgba.size()) + " bytes, not the recording's size");
    return false;
  }
  uint32_t buffer = 0;
  {
    std::unique_lock lock(mutex_);
    const auto has_room = [&] { return !free_.empty() || stopped_; };
    if (stopping_ || stopped_ || (options_.drop_when_busy ? !has_room() : !room_.wait_for(lock, kVirtualClockWait, has_room)) ||
        free_.empty()) {
      ++stats_.frames_dropped;
      return false;
    }
    buffer = free_.back();
    free_.pop_back();
  }
  std::copy(rgba.begin(), rgba.end(), buffers_[buffer].begin());
  {
    const std::lock_guard lock(mutex_);
    queue_.push_back(Queued{buffer, index});
  }
  work_.notify_one();
  return true;
}

void Mp4Recorder::add_audio(std::span<const float> samples) {
  if (options_.audio_rate_hz <= 0) return;
  const std::lock_guard lock(mutex_);
  if (stopping_ || stopped_) return;
  audio_in_.insert(audio_in_.end(), samples.begin(), samples.end());
  stats_.audio_samples += samples.size();
}

void Mp4Recorder::fail(const std::string& what) {
  const std::lock_guard lock(mutex_);
  if (error_.empty()) error_ = what;
}

void Mp4Recorder::encode_loop() {
  Codecs& c = *codecs_;
  const std::string path = options_.path.string();
  const auto failed_with = [&](const char* step, int r) {
    c.failed = true;
    fail(path + ": " + step + ": " + av_message(r) + " (the file holds what was written before)");
  };
  for (;;) {
    Queued item{};
    bool have = false;
    {
      std::unique_lock lock(mutex_);
      work_.wait(lock, [&] { return !queue_.empty() || stopping_; });
      c.audio_fifo.insert(c.audio_fifo.end(), audio_in_.begin(), audio_in_.end());
      audio_in_.clear();
      if (!queue_.empty()) {
        item = queue_.front();
        queue_.erase(queue_.begin());
        have = true;
      } else if (stopping_) {
        break;
      }
    }
    if (!have) continue;
    bool encoded = false;
    try {
      if (!c.failed && int64_t(item.index) > c.last_video_pts) {
        int r = av_frame_make_writable(c.yuv);
        if (r >= 0) {
          const uint8_t* source[1] = {buffers_[item.buffer].data()};
          const int stride[1] = {int(options_.width_px) * 4};
          sws_scale(c.sws, source, stride, 0, int(options_.height_px), c.yuv->data, c.yuv->linesize);
          c.yuv->pts = int64_t(item.index);
          c.last_video_pts = c.yuv->pts;
          r = avcodec_send_frame(c.video, c.yuv);
        }
        if (r >= 0) r = c.drain(c.video, c.video_stream);
        if (r < 0) failed_with("encoding or writing video", r);
        encoded = r >= 0;
        if (encoded && (r = c.encode_audio(false)) < 0) failed_with("encoding or writing audio", r);
      }
    } catch (const std::exception& e) {
      c.failed = true;
      fail(path + ": the encoder stopped: " + e.what());
    }
    {
      const std::lock_guard lock(mutex_);
      free_.push_back(item.buffer);
      ++(encoded ? stats_.frames_encoded : stats_.frames_dropped);
      if (c.format->pb) stats_.bytes = uint64_t(std::max<int64_t>(0, avio_tell(c.format->pb)));
    }
    room_.notify_one();
  }
  if (!c.failed) {
    int r = c.encode_audio(true);
    if (r >= 0 && (r = avcodec_send_frame(c.video, nullptr)) >= 0) r = c.drain(c.video, c.video_stream);
    if (r >= 0 && c.audio && (r = avcodec_send_frame(c.audio, nullptr)) >= 0) r = c.drain(c.audio, c.audio_stream);
    if (r >= 0) r = av_write_trailer(c.format);
    if (r < 0) failed_with("finishing the file", r);
  }
  const std::lock_guard lock(mutex_);
  stopped_ = true;
  room_.notify_all();
}

std::string Mp4Recorder::finish() {
  {
    const std::lock_guard lock(mutex_);
    if (finished_) return error_;
    stopping_ = true;
  }
  work_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (codecs_->format && codecs_->format->pb) avio_closep(&codecs_->format->pb);
  std::error_code ec;
  const auto size = std::filesystem::file_size(options_.path, ec);
  const std::lock_guard lock(mutex_);
  if (!ec) stats_.bytes = size;
  finished_ = true;
  return error_;
}

Mp4Recorder::Stats Mp4Recorder::stats() const {
  const std::lock_guard lock(mutex_);
  return stats_;
}

std::string Mp4Recorder::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace mesen::broadcast
