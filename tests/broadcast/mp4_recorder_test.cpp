// The recorder writes an MP4 that FFmpeg reads back: frames, size, rate, audio of the same
// length, pictures in order; bad options and unwritable files refused by name.
#include "mesen/broadcast/mp4_recorder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mp4_probe.hpp"

namespace mesen::broadcast {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 96;
constexpr int kFps = 30, kRate = 48000;

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mesen_recorder_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Frame k: grey up to frame 29, then red; a 440 Hz tone all along, a click at 1.5 s.
std::vector<uint8_t> picture(int k) {
  std::vector<uint8_t> rgba(size_t(kWidth) * kHeight * 4, 255);
  for (size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = k < 30 ? 128 : 220;
    rgba[i + 1] = k < 30 ? 128 : 30;
    rgba[i + 2] = k < 30 ? 128 : 30;
  }
  return rgba;
}

RecordingOptions small(const std::filesystem::path& path) {
  RecordingOptions o;
  o.path = path;
  o.width_px = kWidth;
  o.height_px = kHeight;
  o.fps = kFps;
  o.audio_rate_hz = kRate;
  return o;
}

void record_two_seconds(Mp4Recorder& recorder) {
  std::vector<float> hop(kRate / kFps);
  long sample = 0;
  for (int k = 0; k < 2 * kFps; ++k) {
    ASSERT_TRUE(recorder.add_video(picture(k), uint64_t(k)));
    for (float& s : hop) {
      s = 0.2f * float(std::sin(2.0 * M_PI * 440.0 * double(sample) / kRate));
      if (sample >= kRate * 3 / 2 && sample < kRate * 3 / 2 + 48) s = 0.9f;
      ++sample;
    }
    recorder.add_audio(hop);
  }
}

TEST(Mp4Recorder, WritesH264AndAacThatReadBackFrameForFrame) {
  const std::filesystem::path path = scratch("two_seconds.mp4");
  Mp4Recorder recorder(small(path));
  record_two_seconds(recorder);
  EXPECT_EQ(recorder.finish(), "");
  EXPECT_EQ(recorder.stats().frames_encoded, 60u);
  EXPECT_EQ(recorder.stats().frames_dropped, 0u);
  EXPECT_EQ(recorder.stats().bytes, std::filesystem::file_size(path));

  const testing::Probed probed = testing::probe_mp4(path.string());
  EXPECT_EQ(probed.video_codec, "h264");
  EXPECT_EQ(probed.audio_codec, "aac");
  EXPECT_EQ(probed.width_px, int(kWidth));
  EXPECT_EQ(probed.height_px, int(kHeight));
  EXPECT_NEAR(probed.fps, 30.0, 1e-6);
  ASSERT_EQ(probed.frames.size(), 60u);
  EXPECT_NEAR(probed.video_duration_s(), 2.0, 1e-9);
  EXPECT_NEAR(probed.audio_duration_s(), 2.0, 1.0 / kFps);  // the same length, to a frame
  // The file starts with AAC's priming (1024 samples, 21 ms): the muxer moves the pictures that
  // much later with the sound, and the first picture is shown from the file's start.
  const double start_s = probed.frames[1].time_s - 1.0 / kFps;
  EXPECT_NEAR(start_s, 1024.0 / kRate, 1e-4);  // in the muxer's time base
  EXPECT_LE(probed.frames[0].time_s, start_s);
  EXPECT_NEAR(probed.audio_start_s, 0.0, 1e-9);
  for (int k = 0; k < 60; ++k) {
    if (k > 0) {
      EXPECT_NEAR(probed.frames[size_t(k)].time_s - start_s, k / 30.0, 1e-6) << k;
    }
    const uint8_t red = probed.frames[size_t(k)].thumb_rgb[0];
    EXPECT_NEAR(red, k < 30 ? 128 : 220, 8) << k;  // the change comes at frame 30, not before or after
  }
  // The click is where it was put against the pictures, to a video frame (here to the sample:
  // the priming moved both alike).
  size_t loudest = 0;
  for (size_t i = 0; i < probed.audio.size(); ++i)
    if (std::abs(probed.audio[i]) > std::abs(probed.audio[loudest])) loudest = i;
  EXPECT_NEAR(probed.audio_time_s(loudest) - start_s, 1.5, 1.0 / kFps);
}

TEST(Mp4Recorder, PictureAndSoundStayTogetherOverTenMinutes) {
  // Ten minutes and a second at 30 fps: the picture turns white and a click sounds at 1 s and at
  // 600 s; both come back where they were put against each other, to within a video frame.
  RecordingOptions o = small(scratch("ten_minutes.mp4"));
  o.width_px = 32;
  o.height_px = 18;
  o.preset = "ultrafast";
  Mp4Recorder recorder(o);
  const std::vector<uint8_t> black(32 * 18 * 4, 0), white(32 * 18 * 4, 255);
  std::vector<float> hop(kRate / kFps);
  const auto marked = [](long frame) { return frame == 30 || frame == 600 * 30; };
  for (long k = 0; k < 601 * kFps; ++k) {
    ASSERT_TRUE(recorder.add_video(marked(k) ? white : black, uint64_t(k)));
    for (size_t i = 0; i < hop.size(); ++i) hop[i] = marked(k) && i < 48 ? 0.9f : 0.0f;
    recorder.add_audio(hop);
  }
  ASSERT_EQ(recorder.finish(), "");
  const testing::Probed probed = testing::probe_mp4(o.path.string());
  ASSERT_EQ(probed.frames.size(), size_t(601 * kFps));
  EXPECT_NEAR(probed.audio_duration_s(), 601.0, 1.0 / kFps);
  std::vector<double> flashes, clicks;
  for (const testing::ProbedFrame& f : probed.frames)
    if (f.thumb_rgb[0] > 128) flashes.push_back(f.time_s);
  for (size_t i = 1; i < probed.audio.size(); ++i)
    if (std::abs(probed.audio[i]) > 0.3f && std::abs(probed.audio[i - 1]) <= 0.3f &&
        (clicks.empty() || probed.audio_time_s(i) - clicks.back() > 1.0))
      clicks.push_back(probed.audio_time_s(i));
  ASSERT_EQ(flashes.size(), 2u);
  ASSERT_EQ(clicks.size(), 2u);
  for (size_t m = 0; m < 2; ++m) {
    std::printf("mark %zu: picture at %.4f s, sound at %.4f s\n", m, flashes[m], clicks[m]);
    EXPECT_NEAR(clicks[m], flashes[m], 1.0 / kFps);
  }
  EXPECT_NEAR(flashes[1] - flashes[0], 599.0, 1e-3);
  EXPECT_NEAR(clicks[1] - clicks[0], 599.0, 1.0 / kRate * 48);
}

TEST(Mp4Recorder, AFileCutOffBeforeTheEndStillPlaysUpToItsLastFragment) {
  const std::filesystem::path path = scratch("cut_off.mp4");
  {
    Mp4Recorder recorder(small(path));
    record_two_seconds(recorder);
    recorder.finish();
  }
  // As a crash would leave it: the last few kilobytes never written.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - size / 4);
  const testing::Probed probed = testing::probe_mp4(path.string());
  ASSERT_GE(probed.frames.size(), 30u);  // the first second's fragment at least, as it was
  for (size_t k = 0; k < 30; ++k) EXPECT_NEAR(probed.frames[k].thumb_rgb[0], 128, 8) << k;
}

TEST(Mp4Recorder, TheRealClockDropsWhatTheEncoderCannotTakeAndCountsIt) {
  RecordingOptions o = small(scratch("busy.mp4"));
  o.drop_when_busy = true;
  o.queue_frames = 1;
  Mp4Recorder recorder(o);
  uint64_t taken = 0;
  for (int k = 0; k < 120; ++k) taken += recorder.add_video(picture(k), uint64_t(k)) ? 1 : 0;
  recorder.finish();
  const Mp4Recorder::Stats stats = recorder.stats();
  EXPECT_EQ(stats.frames_encoded, taken);
  EXPECT_EQ(stats.frames_encoded + stats.frames_dropped, 120u);
  EXPECT_GT(stats.frames_dropped, 0u);  // 120 frames handed over without a pause
}

TEST(Mp4Recorder, BadOptionsAndUnwritableFilesAreRefusedByName) {
  RecordingOptions o = small(scratch("bad.mp4"));
  o.width_px = 161;
  EXPECT_THROW(check_recording_options(o), RecordingError);
  o = small(scratch("bad.mp4"));
  o.crf = 60;
  EXPECT_THROW(Mp4Recorder{o}, RecordingError);
  o = small("/nonexistent/folder/show.mp4");
  try {
    Mp4Recorder recorder(o);
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("/nonexistent/folder/show.mp4: cannot write the file")) << e.what();
  }
  o = small(scratch("bad.mp4"));
  o.preset = "warp";
  try {
    Mp4Recorder recorder(o);
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find("preset 'warp'"), std::string::npos) << e.what();
  }
}

TEST(Mp4Recorder, AFullDiskIsSaidNotHiddenAndTheShowGoesOn) {
  // /dev/full takes the file's opening and fails every write with ENOSPC, as a full disk does.
  std::string said;
  try {
    Mp4Recorder recorder(small("/dev/full"));
    record_two_seconds(recorder);  // never blocks or throws, whatever the file does
    said = recorder.finish();
  } catch (const RecordingError& e) {
    said = e.what();
  }
  EXPECT_TRUE(said.starts_with("/dev/full: ")) << said;
  EXPECT_NE(said.find("No space left on device"), std::string::npos) << said;
}

TEST(Mp4Recorder, AFrameOfTheWrongSizeIsRefusedNotEncoded) {
  Mp4Recorder recorder(small(scratch("wrong.mp4")));
  EXPECT_FALSE(recorder.add_video(std::vector<uint8_t>(100), 0));
  EXPECT_NE(recorder.finish().find("not the recording's size"), std::string::npos);
}

}  // namespace
}  // namespace mesen::broadcast
