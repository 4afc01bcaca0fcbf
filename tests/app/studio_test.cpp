// A show over the network on one machine: `mesen studio` on a port the system picks, and
// `mesen participant --studio` on the simulated headset (real clock) joining it. The participant
// joins seat a and draws the other seat from the studio's states; the studio sees it join, takes
// its tracking and ends cleanly on SIGTERM. With a secret, the right one joins and a wrong one is
// refused. The studio's first line is waited for (its port), never slept on.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <regex>

#include "mesen/speech/audio_file.hpp"
#include "participant_run.hpp"

namespace mesen::app::test {
namespace {

// A small real-clock headset (frames as fast as lavapipe draws them, 30 a second at most), 60 frames.
std::map<std::string, std::string> headset(const std::string& name, int frames = 60) {
  const std::filesystem::path dir = fresh_dir(name);
  std::ofstream(dir / "scenario.toml") << "seat = \"a\"\nclock = \"real\"\n[display]\nrate_hz = 30\neye_width_px = 64\n"
                                          "eye_height_px = 72\n[session]\nstop_after_frames = " << frames << "\n";
  return simulated_headset(dir / "scenario.toml", dir);
}

TEST(StudioShow, AParticipantJoinsTheStudioAndTheirTrackingArrives) {
  Studio studio({});
  ASSERT_GT(studio.port, 0) << studio.output;
  const ParticipantRun run = run_mesen(
      {"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer", "alice"}, headset("studio_join"));
  const int studio_exit = studio.stop();
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("studio: joined show 'mesen' at 127.0.0.1:" + std::to_string(studio.port) + " in seat a"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(studio_exit, 0) << studio.output;
  EXPECT_NE(studio.output.find("seat a joined by 'alice'"), std::string::npos) << studio.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(studio.output, m, std::regex("([0-9]+) seat states sent, ([0-9]+) tracking messages received, "
                                                             "0 packets rejected, 0 joins refused")))
      << studio.output;
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_GT(std::stoi(m[2]), 10);  // about one a frame once joined
}

// A performer's live mic joined to a studio that takes it as the seat's (--participant-mics): an
// ALSA device fed from a file (no hardware) at the participant, its frames measured there and
// received by the studio's speech pipeline on the real clock.
TEST(StudioShow, AParticipantsLiveMicReachesTheStudio) {
  Studio studio({"--participant-mics"});
  ASSERT_GT(studio.port, 0) << studio.output;
  std::map<std::string, std::string> env = headset("studio_live_mic");
  env["ALSA_CONFIG_PATH"] = "/usr/share/alsa/alsa.conf:" MESEN_TEST_DATA_DIR "/capture.asoundrc";
  const ParticipantRun run = run_mesen({"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer",
                                        "alice", "--mic", "mesen_cli_mic"},
                                       env);
  studio.stop();
  EXPECT_EQ(run.exit_code, 0) << run.output;
  std::smatch sent, received;
  ASSERT_TRUE(std::regex_search(run.output, sent, std::regex("the mic: ([0-9]+) frames sent"))) << run.output;
  ASSERT_TRUE(std::regex_search(studio.output, received, std::regex("seat a's mic \\(its participant's\\): ([0-9]+) frames received")))
      << studio.output;
  std::printf("the participant sent %s mic frames, the studio received %s\n", sent[1].str().c_str(), received[1].str().c_str());
  EXPECT_GT(std::stoi(sent[1]), 50);  // 60 frames at 30 Hz: about 2 s of mic
  EXPECT_GT(std::stoi(received[1]), 50);
  EXPECT_NE(studio.output.find("seat a's mic is its participant's"), std::string::npos) << studio.output;
}

// The participants' mics and the show's sources disagree, and the studio says so once: a seat whose
// mic is its participant's, joined by one that sends none; a participant sending its mic to a
// show that hears the seat from its own audio.
TEST(StudioShow, AMicTheShowCannotUseOrDoesNotGetIsSaid) {
  {
    Studio studio({"--participant-mics"});
    ASSERT_GT(studio.port, 0) << studio.output;
    const ParticipantRun run = run_mesen({"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer", "alice"},
                                         headset("studio_no_mic", 120));
    studio.stop();
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(studio.output.find("seat a's mic is its participant's, but it has sent none in 2 s: start mesen participant with --mic"),
              std::string::npos)
        << studio.output;
  }
  {
    Studio studio({});
    ASSERT_GT(studio.port, 0) << studio.output;
    const ParticipantRun run =
        run_mesen({"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer", "alice", "--mic-file",
                   std::string(MESEN_ASSET_DIR) + "/conversation/two_mics.flac"},
                  headset("studio_unused_mic"));
    studio.stop();
    EXPECT_EQ(run.exit_code, 0) << run.output;
    const std::string said = "seat a's participant sends its mic, but the show hears seat a from its own audio";
    const size_t first = studio.output.find(said);
    EXPECT_NE(first, std::string::npos) << studio.output;
    EXPECT_EQ(studio.output.find(said, first + 1), std::string::npos) << "said once";
  }
}

// A show of three seats and a participant made for two: it joins, and says its seats and the
// show's differ (and how to see them all).
TEST(StudioShow, AParticipantForTwoSeatsInAShowOfThreeSaysSo) {
  const std::filesystem::path dir = fresh_dir("studio_three");
  speech::AudioClip silence;
  silence.channels = 3;
  silence.samples.assign(3 * 48000, 0.0f);
  speech::write_audio_file((dir / "three.wav").string(), silence, speech::AudioFormat::Wav16);
  Studio studio({"--seats", "3", "--conversation", (dir / "three.wav").string()});
  ASSERT_GT(studio.port, 0) << studio.output;
  const ParticipantRun run = run_mesen(
      {"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer", "alice"}, headset("studio_two_of_three"));
  studio.stop();
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("studio: the show has 3 seats and this participant 2 (give --seats 3"), std::string::npos)
      << run.output;
  EXPECT_NE(studio.output.find("show 'mesen' with 3 seats"), std::string::npos) << studio.output;
  // The studio says which files it draws; this participant's set and its missing seat differ.
  EXPECT_NE(run.output.find("studio: the set: the studio draws 'studio_three.glb', this participant 'studio.glb'"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("studio: seat c's avatar: the studio draws 'panelist.vrm', this participant nothing"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("seat a's avatar:"), std::string::npos) << run.output;  // the same host
}

TEST(StudioShow, OnlyTheRightSecretJoins) {
  const std::filesystem::path dir = fresh_dir("studio_secret");
  std::ofstream(dir / "right.secret") << "a long passphrase for the test show\n";
  std::ofstream(dir / "wrong.secret") << "another long passphrase, not it\n";
  Studio studio({"--secret-file", (dir / "right.secret").string()});
  ASSERT_GT(studio.port, 0) << studio.output;
  const std::string at = "127.0.0.1:" + std::to_string(studio.port);
  const ParticipantRun wrong = run_mesen({"participant", "--studio", at, "--performer", "mallory", "--secret-file",
                                          (dir / "wrong.secret").string()},
                                         headset("studio_wrong"));
  const ParticipantRun right = run_mesen({"participant", "--studio", at, "--performer", "alice", "--secret-file",
                                          (dir / "right.secret").string()},
                                         headset("studio_right"));
  studio.stop();
  EXPECT_NE(wrong.output.find("studio: refused (wrong secret)"), std::string::npos) << wrong.output;
  EXPECT_EQ(wrong.output.find("studio: joined"), std::string::npos) << wrong.output;
  EXPECT_NE(right.output.find("studio: joined show 'mesen'"), std::string::npos) << right.output;
  EXPECT_NE(right.output.find("studio: the set and every seat's avatar here are the studio's own files"), std::string::npos)
      << right.output;
  EXPECT_NE(studio.output.find("1 joins refused"), std::string::npos) << studio.output;
}

}  // namespace
}  // namespace mesen::app::test
