// Audio files cut short or not audio at all: each named for what is wrong, never read in part.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "mesen/speech/audio_file.hpp"

namespace mesen::speech {
namespace {

namespace fs = std::filesystem;

std::string error_reading(const std::string& path) {
  try {
    read_audio_file(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(read)";
}

// The first bytes of the bundled recording, as a file of this test's own.
std::string cut_copy(size_t bytes, const std::string& name) {
  std::ifstream in(MESEN_ASSETS_DIR "/conversation/two_mics.flac", std::ios::binary);
  std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  data.resize(std::min(bytes, data.size()));
  const std::string path = (fs::path(::testing::TempDir()) / name).string();
  std::ofstream(path, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
  return path;
}

TEST(AudioFile, TruncatedFlacSaysTruncatedAndHowMuchIsThere) {
  const std::string e = error_reading(cut_copy(100'000, "cut_100k.flac"));
  EXPECT_NE(e.find("truncated: it holds 1."), std::string::npos) << e;
  EXPECT_NE(e.find("of the 120.00 s its header promises"), std::string::npos) << e;
}

TEST(AudioFile, FlacCutInItsHeaderIsADamagedFlac) {
  const std::string e = error_reading(cut_copy(30, "cut_30.flac"));
  EXPECT_NE(e.find("a FLAC file, but truncated or damaged"), std::string::npos) << e;
  EXPECT_EQ(e.find("cannot read it"), std::string::npos) << e;
}

TEST(AudioFile, NotAudioAtAllCannotBeRead) {
  const std::string path = (fs::path(::testing::TempDir()) / "not_audio.flac").string();
  std::ofstream(path) << "hello";
  const std::string e = error_reading(path);
  EXPECT_NE(e.find("cannot read it"), std::string::npos) << e;
}

TEST(AudioFile, TheWholeBundledRecordingReads) {
  const AudioClip clip = read_audio_file(MESEN_ASSETS_DIR "/conversation/two_mics.flac");
  EXPECT_EQ(clip.channels, 2);
  EXPECT_NEAR(clip.length_s(), 120.0, 0.01);
}

}  // namespace
}  // namespace mesen::speech
