// Another seat as the studio sends it (net::SeatState) made into its avatar's pose: the face from
// the studio's gaze, lids and visemes; the body from the world sample the seat's own participant
// made, solved by a BodySolver of this seat's own (whose hold-and-ease also covers the other
// performer's lost devices). Used by each participant for the seats it does not play, and by the
// studio for the program camera.
#pragma once

#include <array>
#include <optional>

#include <glm/mat4x4.hpp>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/net/messages.hpp"
#include "mesen/show/body_solver.hpp"
#include "mesen/speech/voice_frame.hpp"

namespace mesen::app {

// The gaze model's output as a state carries it.
gaze::GazeOutput gaze_of(const net::SeatState& state);
// Between two states of a seat: rotations along the shorter arc, the rest straight; past the
// second (u > 1) the grips carried on the same way, for a short extrapolation.
net::SeatState blend_states(const net::SeatState& a, const net::SeatState& b, double u);

// The state with its body taken out (every device lost), its face kept.
void without_body(net::SeatState& state);

class RemoteSeat {
 public:
  RemoteSeat(const avatar::AvatarModel& avatar, const glm::mat4& world_from_seat_hips);
  // Replaces pose with the seat at time_s as state has it.
  void pose(const net::SeatState& state, double time_s, avatar::AvatarPose& pose);
  // The face alone (the performer's own seat: its body is the performer's own).
  void take_face(const net::SeatState& state);
  // How this seat's head is posed (the show's ShowConfig): as its own participant poses it.
  void set_head_mode(show::HeadMode mode, double blend_weight);

  bool has_face() const { return has_face_; }
  const gaze::GazeOutput& gaze() const { return gaze_; }
  const std::array<float, speech::kVisemeCount>& visemes() const { return visemes_; }

 private:
  const avatar::AvatarModel* avatar_;
  glm::mat4 world_from_seat_hips_;
  std::optional<show::BodySolver> body_;
  double body_scale_ = 0.0;
  show::HeadMode head_mode_ = show::HeadMode::hmd;
  double blend_weight_ = 0.5;
  gaze::GazeOutput gaze_;
  std::array<float, speech::kVisemeCount> visemes_{};
  bool has_face_ = false;
};

}  // namespace mesen::app
