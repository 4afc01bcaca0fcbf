// Seats whose mics are measured at their performers' PCs (the show file's source = "participant"):
// each participant's OwnMic puts its frames into the tracking, the codec quantises them, and the
// studio's ConversationFeed aligns them before the crosstalk gate. On the virtual clock the show
// decides as it does with the mics at the studio; through 10% loss and 0–50 ms jitter at 90 Hz
// it still does on nearly every frame, waiting for the mics no longer than they take to come.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "mesen/avatar/load.hpp"
#include "mesen/net/codec.hpp"
#include "mesen/net/impairment.hpp"
#include "mesen/show/seating.hpp"
#include "mesen/show/studio_set.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/rttm.hpp"
#include "showlive/conversation_feed.hpp"
#include "showlive/own_mic.hpp"

namespace mesen::app {
namespace {

const std::string assets = MESEN_ASSET_DIR;
constexpr double kShowS = 20.0;
constexpr double kRateHz = 90.0;

struct Show {
  speech::AudioClip clip;  // the first kShowS of the bundled conversation
  show::ConversationSetup setup;
};

const Show& bundled() {
  static const Show s = [] {
    Show made;
    const speech::AudioClip whole = speech::read_audio_file(assets + "/conversation/two_mics.flac");
    made.clip.channels = whole.channels;
    made.clip.sample_rate_hz = whole.sample_rate_hz;
    made.clip.samples.assign(whole.samples.begin(),
                             whole.samples.begin() + long(kShowS * whole.sample_rate_hz) * whole.channels);
    const show::StudioSet set = show::load_studio_set(assets + "/set/studio.glb");
    std::vector<avatar::AvatarModel> avatars;
    std::vector<avatar::AvatarPose> seated;
    for (const char* name : {"host", "guest"}) avatars.push_back(avatar::load_avatar(assets + "/avatars/" + name + ".vrm"));
    for (size_t k = 0; k < 2; ++k) {
      avatar::AvatarPose pose;
      pose.world_from_model = show::world_from_model_at_seat(avatars[k], set.world_from_seat_hips[k]);
      show::add_seated_pose(pose);
      seated.push_back(pose);
    }
    made.setup.seats = show::gaze_seats(avatars, seated);
    made.setup.sample_rate_hz = made.clip.sample_rate_hz;
    return made;
  }();
  return s;
}

// Every hop's speaking flag per seat, as the feed pushed it.
struct Flags {
  std::vector<std::vector<bool>> speaking{2};
  void watch(ConversationFeed& feed) {
    feed.on_hop([this, &feed](std::span<const std::span<const float>>) {
      for (size_t k = 0; k < 2; ++k) speaking[k].push_back(feed.driver().voice()[k].speaking);
    });
  }
};

double agreement(const Flags& a, const Flags& b, size_t k) {
  const size_t n = std::min(a.speaking[k].size(), b.speaking[k].size());
  size_t same = 0;
  for (size_t i = 0; i < n; ++i) same += a.speaking[k][i] == b.speaking[k][i];
  return n == 0 ? 0.0 : double(same) / double(n);
}

Flags at_the_studio() {
  ConversationFeed feed(bundled().clip, bundled().setup);
  Flags flags;
  flags.watch(feed);
  for (int tick = 0; tick <= int(kShowS * kRateHz); ++tick) feed.advance_to(tick / kRateHz);
  return flags;
}

// A participant per seat, each with its channel of the conversation as its own mic.
struct Participants {
  std::vector<speech::AudioClip> mics;
  std::vector<std::unique_ptr<OwnMic>> own;
  Participants() {
    for (int k = 0; k < 2; ++k) mics.push_back(speech::channel_of(bundled().clip, k));
    for (int k = 0; k < 2; ++k)
      own.push_back(std::make_unique<OwnMic>(
          [this, k](int64_t frame, std::span<float> hop) {
            const std::vector<float>& s = mics[size_t(k)].samples;
            for (size_t i = 0; i < hop.size(); ++i) {
              const size_t at = size_t(frame) * hop.size() + i;
              hop[i] = at < s.size() ? s[at] : 0.0f;
            }
            return true;
          },
          bundled().clip.sample_rate_hz));
  }
  // Seat k's tracking at show time t_s, as its packet.
  std::vector<uint8_t> packet(int k, double t_s, const net::SessionKey& key) {
    net::Tracking t;
    t.time_ticks = uint32_t(std::llround(t_s * 1e4));
    own[size_t(k)]->collect(t_s, t);
    std::vector<uint8_t> out(net::kMaxPacketBytes);
    out.resize(net::encode(t, &key, out));
    return out;
  }
};

void offer_packet(ConversationFeed& feed, int seat, std::span<const uint8_t> packet, const net::SessionKey& key, double at_s) {
  net::Message m;
  ASSERT_EQ(net::decode(packet, &key, m), net::DecodeError::none);
  const net::Tracking& t = std::get<net::Tracking>(m);
  feed.offer(seat, t.first_mic_frame, std::span(t.mic).first(t.mic_frames), at_s);
}

// The studio's side with both mics remote (it hears nothing itself), and the participants'.
struct Remote {
  explicit Remote(double wait_cap_s) : feed(silent_clip(), bundled().setup) {
    feed.set_wait_cap_s(wait_cap_s);
    for (int k = 0; k < 2; ++k) feed.set_remote_seat(k);
    got.watch(feed);
    key.bytes.fill(3);
  }
  static speech::AudioClip silent_clip() {
    speech::AudioClip silent = bundled().clip;
    std::fill(silent.samples.begin(), silent.samples.end(), 0.0f);
    return silent;
  }
  ConversationFeed feed;
  Flags got;
  Participants participants;
  net::SessionKey key;
};

TEST(RemoteMics, OnTheVirtualClockTheShowDecidesAsWithTheMicsAtTheStudio) {
  const Flags want = at_the_studio();
  Remote remote(0.0);
  auto& [feed, got, participants, key] = remote;
  for (int tick = 0; tick <= int(kShowS * kRateHz); ++tick) {
    const double t_s = tick / kRateHz;
    for (int k = 0; k < 2; ++k) offer_packet(feed, k, participants.packet(k, t_s, key), key, t_s);
    feed.advance_to(t_s);
  }
  ASSERT_EQ(got.speaking[0].size(), want.speaking[0].size());
  long speaking = 0;
  for (size_t k = 0; k < 2; ++k) {
    const double same = agreement(got, want, k);
    std::printf("seat %zu: speaking as at the studio on %.2f%% of %zu frames; %llu frames, %llu filled in\n", k, 100.0 * same,
                got.speaking[k].size(), (unsigned long long)feed.remote_counts(int(k)).received,
                (unsigned long long)feed.remote_counts(int(k)).concealed);
    EXPECT_GE(same, 0.995) << "seat " << k;  // the wire's half decibels change a frame now and then
    EXPECT_EQ(feed.remote_counts(int(k)).concealed, 0u);
    EXPECT_EQ(feed.remote_counts(int(k)).late, 0u);
    speaking += std::count(got.speaking[k].begin(), got.speaking[k].end(), true);
  }
  EXPECT_GT(speaking, 1000);  // the mics were heard
}

TEST(RemoteMics, ThroughLossAndJitterTheSpeechStillFollowsAndTheWaitStaysShort) {
  const Flags want = at_the_studio();
  Remote remote(0.25);
  auto& [feed, got, participants, key] = remote;
  net::Impairment network({.loss = 0.1, .duplicate = 0.0, .delay_ms = 0.0, .jitter_ms = 50.0, .seed = 5});
  double largest_wait_s = 0.0, largest_lag_s = 0.0;
  std::vector<uint8_t> packet;
  uint32_t peer = 0;
  // Participants send at 90 Hz; the studio ticks at 90 Hz too, half a tick apart.
  for (int tick = 0; tick <= int(kShowS * kRateHz); ++tick) {
    const double t_s = tick / kRateHz;
    for (uint32_t k = 0; k < 2; ++k) network.arrive(k, participants.packet(int(k), t_s, key), int64_t(t_s * 1e6));
    const double studio_s = t_s + 0.5 / kRateHz;
    while (network.take_due(int64_t(studio_s * 1e6), peer, packet)) offer_packet(feed, int(peer), packet, key, studio_s);
    feed.advance_to(studio_s);
    largest_wait_s = std::max(largest_wait_s, feed.wait_s());
    if (tick > 90) largest_lag_s = std::max(largest_lag_s, studio_s - feed.driver().now_s());
  }
  for (size_t k = 0; k < 2; ++k) {
    const ConversationFeed::RemoteCounts& c = feed.remote_counts(int(k));
    const double same = agreement(got, want, k);
    const double filled = double(c.concealed) / double(got.speaking[k].size());
    std::printf("seat %zu: speaking as at the studio on %.2f%% of frames; %.1f%% filled in, %llu late\n", k, 100.0 * same,
                100.0 * filled, (unsigned long long)c.late);
    EXPECT_GE(same, 0.99) << "seat " << k;  // a lost frame is the one before again: the hangover hides it
    EXPECT_GT(filled, 0.05);  // the loss was there
    EXPECT_LT(filled, 0.15);
  }
  std::printf("the speech pipeline waited at most %.0f ms for the mics; decisions at most %.0f ms behind the show\n",
              largest_wait_s * 1e3, largest_lag_s * 1e3);
  EXPECT_LE(largest_wait_s, 0.07);  // 50 ms of jitter and half a tick, not the cap
  EXPECT_LE(largest_lag_s, 0.09);
}

}  // namespace
}  // namespace mesen::app
