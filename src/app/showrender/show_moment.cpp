#include "show_moment.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/show/conversation_driver.hpp"
#include "mesen/show/face_from_show.hpp"
#include "showrender/data_dir.hpp"
#include "mesen/show/gaze_seats.hpp"
#include "mesen/speech/audio_file.hpp"

namespace mesen::app {

std::string bundled_conversation_path() { return asset_dir().string() + "/conversation/two_mics.flac"; }

speech::AudioClip read_conversation(const std::string& path, size_t seats) {
  speech::AudioClip clip = cli::reading_input([&] { return speech::read_audio_file(path); });
  const std::string file = fmt::format("conversation audio '{}'", path);
  if (clip.sample_rate_hz < 8000)
    throw cli::UsageError(fmt::format("{}: {} Hz, the speaker detector needs 8000 Hz or more", file, clip.sample_rate_hz));
  // The detector works in 10 ms hops of whole samples: 22 050 Hz and the like go to 48 kHz.
  if (clip.sample_rate_hz % 100 != 0) clip = speech::resample(clip, 48000);
  if (clip.channels < static_cast<int>(seats))
    throw cli::UsageError(fmt::format("{}: {} channel{} for {} avatars (channel k is seat k's mic)", file, clip.channels,
                                         clip.channels == 1 ? "" : "s", seats));
  return clip;
}

show::ConversationSetup conversation_setup(const show::StudioSet& set, const std::vector<avatar::AvatarModel>& avatars,
                                           const std::vector<avatar::AvatarPose>& seated, int sample_rate_hz,
                                           std::uint64_t seed) {
  show::ConversationSetup setup;
  setup.seats = show::gaze_seats(avatars, seated);
  setup.sample_rate_hz = sample_rate_hz;
  setup.seed = seed;
  for (const show::SetCamera& c : set.cameras)
    if (c.node_name == "camera_wide") setup.camera_world_m = glm::dvec3(c.world_from_camera[3]);
  return setup;
}

std::vector<SeatAtMoment> pose_at_moment(const show::StudioSet& set, const std::vector<avatar::AvatarModel>& avatars,
                                         std::vector<avatar::AvatarPose>& poses, const ShowMoment& moment) {
  if (avatars.empty()) return {};
  if (poses.size() != avatars.size())
    throw std::invalid_argument(fmt::format("pose_at_moment: {} poses for {} avatars", poses.size(), avatars.size()));
  const speech::AudioClip clip = read_conversation(moment.audio_path, avatars.size());
  if (!(moment.time_s >= 0.0) || moment.time_s > clip.length_s())
    throw cli::UsageError(fmt::format("--time {:.2f}: conversation audio '{}' is {:.2f} s long", moment.time_s,
                                      moment.audio_path, clip.length_s()));
  show::ConversationDriver driver(conversation_setup(set, avatars, poses, clip.sample_rate_hz, moment.seed));

  std::vector<speech::AudioClip> mics;
  for (size_t k = 0; k < avatars.size(); ++k) mics.push_back(speech::channel_of(clip, static_cast<int>(k)));
  const size_t hop_samples = static_cast<size_t>(driver.hop_samples());
  // Whole hops up to the time (never past the clip's last whole hop).
  const long hops = std::min(static_cast<long>(std::floor(moment.time_s / driver.hop_s() + 1e-9)),
                             static_cast<long>(clip.frames() / hop_samples));
  std::vector<std::span<const float>> spans(avatars.size());
  for (long h = 0; h < hops; ++h) {
    for (size_t k = 0; k < mics.size(); ++k)
      spans[k] = std::span<const float>(mics[k].samples).subspan(size_t(h) * hop_samples, hop_samples);
    driver.push(spans);
  }
  if (hops == 0) return {};  // the very start: nobody has looked or spoken yet
  std::vector<SeatAtMoment> seats;
  for (size_t k = 0; k < avatars.size(); ++k) {
    const gaze::GazeOutput& g = driver.gaze()[k];
    show::apply_gaze(g, avatars[k], poses[k]);
    show::apply_visemes(driver.voice()[k].visemes, avatars[k], poses[k]);
    seats.push_back({driver.state(static_cast<int>(k)), g.target, g.head_yaw_deg, g.head_pitch_deg, g.left_eye.yaw_deg,
                     g.left_eye.pitch_deg});
  }
  return seats;
}

std::string describe_moment(double time_s, const std::vector<SeatAtMoment>& seats) {
  const auto seat_name = [](int k) { return fmt::format("seat {}", static_cast<char>('a' + k)); };
  if (seats.empty()) return fmt::format("at {:.2f} s: nobody has spoken or looked yet\n", time_s);
  std::string out = fmt::format("at {:.2f} s:\n", time_s);
  for (size_t k = 0; k < seats.size(); ++k) {
    const SeatAtMoment& s = seats[k];
    std::string looking;
    switch (s.target.kind) {
      case gaze::TargetKind::Face: looking = "at " + seat_name(s.target.seat) + "'s face"; break;
      case gaze::TargetKind::UpperBody: looking = "at " + seat_name(s.target.seat) + "'s upper body"; break;
      case gaze::TargetKind::Camera: looking = "at the camera"; break;
      case gaze::TargetKind::Averted:
        looking = fmt::format("away ({:.0f}° yaw, {:.0f}° pitch off {})", s.target.avert_yaw_deg,
                              s.target.avert_pitch_deg, seat_name(s.target.seat));
        break;
    }
    out += fmt::format("  {} {} ({}), looking {} (head yaw {:.0f}°, pitch {:.0f}°; eyes {:.0f}°, {:.0f}°)\n",
                       seat_name(static_cast<int>(k)), gaze::is_speaking(s.state) ? "speaking" : "not speaking",
                       gaze::speech_state_name(s.state), looking, s.head_yaw_deg, s.head_pitch_deg, s.eye_yaw_deg,
                       s.eye_pitch_deg);
  }
  return out;
}

}  // namespace mesen::app
