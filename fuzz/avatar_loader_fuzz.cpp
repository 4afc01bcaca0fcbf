// libFuzzer target for the avatar loader: any bytes either load into a model that pose
// evaluation can use, or give an AvatarError. Anything else (a crash, a sanitizer report, a
// different exception) is a bug. Build and run: see README.md "Fuzzing the avatar loader".
#include <cstdint>
#include <cstdlib>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mesen::avatar;
  LoadOptions options;
  options.max_decoded_bytes = std::size_t{256} << 20;  // stay inside libFuzzer's memory limit
  options.max_image_side_px = 2048;
  try {
    const AvatarModel model = load_avatar_from_memory({data, size}, "fuzz.glb", options);
    AvatarPose pose;
    for (const Expression& e : model.expressions) pose.expression_weights[e.name] = 1.0f;
    pose.look = LookAngles{20.0f, 10.0f};
    for (auto& r : pose.bone_rotations) r = glm::angleAxis(0.5f, glm::vec3(0.0f, 1.0f, 0.0f));
    evaluate_pose(model, pose);
    for (const Mesh& mesh : model.meshes)
      for (const Primitive& p : mesh.primitives) four_strongest_influences(p);
  } catch (const AvatarError&) {
    // a clean refusal
  } catch (...) {
    std::abort();  // any other exception escaped the loader's guard
  }
  return 0;
}
