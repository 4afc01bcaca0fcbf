// The show file: what it gives, what it leaves to the built-in show, and every mistake refused
// by file, line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "cli/usage_error.hpp"
#include "studio/show_file.hpp"

namespace mesen::app {
namespace {

std::filesystem::path write_show(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mesen_show_file_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string refusal(const std::string& text) {
  const std::filesystem::path path = write_show("bad.toml", text);
  try {
    read_show_file(path);
  } catch (const cli::UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ShowFile, WhatItGivesAndWhatItLeaves) {
  const std::filesystem::path path = write_show("late.toml", R"(name = "late-night"
rate_hz = 60
seed = 7
preset = "paper"
[audio]
source = "file"
file = "talk.flac"
[[seats]]
name = "Ada"
alpha = 0.8
sigma = 0.1
host = true
[[seats]]
name = "Bo"
beta = 0.5
)");
  const ShowFile show = read_show_file(path);
  EXPECT_EQ(show.name, "late-night");
  EXPECT_DOUBLE_EQ(show.rate_hz, 60.0);
  EXPECT_EQ(show.seed, 7u);
  EXPECT_EQ(show.preset, "paper");
  EXPECT_EQ(show.conversation, (path.parent_path() / "talk.flac").string());  // beside the show file
  EXPECT_FALSE(show.mics);
  ASSERT_EQ(show.seats.size(), 2u);
  EXPECT_EQ(show.seats[0].name, "Ada");
  EXPECT_DOUBLE_EQ(show.seats[0].personality.alpha, 0.8);
  EXPECT_DOUBLE_EQ(show.seats[0].personality.beta, 1.0);  // left to the default
  EXPECT_DOUBLE_EQ(show.seats[0].personality.sigma_alpha, 0.1);
  EXPECT_DOUBLE_EQ(show.seats[0].personality.sigma_beta, 0.1);
  EXPECT_TRUE(show.seats[0].personality.is_host);
  EXPECT_EQ(show.seats[1].name, "Bo");
  EXPECT_DOUBLE_EQ(show.seats[1].personality.beta, 0.5);
  EXPECT_FALSE(show.seats[1].personality.is_host);

  const ShowFile empty = read_show_file(write_show("empty.toml", "# nothing but defaults\n"));
  const ShowFile builtin = default_show();
  EXPECT_EQ(empty.name, builtin.name);
  EXPECT_EQ(empty.preset, "natural");
  EXPECT_TRUE(empty.conversation.empty());  // the bundled one
  ASSERT_EQ(empty.seats.size(), 2u);
  EXPECT_EQ(empty.seats[0].name, "Host");
  EXPECT_EQ(empty.seats[1].name, "Guest");

  const ShowFile live = read_show_file(write_show("live.toml", "[audio]\nsource = \"interface\"\ndevice = \"Scarlett\"\n"));
  ASSERT_TRUE(live.mics);
  EXPECT_EQ(live.mics->name, "Scarlett");
  EXPECT_EQ(read_show_file(write_show("index.toml", "[audio]\nsource = \"interface\"\ndevice = \"3\"\n")).mics->index, 3);
}

// Four seats with a set and an avatar of the show's own, relative to the file; the seats left
// without an avatar take the bundled one (empty here), and default names go on past Guest; the
// fourth seat's mic is its participant's.
TEST(ShowFile, ThreeSeatsWithASetAndAvatars) {
  const std::filesystem::path path = write_show("three.toml", R"(set = "sets/round.glb"
[[seats]]
avatar = "people/ann.vrm"
head = "model"
audio = { source = "file", file = "mics/ann.flac", channel = 1 }
[[seats]]
name = "Bo"
preset = "paper"
head = "blend"
blend = 0.25
audio = { source = "interface", device = "Scarlett", channel = 3 }
[[seats]]
[[seats]]
avatar = "people/dee.vrm"
audio = { source = "participant" }
)");
  const ShowFile show = read_show_file(path);
  ASSERT_EQ(show.seats.size(), 4u);
  ASSERT_TRUE(show.seats[3].audio.has_value());
  EXPECT_EQ(show.seats[3].audio->source, SeatAudio::Source::participant);
  EXPECT_EQ(show.set, (path.parent_path() / "sets/round.glb").string());
  EXPECT_EQ(show.seats[0].avatar, (path.parent_path() / "people/ann.vrm").string());
  EXPECT_EQ(show.seats[0].name, "Host");
  EXPECT_EQ(show.seats[1].name, "Bo");
  EXPECT_TRUE(show.seats[1].avatar.empty());
  EXPECT_EQ(show.seats[2].name, "Panelist");
  EXPECT_EQ(show.seats[0].head_mode, show::HeadMode::model);
  EXPECT_EQ(show.seats[1].head_mode, show::HeadMode::blend);
  EXPECT_DOUBLE_EQ(show.seats[1].blend_weight, 0.25);
  EXPECT_EQ(show.seats[2].head_mode, show::HeadMode::hmd);  // the default
  ASSERT_TRUE(show.seats[0].audio.has_value());
  EXPECT_EQ(show.seats[0].audio->source, SeatAudio::Source::file);
  EXPECT_EQ(show.seats[0].audio->file, (path.parent_path() / "mics/ann.flac").string());
  EXPECT_EQ(show.seats[0].audio->channel, 1);
  ASSERT_TRUE(show.seats[1].audio.has_value());
  EXPECT_EQ(show.seats[1].audio->source, SeatAudio::Source::interface);
  EXPECT_EQ(show.seats[1].audio->device->name, "Scarlett");
  EXPECT_EQ(show.seats[1].audio->channel, 3);
  EXPECT_FALSE(show.seats[2].audio.has_value());
  EXPECT_EQ(show.seats[1].preset, "paper");
  EXPECT_TRUE(show.seats[0].preset.empty());  // the show's
  EXPECT_EQ(default_show(3).seats.size(), 3u);
}

TEST(ShowFile, TheDirectorsThresholdsComeFromIt) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "director_show.toml";
  std::ofstream(path) << "seed = 7\n[director]\nmin_shot_s = 3\nmax_shot_s = 20\nreaction_chance = 0\n";
  const ShowFile show = read_show_file(path);
  EXPECT_EQ(show.director.min_shot_s, 3.0);
  EXPECT_EQ(show.director.max_shot_s, 20.0);
  EXPECT_EQ(show.director.reaction_chance, 0.0);
  EXPECT_EQ(show.director.turn_before_cut_s, broadcast::DirectorRules{}.turn_before_cut_s);  // what it leaves
  EXPECT_EQ(show.director.seed, 7u);  // the show's seed
}

TEST(ShowFile, MistakesAreRefusedByLineAndColumn) {
  EXPECT_THAT(refusal("rate = 90\n"), testing::EndsWith("bad.toml:1:1: unknown key 'rate' in the show (expected name, rate_hz, seed, preset, set, audio, seats, director)"));
  EXPECT_THAT(refusal("rate_hz = 5000\n"), testing::EndsWith("bad.toml:1:11: 'rate_hz' must be a number from 10 to 500"));
  EXPECT_THAT(refusal("name = 3\n"), testing::EndsWith("bad.toml:1:8: 'name' must be text in quotes"));
  EXPECT_THAT(refusal("preset = \"lively\"\n"), testing::EndsWith("bad.toml:1:10: preset 'lively': expected paper or natural"));
  EXPECT_THAT(refusal("seed = 1.5\n"), testing::EndsWith("bad.toml:1:8: 'seed' must be a whole number"));
  EXPECT_THAT(refusal("[audio]\nsource = \"radio\"\n"), testing::EndsWith("bad.toml:2:10: source 'radio': expected file or interface"));
  EXPECT_THAT(refusal("[audio]\nsource = \"interface\"\n"), testing::HasSubstr("bad.toml:1:1: source = \"interface\" needs device"));
  EXPECT_THAT(refusal("[audio]\ndevice = \"x\"\n"), testing::EndsWith("bad.toml:2:10: 'device' is for source = \"interface\""));
  EXPECT_THAT(refusal("[[seats]]\nname = \"A\"\n"), testing::HasSubstr("1 seats: a show has 2 to 8"));
  EXPECT_THAT(refusal("[[seats]]\n[[seats]]\n[[seats]]\n[[seats]]\n"),
              testing::HasSubstr("4 seats: the bundled sets have 2 or 3; give set = \"…\" with a set of 4 seats"));
  EXPECT_THAT(refusal("set = \"big.glb\"\n[[seats]]\n[[seats]]\n[[seats]]\n[[seats]]\n"),
              testing::EndsWith("bad.toml:5:1: seat 4 needs avatar = \"…\" (the bundled avatars are for three seats)"));
  EXPECT_THAT(refusal("[[seats]]\nalpha = 2\n[[seats]]\n"), testing::EndsWith("bad.toml:2:9: 'alpha' must be a number from 0 to 1.5"));
  EXPECT_THAT(refusal("[[seats]]\nmood = \"happy\"\n[[seats]]\n"), testing::HasSubstr("bad.toml:2:1: unknown key 'mood' in [[seats]]"));
  EXPECT_THAT(refusal("[[seats]]\nhost = \"yes\"\n[[seats]]\n"), testing::EndsWith("bad.toml:2:8: 'host' must be true or false"));
  EXPECT_THAT(refusal("[[seats]]\npreset = \"shy\"\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:10: preset 'shy': expected paper or natural"));
  EXPECT_THAT(refusal("[[seats]]\nhead = \"eyes\"\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:8: head 'eyes': expected model, hmd or blend"));
  EXPECT_THAT(refusal("[[seats]]\nblend = 2\n[[seats]]\n"), testing::EndsWith("bad.toml:2:9: 'blend' must be a number from 0 to 1"));
  EXPECT_THAT(refusal("[[seats]]\naudio = { source = \"file\" }\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:9: source = \"file\" needs file = \"…\""));
  EXPECT_THAT(refusal("[[seats]]\naudio = { source = \"file\", file = \"a.wav\", channel = 1.5 }\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:54: 'channel' must be a whole number"));
  EXPECT_THAT(refusal("[[seats]]\naudio = { source = \"radio\" }\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:20: source 'radio': expected file, participant or interface"));
  EXPECT_THAT(refusal("[[seats]]\naudio = { source = \"participant\", channel = 1 }\n[[seats]]\n"),
              testing::EndsWith("bad.toml:2:45: 'channel' is the participant's (--mic), not the show's"));
  EXPECT_THAT(refusal("[audio]\nsource = \"participant\"\n"),
              testing::EndsWith("bad.toml:2:10: source 'participant': expected file or interface"));
  EXPECT_THAT(refusal("[director]\nmax_shot_s = 2\n"),
              testing::EndsWith("bad.toml:1:1: director: max_shot_s must be longer than min_shot_s"));
  EXPECT_THAT(refusal("[director]\nreaction_chance = 2\n"),
              testing::EndsWith("bad.toml:2:19: 'reaction_chance' must be a number from 0 to 1"));
  EXPECT_THAT(refusal("[director]\ncuts = 3\n"), testing::HasSubstr("bad.toml:2:1: unknown key 'cuts' in [director]"));
  EXPECT_THAT(refusal("name = \"unclosed\n"), testing::HasSubstr("bad.toml:1:"));  // the TOML reader's own words
  EXPECT_THAT(refusal("name = \"a-name-much-longer-than-thirty-two-characters\"\n"), testing::HasSubstr("bad.toml:1:8: "));
  try {
    read_show_file("/nonexistent/show.toml");
    ADD_FAILURE() << "a missing file was read";
  } catch (const cli::UsageError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("/nonexistent/show.toml"));
  }
}

}  // namespace
}  // namespace mesen::app
