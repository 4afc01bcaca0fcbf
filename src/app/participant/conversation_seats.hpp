// The solo show's seats: a recorded conversation plays them. Seated, breathing and swaying a
// little, heads, eyes and lids from the conversation's gaze, mouths from their mics; the
// performer's own gaze and mouth from the same pipeline.
#pragma once

#include <vector>

#include "mesen/avatar/model.hpp"
#include "showlive/conversation_feed.hpp"
#include "participant/seat_source.hpp"

namespace mesen::app {

class ConversationSeats : public SeatSource {
 public:
  ConversationSeats(ConversationFeed& feed, const std::vector<avatar::AvatarModel>& avatars,
                    const std::vector<avatar::AvatarPose>& seated)
      : feed_(feed), avatars_(avatars), seated_(seated) {}
  void advance(double time_s) override { feed_.advance_to(time_s); }
  const gaze::GazeOutput* gaze(int seat) const override {
    return feed_.started() ? &feed_.driver().gaze()[size_t(seat)] : nullptr;
  }
  const std::array<float, speech::kVisemeCount>* visemes(int seat) const override {
    return feed_.started() ? &feed_.driver().voice()[size_t(seat)].visemes : nullptr;
  }
  void pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) override;

 private:
  ConversationFeed& feed_;
  const std::vector<avatar::AvatarModel>& avatars_;
  const std::vector<avatar::AvatarPose>& seated_;
};

}  // namespace mesen::app
