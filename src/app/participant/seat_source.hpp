// Where a participant's show comes from each frame: the seam between the performer's loop and the
// show around them. Solo, this PC's conversation plays every other seat and gives the performer's
// own gaze and mouth (ConversationSeats); joined to a studio, the studio does, over the network
// (StudioSeats), and takes the performer's tracking.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/show/body_solver.hpp"
#include "mesen/show/tracking_sample.hpp"
#include "mesen/speech/voice_frame.hpp"

namespace mesen::app {

class SeatSource {
 public:
  virtual ~SeatSource() = default;
  // The show's time now (the performer's frame's), before anything is asked of this frame.
  virtual void advance(double time_s) = 0;
  // The gaze model's output for a seat (the performer's own too), nullptr while there is none.
  virtual const gaze::GazeOutput* gaze(int seat) const = 0;
  virtual const std::array<float, speech::kVisemeCount>* visemes(int seat) const = 0;
  // Poses every seat but own_seat: poses[k] is seat k's.
  virtual void pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) = 0;
  // The performer's devices this frame, in the world (show::BodySolver::to_world).
  virtual void send_own(const show::TrackingSample& world_sample, double avatar_scale) {
    (void)world_sample;
    (void)avatar_scale;
  }
  // How the show poses a seat's head (mode, blend weight), where the show says (the studio's
  // ShowConfig); none: the participant's own --head.
  virtual std::optional<std::pair<show::HeadMode, double>> head_mode(int seat) const {
    (void)seat;
    return std::nullopt;
  }
  // A line for the status output when something changed ("studio: joined seat a"), else empty.
  virtual std::string take_news() { return {}; }
  // What it did, for the run's last lines ("network: …"), or empty.
  virtual std::string report() const { return {}; }
};

}  // namespace mesen::app
