// Each seat's mic from where the show file says: its own file's channel, the conversation's
// channel k, or an interface (silent in the files' audio, live in the capture).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "cli/usage_error.hpp"
#include "mesen/speech/audio_file.hpp"
#include "studio/seat_audio.hpp"

namespace mesen::app {
namespace {

// A clip whose channel c holds the constant (c + 1) × step, so where each sample came from shows.
std::string write_clip(const std::string& name, int channels, int rate_hz, double seconds, float step) {
  speech::AudioClip clip;
  clip.sample_rate_hz = rate_hz;
  clip.channels = channels;
  clip.samples.resize(size_t(seconds * rate_hz) * size_t(channels));
  for (size_t f = 0; f < clip.frames(); ++f)
    for (int c = 0; c < channels; ++c) clip.at(f, c) = float(c + 1) * step;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mesen_seat_audio_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  speech::write_audio_file(path, clip, speech::AudioFormat::Wav16);
  return path;
}

TEST(SeatAudio, EachSeatFromItsOwnFileTheConversationOrNothing) {
  const std::string conversation = write_clip("talk.wav", 2, 48000, 2.0, 0.1f);
  const std::string own = write_clip("own.wav", 3, 48000, 3.0, 0.05f);
  // Seat a: the conversation's channel 0; seat b: own.wav's channel 2; seat c: an interface.
  const std::vector<std::optional<SeatAudio>> seats = {
      std::nullopt, SeatAudio{SeatAudio::Source::file, own, {}, 2},
      SeatAudio{SeatAudio::Source::interface, {}, speech::CaptureDevice::named("Scarlett"), 1}};
  const speech::AudioClip clip = seats_audio_from_files(conversation, seats);
  ASSERT_EQ(clip.channels, 3);
  EXPECT_EQ(clip.sample_rate_hz, 48000);
  EXPECT_EQ(clip.frames(), size_t(3 * 48000));  // the longest file
  EXPECT_NEAR(clip.at(100, 0), 0.1f, 1e-3f);     // conversation, channel 0
  EXPECT_NEAR(clip.at(100, 1), 0.15f, 1e-3f);    // own.wav, channel 2
  EXPECT_EQ(clip.at(100, 2), 0.0f);              // the interface's seat
  EXPECT_EQ(clip.at(2 * 48000 + 10, 0), 0.0f);   // the conversation ended: silence after it

  const LiveMics live = live_mics(std::nullopt, seats);
  EXPECT_EQ(live.capture_seat, (std::vector<int>{-1, -1, 0}));
  ASSERT_EQ(live.config.seats.size(), 1u);
  EXPECT_EQ(live.config.seats[0].channel, 1);
  // With the show's interface for every seat without its own: seat a from it, channel 0.
  const LiveMics all = live_mics(speech::CaptureDevice::at_index(3), seats);
  EXPECT_EQ(all.capture_seat, (std::vector<int>{0, -1, 1}));
  EXPECT_EQ(all.config.seats[0].device.index, 3);
}

TEST(SeatAudio, AChannelTheFileDoesNotHaveIsNamed) {
  const std::string mono = write_clip("mono.wav", 1, 48000, 0.5, 0.1f);
  try {
    seats_audio_from_files(mono, {std::nullopt, std::nullopt});
    FAIL() << "expected an error";
  } catch (const cli::UsageError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("mono.wav': 1 channel; seat b wants channel 1 (from 0)"));
  }
}

}  // namespace
}  // namespace mesen::app
