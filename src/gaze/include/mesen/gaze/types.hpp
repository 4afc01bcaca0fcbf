// The plain data that crosses the gaze layer (DESIGN.md "Data that crosses layers"): speech
// states in, head and eye angles out. Angles in degrees; yaw positive turns toward the avatar's
// +X (its left, VRM 1.0 faces +Z), pitch positive looks up.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace mesen::gaze {

// GAZE_MODEL.md §2, plus `yielding` (§4, opt-in).
enum class SpeechState : std::uint8_t {
  SpeechStart,    // first 1 s after this person's speech onset
  SpeakingShort,  // continuous speech under 5 s since onset
  SpeakingLong,   // continuous speech of 5 s or more
  Listening,      // silent while another person speaks (or yields)
  Idle,           // nobody speaks
  Yielding,       // just stopped speaking (natural preset's turn-yielding)
};
inline constexpr int kSpeechStateCount = 6;

std::string_view speech_state_name(SpeechState state);
std::optional<SpeechState> speech_state_from_name(std::string_view name);
bool is_speaking(SpeechState state);  // speech start, speaking < 5 s, speaking >= 5 s

enum class TargetKind : std::uint8_t {
  Face,       // the partner's face (a look at the partner)
  UpperBody,  // the partner's chest (a look at the partner)
  Averted,    // a point off the partner direction
  Camera,     // the broadcast camera (camera awareness, host seats only)
};
std::string_view target_kind_name(TargetKind kind);

struct GazeTarget {
  TargetKind kind = TargetKind::Averted;
  int seat = -1;  // the seat looked at, or whose direction an averted point is offset from
  double avert_yaw_deg = 0.0;    // offset from the partner direction, for Averted
  double avert_pitch_deg = 0.0;

  bool at_partner() const { return kind == TargetKind::Face || kind == TargetKind::UpperBody; }
  bool operator==(const GazeTarget&) const = default;
};

struct Pose {
  glm::dvec3 position_m{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
};

// From a toward b along the shorter arc (q and −q are one rotation), normalised.
glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double t);
// Between two poses: the position straight on (t > 1 carries it on along the step), the
// rotation along the shorter arc with t clamped to 0 … 1.
Pose blend_pose(const Pose& a, const Pose& b, double t);

// What a controller knows of one seat (its own included) this frame.
struct SeatPoints {
  glm::dvec3 face_world_m{0.0};   // the point between the eyes
  glm::dvec3 chest_world_m{0.0};  // the upper body looked at
  SpeechState state = SpeechState::Idle;
  bool present = true;  // false: nobody in this seat (never chosen as a partner)
};

struct EyeAngles {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
};

struct GazeInputs {
  Pose world_from_torso;                 // from the chest tracker; +Z is where the chest faces
  glm::dvec3 torso_eyes_m{0.0, 0.6, 0.05};  // point between the eyes, neutral head, torso frame
  int self_seat = 0;
  std::span<const SeatPoints> seats;     // every seat, this one included
  std::optional<glm::dvec3> camera_world_m;  // broadcast camera, for camera awareness
  std::optional<EyeAngles> measured_eyes;    // XR_EXT_eye_gaze_interaction, relative to the head
};

struct GazeOutput {
  double head_yaw_deg = 0.0;    // head relative to torso
  double head_pitch_deg = 0.0;
  EyeAngles left_eye;           // relative to the head
  EyeAngles right_eye;
  double eyelid_closure = 0.0;  // 0 open, 1 closed (blinks, and the lid following the eye down)
  GazeTarget target;
  double target_yaw_deg = 0.0;  // V_x: the target seen from the eyes in the torso frame (§1)
  double target_pitch_deg = 0.0;  // V_y

  // Events of this update, for statistics and animation.
  bool shift_started = false;        // a new gaze target was taken
  double shift_amplitude_deg = 0.0;  // angle between the old and the new gaze direction
  bool blink_started = false;
};

}  // namespace mesen::gaze
