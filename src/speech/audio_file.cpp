// libsndfile and libsamplerate behind AudioClip.
#include "mesen/speech/audio_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <samplerate.h>
#include <sndfile.h>

namespace mesen::speech {
namespace {

using SndFilePtr = std::unique_ptr<SNDFILE, decltype(&sf_close)>;

constexpr long kMaxFrames = 48000L * 60 * 60 * 4;  // four hours at 48 kHz

// "FLAC" or "WAV" when the file starts as one does, else null.
const char* audio_kind_by_signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[12] = {};
  in.read(head, sizeof head);
  const auto got = in.gcount();
  if (got >= 4 && std::memcmp(head, "fLaC", 4) == 0) return "FLAC";
  if (got >= 12 && std::memcmp(head, "RIFF", 4) == 0 && std::memcmp(head + 8, "WAVE", 4) == 0) return "WAV";
  return nullptr;
}

}  // namespace

AudioClip channel_of(const AudioClip& clip, int channel) {
  AudioClip mono;
  mono.sample_rate_hz = clip.sample_rate_hz;
  mono.channels = 1;
  mono.samples.resize(clip.frames());
  for (std::size_t f = 0; f < clip.frames(); ++f) mono.samples[f] = clip.at(f, channel);
  return mono;
}

AudioClip read_audio_file(const std::string& path) {
  SF_INFO info{};
  SndFilePtr file(sf_open(path.c_str(), SFM_READ, &info), &sf_close);
  if (!file) {
    // A FLAC or WAV cut short fails to open with libsndfile's word for something else ("an
    // unimplemented format"): what the file starts with tells a damaged one from a foreign one.
    if (const char* kind = audio_kind_by_signature(path))
      throw AudioFileError(fmt::format("audio file '{}': a {} file, but truncated or damaged ({})", path, kind,
                                       sf_strerror(nullptr)));
    throw AudioFileError(fmt::format("audio file '{}': cannot read it ({})", path, sf_strerror(nullptr)));
  }
  if (info.channels <= 0 || info.channels > 64 || info.samplerate < 8000 || info.samplerate > 384000)
    throw AudioFileError(fmt::format("audio file '{}': {} channels at {} Hz is not audio mesen can use", path,
                                     info.channels, info.samplerate));
  if (info.frames <= 0)
    throw AudioFileError(fmt::format("audio file '{}': it holds no samples", path));
  if (info.frames > kMaxFrames)
    throw AudioFileError(fmt::format("audio file '{}': {:.0f} minutes is longer than the 4 hours mesen reads",
                                     path, static_cast<double>(info.frames) / info.samplerate / 60.0));
  AudioClip clip;
  clip.sample_rate_hz = info.samplerate;
  clip.channels = info.channels;
  clip.samples.resize(static_cast<std::size_t>(info.frames) * info.channels);
  const sf_count_t read = sf_readf_float(file.get(), clip.samples.data(), info.frames);
  // Fewer samples than the header promises: the file was cut short (a copy or a recording that
  // stopped); reading the part would quietly shorten the conversation.
  if (read < info.frames)
    throw AudioFileError(fmt::format("audio file '{}': truncated: it holds {:.2f} s of the {:.2f} s its header promises{}",
                                     path, static_cast<double>(std::max<sf_count_t>(read, 0)) / info.samplerate,
                                     static_cast<double>(info.frames) / info.samplerate,
                                     sf_error(file.get()) != SF_ERR_NO_ERROR
                                         ? fmt::format(" ({})", sf_strerror(file.get()))
                                         : std::string()));
  for (std::size_t i = 0; i < clip.samples.size(); ++i)
    if (!std::isfinite(clip.samples[i]))
      throw AudioFileError(fmt::format("audio file '{}': sample {} of channel {} is not a number", path,
                                       i / clip.channels, i % clip.channels));
  return clip;
}

void write_audio_file(const std::string& path, const AudioClip& clip, AudioFormat format) {
  SF_INFO info{};
  info.samplerate = clip.sample_rate_hz;
  info.channels = clip.channels;
  info.format = format == AudioFormat::Flac16    ? (SF_FORMAT_FLAC | SF_FORMAT_PCM_16)
                : format == AudioFormat::WavFloat ? (SF_FORMAT_WAV | SF_FORMAT_FLOAT)
                                                  : (SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  SndFilePtr file(sf_open(path.c_str(), SFM_WRITE, &info), &sf_close);
  if (!file)
    throw AudioFileError(fmt::format("audio file '{}': cannot create it ({})", path, sf_strerror(nullptr)));
  // Clip, rather than let libsndfile wrap, values outside [-1, 1] in integer formats.
  sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const sf_count_t frames = static_cast<sf_count_t>(clip.frames());
  if (sf_writef_float(file.get(), clip.samples.data(), frames) != frames)
    throw AudioFileError(fmt::format("audio file '{}': write failed ({})", path, sf_strerror(file.get())));
}

AudioClip resample(const AudioClip& clip, int sample_rate_hz) {
  if (sample_rate_hz == clip.sample_rate_hz || clip.frames() == 0) {
    AudioClip copy = clip;
    copy.sample_rate_hz = sample_rate_hz;
    return copy;
  }
  const double ratio = static_cast<double>(sample_rate_hz) / clip.sample_rate_hz;
  AudioClip out;
  out.sample_rate_hz = sample_rate_hz;
  out.channels = clip.channels;
  out.samples.resize(static_cast<std::size_t>(std::ceil(static_cast<double>(clip.frames()) * ratio + 16)) *
                     clip.channels);
  SRC_DATA data{};
  data.data_in = clip.samples.data();
  data.input_frames = static_cast<long>(clip.frames());
  data.data_out = out.samples.data();
  data.output_frames = static_cast<long>(out.samples.size() / clip.channels);
  data.src_ratio = ratio;
  if (const int error = src_simple(&data, SRC_SINC_BEST_QUALITY, clip.channels))
    throw AudioFileError(fmt::format("resampling {} Hz to {} Hz: {}", clip.sample_rate_hz, sample_rate_hz,
                                     src_strerror(error)));
  out.samples.resize(static_cast<std::size_t>(data.output_frames_gen) * clip.channels);
  return out;
}

}  // namespace mesen::speech
