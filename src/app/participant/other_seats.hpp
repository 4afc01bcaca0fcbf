// Where a participant's other seats come from each frame: the seam between the performer's loop
// and the show around them. Solo, this PC's conversation plays them (ConversationSeats); in a
// studio's show they come over the network (the studio issue), behind the same interface.
#pragma once

#include <vector>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "participant/conversation_feed.hpp"

namespace mesen::app {

class OtherSeats {
 public:
  virtual ~OtherSeats() = default;
  // Poses every seat but own_seat at time_s: poses[k] is seat k's (own_seat's left alone).
  virtual void pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) = 0;
};

// The seats as a recorded conversation has them: seated, breathing and swaying a little, heads,
// eyes and lids from the conversation's gaze, mouths from their mics. The feed is the loop's (it
// also gives the performer's own gaze), advanced by it before pose().
class ConversationSeats : public OtherSeats {
 public:
  ConversationSeats(const ConversationFeed& feed, const std::vector<avatar::AvatarModel>& avatars,
                    const std::vector<avatar::AvatarPose>& seated)
      : feed_(feed), avatars_(avatars), seated_(seated) {}
  void pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) override;

 private:
  const ConversationFeed& feed_;
  const std::vector<avatar::AvatarModel>& avatars_;
  const std::vector<avatar::AvatarPose>& seated_;
};

}  // namespace mesen::app
