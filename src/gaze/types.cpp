// Names of the gaze layer's enums, as the CLI, traces and tables print them; the poses' blend.
#include "mesen/gaze/types.hpp"

#include <algorithm>
#include <array>

#include <glm/gtc/quaternion.hpp>

namespace mesen::gaze {
namespace {

constexpr std::array<std::string_view, kSpeechStateCount> kStateNames = {
    "speech-start", "speaking<5s", "speaking>=5s", "listening", "idle", "yielding"};

}  // namespace

glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double t) {
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(glm::slerp(a, b, t));
}

Pose blend_pose(const Pose& a, const Pose& b, double t) {
  return Pose{a.position_m + (b.position_m - a.position_m) * t, slerp_short(a.orientation, b.orientation, std::clamp(t, 0.0, 1.0))};
}

std::string_view speech_state_name(SpeechState state) {
  return kStateNames[static_cast<int>(state)];
}

std::optional<SpeechState> speech_state_from_name(std::string_view name) {
  for (int i = 0; i < kSpeechStateCount; ++i)
    if (kStateNames[i] == name) return static_cast<SpeechState>(i);
  return std::nullopt;
}

bool is_speaking(SpeechState state) {
  return state == SpeechState::SpeechStart || state == SpeechState::SpeakingShort ||
         state == SpeechState::SpeakingLong;
}

std::string_view target_kind_name(TargetKind kind) {
  switch (kind) {
    case TargetKind::Face: return "face";
    case TargetKind::UpperBody: return "upper-body";
    case TargetKind::Averted: return "averted";
    case TargetKind::Camera: return "camera";
  }
  return "?";
}

}  // namespace mesen::gaze
