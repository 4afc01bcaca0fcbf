#include "mesen/show/gaze_seats.hpp"

#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

namespace mesen::show {
namespace {

using avatar::HumanoidBone;

glm::dvec3 in_torso(const gaze::Pose& world_from_torso, const glm::dvec3& world_m) {
  return glm::inverse(world_from_torso.orientation) * (world_m - world_from_torso.position_m);
}

glm::dvec3 to_world(const gaze::Pose& world_from_torso, const glm::dvec3& torso_m) {
  return world_from_torso.position_m + world_from_torso.orientation * torso_m;
}

}  // namespace

std::vector<GazeSeat> gaze_seats(const std::vector<avatar::AvatarModel>& avatars, const std::vector<avatar::AvatarPose>& seated) {
  std::vector<GazeSeat> seats;
  for (size_t k = 0; k < avatars.size() && k < seated.size(); ++k) {
    const avatar::AvatarModel& model = avatars[k];
    const avatar::AvatarPose& pose = seated[k];
    const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(model, pose);
    const auto world_of = [&](HumanoidBone bone) {
      return glm::dvec3(pose.world_from_model * evaluated.model_from_node[static_cast<size_t>(model.humanoid.node(bone))][3]);
    };
    const HumanoidBone torso_bone = model.humanoid.has(HumanoidBone::chest) ? HumanoidBone::chest : HumanoidBone::spine;
    if (!model.humanoid.has(torso_bone) || !model.humanoid.has(HumanoidBone::head))
      throw std::runtime_error("avatar '" + model.source + "': the gaze needs a chest or spine bone and a head bone");
    GazeSeat seat;
    seat.world_from_torso.position_m = world_of(torso_bone);
    // The avatar's facing: its model frame's rotation in the world (the seat's).
    const glm::dmat3 world_from_model(glm::mat3(pose.world_from_model));
    seat.world_from_torso.orientation = glm::normalize(glm::quat_cast(glm::dmat3(
        glm::normalize(world_from_model[0]), glm::normalize(world_from_model[1]), glm::normalize(world_from_model[2]))));
    glm::dvec3 eyes_world;
    if (model.humanoid.has(HumanoidBone::leftEye) && model.humanoid.has(HumanoidBone::rightEye)) {
      eyes_world = 0.5 * (world_of(HumanoidBone::leftEye) + world_of(HumanoidBone::rightEye));
    } else {
      eyes_world = world_of(HumanoidBone::head) + seat.world_from_torso.orientation * glm::dvec3(0.0, 0.08, 0.08);
    }
    seat.torso_eyes_m = in_torso(seat.world_from_torso, eyes_world);
    seat.torso_chest_m = glm::dvec3(0.0, 0.0, 0.10);
    seats.push_back(seat);
  }
  return seats;
}

std::vector<gaze::SeatPoints> seat_points(const std::vector<GazeSeat>& seats) {
  std::vector<gaze::SeatPoints> points;
  for (const GazeSeat& s : seats) {
    gaze::SeatPoints p;
    p.face_world_m = to_world(s.world_from_torso, s.torso_eyes_m);
    p.chest_world_m = to_world(s.world_from_torso, s.torso_chest_m);
    points.push_back(p);
  }
  return points;
}

}  // namespace mesen::show
