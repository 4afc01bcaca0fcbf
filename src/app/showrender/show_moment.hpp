// The talk show at a moment of a recorded conversation: the two mics played from the start
// through the show's conversation pipeline (src/show's ConversationDriver: speaker detection →
// speech states → gaze), and the avatars' heads, eyes, lids and mouths as they are at that time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/show/conversation_driver.hpp"
#include "mesen/show/studio_set.hpp"
#include "mesen/speech/audio_file.hpp"

namespace mesen::app {

// The bundled conversation (assets/conversation/two_mics.flac: channel k is seat k's mic).
std::string bundled_conversation_path();

struct ShowMoment {
  double time_s = 0.0;
  std::string audio_path = bundled_conversation_path();  // one channel per seated avatar, or more
  std::uint64_t seed = 1;                                // the gaze controllers' random streams
};

// A conversation's audio for seats avatars, at a rate of whole 10 ms hops (resampled to 48 kHz
// where it is not). Throws cli::UsageError naming the file when it cannot be read, has fewer
// channels than seats, or a rate under 8 kHz.
speech::AudioClip read_conversation(const std::string& path, size_t seats);
// The conversation pipeline for the seated avatars (seated[k] posing avatars[k]), the set's wide
// camera as the camera gaze may look at.
show::ConversationSetup conversation_setup(const show::StudioSet& set, const std::vector<avatar::AvatarModel>& avatars,
                                           const std::vector<avatar::AvatarPose>& seated, int sample_rate_hz,
                                           std::uint64_t seed);

// What each seat does at the moment: its speech state and where it looks.
struct SeatAtMoment {
  gaze::SpeechState state = gaze::SpeechState::Idle;
  gaze::GazeTarget target;
  double head_yaw_deg = 0.0, head_pitch_deg = 0.0;  // head relative to the torso
  double eye_yaw_deg = 0.0, eye_pitch_deg = 0.0;    // the left eye relative to the head
};

// Adds the conversation's gaze and mouths at moment.time_s to the seated poses (poses[k] for
// avatars[k]) and says what each seat does then (empty at t = 0: nobody has spoken or looked).
// Throws std::runtime_error naming the file for audio that cannot be read, has fewer channels
// than avatars, or is shorter than the time.
std::vector<SeatAtMoment> pose_at_moment(const show::StudioSet& set, const std::vector<avatar::AvatarModel>& avatars,
                                         std::vector<avatar::AvatarPose>& poses, const ShowMoment& moment);

// "at 5.00 s:" and a line a seat: "  seat a speaking (speaking<5s), looking at seat b's face (head
// yaw 12°, pitch -3°; eyes 4°, -1°)".
std::string describe_moment(double time_s, const std::vector<SeatAtMoment>& seats);

}  // namespace mesen::app
