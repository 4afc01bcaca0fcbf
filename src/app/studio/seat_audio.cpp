#include "studio/seat_audio.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/speech/audio_file.hpp"
#include "showrender/show_moment.hpp"

namespace mesen::app {

speech::AudioClip seats_audio_from_files(const std::string& conversation, const std::vector<std::optional<SeatAudio>>& own) {
  const int seats = int(own.size());
  std::map<std::string, speech::AudioClip> files;  // each file read once
  const auto file = [&](const std::string& path) -> const speech::AudioClip& {
    auto found = files.find(path);
    if (found == files.end()) found = files.emplace(path, read_conversation(path, 1)).first;
    return found->second;
  };
  // Each seat's source: (file, channel); a seat on an interface has none.
  std::vector<std::optional<std::pair<std::string, int>>> from(static_cast<size_t>(seats));
  for (int k = 0; k < seats; ++k) {
    const std::optional<SeatAudio>& a = own[size_t(k)];
    if (a && a->source != SeatAudio::Source::file) continue;  // an interface's, or the participant's
    from[size_t(k)] = a ? std::pair{a->file, a->channel} : std::pair{conversation, k};
    const speech::AudioClip& clip = file(from[size_t(k)]->first);
    if (from[size_t(k)]->second >= clip.channels)
      throw cli::UsageError(fmt::format("conversation audio '{}': {} channel{}; seat {} wants channel {} (from 0)",
                                        from[size_t(k)]->first, clip.channels, clip.channels == 1 ? "" : "s",
                                        char('a' + k), from[size_t(k)]->second));
  }
  speech::AudioClip out;
  out.channels = seats;
  out.sample_rate_hz = 48000;  // with no file, the live mics' rate
  for (const auto& f : from)
    if (f) {
      out.sample_rate_hz = file(f->first).sample_rate_hz;
      break;
    }
  for (auto& [path, clip] : files)
    if (clip.sample_rate_hz != out.sample_rate_hz) clip = speech::resample(clip, out.sample_rate_hz);
  size_t frames = 0;
  for (const auto& [path, clip] : files) frames = std::max(frames, clip.frames());
  out.samples.assign(frames * size_t(seats), 0.0f);
  for (int k = 0; k < seats; ++k) {
    if (!from[size_t(k)]) continue;
    const speech::AudioClip& clip = files.at(from[size_t(k)]->first);
    for (size_t f = 0; f < clip.frames(); ++f) out.at(f, k) = clip.at(f, from[size_t(k)]->second);
  }
  return out;
}

LiveMics live_mics(const std::optional<speech::CaptureDevice>& all, const std::vector<std::optional<SeatAudio>>& own) {
  LiveMics live;
  for (size_t k = 0; k < own.size(); ++k) {
    const std::optional<SeatAudio>& a = own[k];
    if (a && a->source == SeatAudio::Source::interface && a->device) {
      live.capture_seat.push_back(int(live.config.seats.size()));
      live.config.seats.push_back({*a->device, a->channel});
    } else if (!a && all) {
      live.capture_seat.push_back(int(live.config.seats.size()));
      live.config.seats.push_back({*all, int(k)});
    } else {
      live.capture_seat.push_back(-1);
    }
  }
  return live;
}

}  // namespace mesen::app
