// The show's per-seat outputs on an avatar's pose: the gaze's head turn on the neck and head
// bones, its eyes through the lookAt, its lids as the blink expression; the voice's visemes as
// the mouth expressions.
#pragma once

#include <array>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/speech/voice_frame.hpp"

namespace mesen::show {

// The head's yaw and pitch relative to the torso: 40% on the neck, 60% on the head (all on the
// head when the avatar has no neck), composed after any rotation those bones already have.
// The eyes: the mean of the two eyes' angles (the avatar's lookAt turns both alike). The lids:
// "blink" at the larger of its weight and the closure.
void apply_gaze(const gaze::GazeOutput& gaze, const avatar::AvatarModel& model, avatar::AvatarPose& pose);

// aa ih ou ee oh at the voice's weights, where the avatar has those expressions.
void apply_visemes(const std::array<float, speech::kVisemeCount>& visemes, const avatar::AvatarModel& model,
                   avatar::AvatarPose& pose);

}  // namespace mesen::show
