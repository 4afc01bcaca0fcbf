#include "studio/seat_state_of.hpp"

namespace mesen::app {

net::SeatState seat_state_of(int seat, uint32_t time_ticks, const std::optional<net::Tracking>& tracking,
                             const ConversationFeed& feed) {
  net::SeatState s;
  s.time_ticks = time_ticks;
  s.seat = uint8_t(seat);
  if (tracking) {
    if (tracking->head) s.head = tracking->head->orientation;
    s.chest = tracking->chest;
    s.left_grip = tracking->left_grip;
    s.right_grip = tracking->right_grip;
    s.curls = {tracking->trigger[0], tracking->squeeze[0], tracking->trigger[1], tracking->squeeze[1]};
    s.avatar_scale = tracking->avatar_scale;
  }
  if (feed.started()) {
    const gaze::GazeOutput& g = feed.driver().gaze()[size_t(seat)];
    s.head_yaw_deg = g.head_yaw_deg;
    s.head_pitch_deg = g.head_pitch_deg;
    s.eye_yaw_deg = 0.5 * (g.left_eye.yaw_deg + g.right_eye.yaw_deg);
    s.eye_pitch_deg = 0.5 * (g.left_eye.pitch_deg + g.right_eye.pitch_deg);
    s.eyelids = g.eyelid_closure;
    const auto& visemes = feed.driver().voice()[size_t(seat)].visemes;
    for (size_t v = 0; v < s.visemes.size(); ++v) s.visemes[v] = visemes[v];
    s.speech_state = feed.driver().state(seat);
  }
  return s;
}

}  // namespace mesen::app
