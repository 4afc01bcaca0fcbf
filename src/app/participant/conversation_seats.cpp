#include "participant/conversation_seats.hpp"

#include "mesen/show/face_from_show.hpp"
#include "mesen/show/idle_motion.hpp"

namespace mesen::app {

void ConversationSeats::pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) {
  for (size_t k = 0; k < avatars_.size() && k < poses.size(); ++k) {
    if (int(k) == own_seat) continue;
    avatar::AvatarPose& pose = *poses[k];
    pose.bone_rotations = seated_[k].bone_rotations;
    pose.world_from_model = seated_[k].world_from_model;
    pose.expression_weights.clear();
    pose.look.reset();
    show::add_idle_motion(pose, time_s, 2.1 * double(k));  // each seat breathes on its own phase
    if (const gaze::GazeOutput* g = gaze(int(k))) show::apply_gaze(*g, avatars_[k], pose);
    if (const auto* v = visemes(int(k))) show::apply_visemes(*v, avatars_[k], pose);
  }
}

}  // namespace mesen::app
