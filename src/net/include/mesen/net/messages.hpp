// The session protocol's messages (issue 13), as the show's values: what a participant and the
// studio say to each other. The codec (codec.hpp) puts them on the wire in a fixed layout of
// explicit sizes, quantised (quantize.hpp), under a MAC once the session has a key.
//
// Handshake (reliable channel): participant → Hello (show, performer, seat wanted, nonce);
// studio → Challenge (its nonce); participant → Proof (HMAC of both nonces and the names under
// the shared secret, auth.hpp); studio → Welcome (the seat, under the session key) or Refused.
// Then, at the headset's rate (unreliable sequenced): Tracking up, SeatState down for every other
// seat; ClockPing/ClockPong for the clock sync. ShowConfig (reliable) after the Welcome and
// whenever the operator changes it: how every seat's head is posed; ModelInfo (reliable) after
// it: which set and avatar files the studio draws.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "mesen/gaze/types.hpp"
#include "mesen/speech/mic_frame.hpp"

namespace mesen::net {

inline constexpr uint8_t kProtocolVersion = 3;  // 2: ShowConfig; 3: mic frames in Tracking, ModelInfo
// A Tracking message's mic frames: at 90 Hz one or two; a participant drawing slowly sends more.
inline constexpr int kMaxMicFrames = 20;
inline constexpr size_t kNonceBytes = 16;
inline constexpr size_t kMaxNameBytes = 32;  // a show's or a performer's name
inline constexpr int kMaxSeats = 8;
inline constexpr uint8_t kAnySeat = 0xff;

using Nonce = std::array<uint8_t, kNonceBytes>;

enum class MessageType : uint8_t {
  hello = 1, challenge, proof, welcome, refused, tracking, seat_state, clock_ping, clock_pong, show_config, model_info,
};
inline constexpr uint8_t kLastMessageType = uint8_t(MessageType::model_info);

struct Hello {
  std::string show, performer;  // each at most kMaxNameBytes, printable ASCII
  uint8_t seat_wanted = kAnySeat;
  Nonce client_nonce{};
};
struct Challenge {
  Nonce server_nonce{};
};
struct Proof {
  std::array<uint8_t, 32> hmac{};
};
struct Welcome {
  uint8_t seat = 0, seat_count = 2;
};
enum class RefusedReason : uint8_t { wrong_secret = 1, seat_taken, show_full, unknown_show, too_many_attempts, version };
inline constexpr uint8_t kLastRefusedReason = uint8_t(RefusedReason::version);
const char* refused_reason_name(RefusedReason reason);  // "wrong secret", "seat taken", …
struct Refused {
  RefusedReason reason = RefusedReason::wrong_secret;
};

// A performer's devices this frame, in the show's world (their placement applied:
// show::BodySolver::to_world), so that the studio and the other participants need nothing of
// their calibration but their avatar's scale.
struct Tracking {
  uint32_t time_ticks = 0;  // the studio clock's 100 µs ticks when the poses were sampled
  std::optional<gaze::Pose> head;
  std::optional<glm::dquat> chest;  // the torso's rotation (the body uses no more of it)
  std::optional<gaze::Pose> left_grip, right_grip;
  double avatar_scale = 1.0;  // 0.5 … 1.5
  std::array<double, 2> trigger{}, squeeze{};  // left, right: 0…1
  uint8_t buttons = 0;                          // bit 0 left menu, 1 right menu, 2/3 trackpad clicks
  std::optional<glm::dvec2> gaze_yaw_pitch_deg;  // measured eyes in the head's frame
  // The performer's own mic where it is the seat's (the show file's source = "participant"): the
  // frames measured since the last message, mic[0] being the studio clock's 10 ms frame
  // first_mic_frame (time first_mic_frame × 10 ms), within 127 frames of time_ticks' frame. On the
  // wire the powers in half decibels, the vowel in a byte (quantize.hpp).
  uint8_t mic_frames = 0;  // 0 … kMaxMicFrames
  uint32_t first_mic_frame = 0;
  std::array<speech::MicFrame, kMaxMicFrames> mic{};
};

// One seat as the others draw it: its body and face, from the studio. The body as the seat's own
// participant has it in the world (show::BodySolver::to_world): head and torso rotations, grips,
// and the avatar's scale, which the receiver's solver needs to reach the same hands.
struct SeatState {
  uint32_t time_ticks = 0;
  uint8_t seat = 0;
  std::optional<glm::dquat> head, chest;  // world rotations (chest: the torso's)
  std::optional<gaze::Pose> left_grip, right_grip;  // world
  double avatar_scale = 1.0;                        // 0.5 … 1.5
  std::array<double, 4> curls{};  // left trigger, left squeeze, right trigger, right squeeze
  double head_yaw_deg = 0.0, head_pitch_deg = 0.0;  // the gaze model's, relative to the torso
  double eye_yaw_deg = 0.0, eye_pitch_deg = 0.0;    // relative to the head
  double eyelids = 0.0;                             // closure 0…1
  std::array<double, 5> visemes{};                  // aa ih ou ee oh
  gaze::SpeechState speech_state = gaze::SpeechState::Idle;
};

struct ClockPing {
  uint32_t id = 0;
  int64_t participant_send_us = 0;
};
struct ClockPong {
  uint32_t id = 0;
  int64_t participant_send_us = 0, studio_receive_us = 0, studio_send_us = 0;
};

// How each seat's head is posed (show::HeadMode's order: 0 model, the gaze model's head; 1 hmd,
// the headset's; 2 blend, the headset's plus blend_weight of the model's turn). Everyone who draws
// a seat (its own participant, the others, the studio's program) poses it the same way.
inline constexpr uint8_t kHeadModeCount = 3;
struct ShowConfig {
  uint8_t seat_count = 2;
  std::array<uint8_t, kMaxSeats> head_mode{};
  std::array<double, kMaxSeats> blend_weight{};  // 0…1, in hundredths on the wire
};

// Which file a seat's avatar (or the set) is at the studio: its name and a hash of its bytes, so
// that a participant can tell whether it draws the same one (files do not cross the network).
// Reliable, after the Welcome: one for the set and one per seat.
inline constexpr uint8_t kSetModel = 0xfe;  // ModelInfo::seat of the set
inline constexpr size_t kModelHashBytes = 16;
struct ModelInfo {
  uint8_t seat = kSetModel;  // a seat, or kSetModel
  std::array<uint8_t, kModelHashBytes> hash{};  // BLAKE2b-128 of the file's bytes (content_hash)
  std::string name;  // the file's name without its folders: at most kMaxNameBytes, printable ASCII
};

using Message =
    std::variant<Hello, Challenge, Proof, Welcome, Refused, Tracking, SeatState, ClockPing, ClockPong, ShowConfig, ModelInfo>;
MessageType type_of(const Message& m);
const char* message_name(MessageType type);
// After the handshake every message carries a MAC under the session key.
bool needs_mac(MessageType type);

}  // namespace mesen::net
