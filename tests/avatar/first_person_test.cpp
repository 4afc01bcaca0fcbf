// What an avatar's wearer sees of it from inside (VRM firstPerson): the bundled avatars' head,
// eyes, lids and mouth are thirdPersonOnly and their body both; without annotations (auto) the
// geometry decides: the head mesh, skinned to the head, is hidden, the body is not. A bad
// annotation is an error naming it.
#include <gtest/gtest.h>

#include "mesen/avatar/first_person.hpp"
#include "mesen/avatar/load.hpp"
#include "test_files.hpp"

namespace mesen::avatar {
namespace {

const AvatarModel& host() {
  static const AvatarModel m = load_avatar(std::string(MESEN_ASSETS_DIR) + "/avatars/host.vrm");
  return m;
}

int node_named(const AvatarModel& m, const std::string& suffix) {
  for (size_t n = 0; n < m.nodes.size(); ++n)
    if (m.nodes[n].mesh >= 0 && m.nodes[n].name.size() >= suffix.size() &&
        m.nodes[n].name.compare(m.nodes[n].name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return int(n);
  return -1;
}

bool hidden(const AvatarModel& m, int node) {
  bool any = false;
  for (const Primitive& p : m.meshes[size_t(m.nodes[size_t(node)].mesh)].primitives) any = any || hidden_in_first_person(m, node, p);
  return any;
}

TEST(FirstPerson, TheBundledAvatarsAnnotationsHideTheHeadOnly) {
  const int head = node_named(host(), "_head"), body = node_named(host(), "_body");
  ASSERT_GE(head, 0);
  ASSERT_GE(body, 0);
  EXPECT_EQ(host().nodes[size_t(head)].first_person, FirstPerson::third_person_only);
  EXPECT_EQ(host().nodes[size_t(body)].first_person, FirstPerson::both);
  EXPECT_TRUE(hidden(host(), head));
  EXPECT_FALSE(hidden(host(), body));
  EXPECT_FALSE(only_in_first_person(host(), head));
}

TEST(FirstPerson, WithoutAnnotationsWhatFollowsTheHeadIsHidden) {
  AvatarModel m = host();
  for (Node& n : m.nodes) n.first_person = FirstPerson::automatic;
  EXPECT_TRUE(hidden(m, node_named(m, "_head")));
  EXPECT_TRUE(hidden(m, node_named(m, "_eyes")));
  EXPECT_FALSE(hidden(m, node_named(m, "_body")));
}

TEST(FirstPerson, ABadAnnotationIsAnErrorNamingIt) {
  std::string ext = test::vrm1_extension(test::vrm1_human_bones());
  const size_t at = ext.find("\"expressions\"");
  ASSERT_NE(at, std::string::npos);
  ext.insert(at, R"("firstPerson": {"meshAnnotations": [{"node": 0, "type": "sideways"}]}, )");
  try {
    load_avatar_from_memory(test::vrm1_glb(ext), "annotated.vrm");
    FAIL() << "loaded";
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("VRMC_vrm.firstPerson.meshAnnotations[0].type"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mesen::avatar
