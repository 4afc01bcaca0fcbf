// Which files a show draws (showlive/model_identity): a file is known by its bytes, not its name;
// a participant is told each file that differs from the studio's, and nothing when all match.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesen/net/codec.hpp"
#include "showlive/model_identity.hpp"

namespace mesen::app {
namespace {

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mesen_model_identity";
  std::filesystem::create_directories(dir / "other");
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

TEST(ModelIdentity, AFileIsKnownByItsBytesAndNamedWithoutItsFolders) {
  const net::ModelInfo a = model_info(1, write_file("guest.vrm", "one avatar"));
  const net::ModelInfo b = model_info(1, write_file("other/guest.vrm", "another avatar"));
  EXPECT_EQ(a.name, "guest.vrm");
  EXPECT_EQ(a.seat, 1);
  EXPECT_EQ(a.name, b.name);
  EXPECT_NE(a.hash, b.hash);
  EXPECT_EQ(model_info(1, write_file("again.vrm", "one avatar")).hash, a.hash);
  EXPECT_EQ(model_info(0, write_file("n\xc3\xa9o.vrm", "x")).name, "n??o.vrm");  // printable ASCII on the wire
}

TEST(ModelIdentity, EachDifferenceIsSaidAndNoneWhenAllMatch) {
  const std::string set = write_file("studio.glb", "the set"), host = write_file("host.vrm", "host"),
                    guest = write_file("guest.vrm", "guest"), bob = write_file("other/guest.vrm", "bob");
  const std::vector<net::ModelInfo> studio = show_model_infos(set, {host, guest});
  const std::optional<net::ModelInfo> studio_set = studio[0];
  const std::vector<std::optional<net::ModelInfo>> studio_seats = {studio[1], studio[2]};
  EXPECT_TRUE(model_differences(studio_set, studio_seats, show_model_infos(set, {host, guest})).empty());
  const std::vector<std::string> swapped = model_differences(studio_set, studio_seats, show_model_infos(set, {guest, host}));
  ASSERT_EQ(swapped.size(), 2u);
  EXPECT_EQ(swapped[0], "seat a's avatar: the studio draws 'host.vrm', this participant 'guest.vrm'");
  const std::vector<std::string> same_name = model_differences(studio_set, studio_seats, show_model_infos(set, {host, bob}));
  ASSERT_EQ(same_name.size(), 1u);
  EXPECT_EQ(same_name[0], "seat b's avatar: the studio draws 'guest.vrm', this participant 'guest.vrm' (another file of that name)");
  const std::vector<std::string> fewer = model_differences(studio_set, studio_seats, show_model_infos(set, {host}));
  ASSERT_EQ(fewer.size(), 1u);
  EXPECT_EQ(fewer[0], "seat b's avatar: the studio draws 'guest.vrm', this participant nothing");
}

}  // namespace
}  // namespace mesen::app
