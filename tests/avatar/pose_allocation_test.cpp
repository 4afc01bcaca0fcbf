// Posing an avatar every frame allocates nothing once the storage has grown: the renderer calls
// evaluate_pose for every avatar every frame (README "Live code": no allocation per frame where
// it can be avoided). Counted by replacing the global operator new in this test program only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace mesen::avatar {
namespace {

TEST(PoseAllocation, ASecondEvaluationIntoTheSameStorageAllocatesNothing) {
  const AvatarModel model = load_avatar(MESEN_ASSETS_DIR "/avatars/host.vrm");
  AvatarPose pose;
  pose.expression_weights["aa"] = 0.6f;
  pose.expression_weights["blink"] = 1.0f;
  pose.look = LookAngles{12.0f, -4.0f};
  pose.set_rotation(HumanoidBone::head, glm::angleAxis(0.3f, glm::vec3(0.0f, 1.0f, 0.0f)));
  EvaluatedPose out;
  PoseScratch scratch;
  evaluate_pose(model, pose, out, scratch);  // grows the storage
  const EvaluatedPose reference = evaluate_pose(model, pose);

  pose.look = LookAngles{-20.0f, 5.0f};  // the next frame: another look, the same shape
  const long before = allocations.load();
  evaluate_pose(model, pose, out, scratch);
  const long during = allocations.load() - before;
  EXPECT_EQ(during, 0) << "allocations in one frame's evaluate_pose";
  // The control: a fresh evaluation's storage is allocated, and counted.
  const long fresh_before = allocations.load();
  const EvaluatedPose fresh = evaluate_pose(model, pose);
  EXPECT_GT(allocations.load() - fresh_before, 0);

  // And the reused storage gives what a fresh evaluation gives.
  pose.look = LookAngles{12.0f, -4.0f};
  evaluate_pose(model, pose, out, scratch);
  ASSERT_EQ(out.model_from_node.size(), reference.model_from_node.size());
  for (size_t n = 0; n < out.model_from_node.size(); ++n) EXPECT_EQ(out.model_from_node[n], reference.model_from_node[n]) << n;
  EXPECT_EQ(out.expression_weights, reference.expression_weights);
  EXPECT_EQ(out.morph_weights_by_node, reference.morph_weights_by_node);
}

}  // namespace
}  // namespace mesen::avatar
