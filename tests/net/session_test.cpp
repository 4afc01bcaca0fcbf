// The session protocol's two ends, wired to each other with no network: joining with the right
// secret, refusals (wrong secret, unknown show, show full, seat taken, too many attempts), a
// performer's seat kept for their return, tracking up, seats' states down, the clock sync over
// ping and pong, and nothing accepted from a peer that has not joined.
#include <gtest/gtest.h>

#include <map>

#include <glm/gtc/quaternion.hpp>

#include "mesen/net/session.hpp"

namespace mesen::net {
namespace {

const SharedSecret kSecret = SharedSecret::from_passphrase("a long shared studio secret, not this one in a real show");

// Delivers every packet both ways until nothing is left (each participant is one peer id).
struct Wire {
  StudioSession studio;
  std::map<uint32_t, ParticipantSession> participants;
  double now_s = 1.0;

  explicit Wire(StudioConfig config = make_config()) : studio(std::move(config)) {}
  static StudioConfig make_config() {
    StudioConfig c;
    c.show = "friday";
    c.secret = kSecret;
    return c;
  }
  ParticipantSession& join(uint32_t peer, const std::string& performer, uint8_t seat = kAnySeat,
                           const SharedSecret& secret = kSecret, const std::string& show = "friday") {
    participants.erase(peer);
    ParticipantSession& p = participants.emplace(peer, ParticipantSession(show, performer, seat, secret)).first->second;
    std::vector<Outgoing> up;
    p.start(up);
    deliver(peer, up);
    return p;
  }
  void deliver(uint32_t peer, std::vector<Outgoing> up) {
    while (!up.empty()) {
      std::vector<Outgoing> down;
      for (const Outgoing& o : up) studio.receive(peer, std::span(o.bytes).first(o.size), now_s, down);
      up.clear();
      for (const Outgoing& o : down) {
        auto it = participants.find(o.peer);
        if (it != participants.end()) it->second.receive(std::span(o.bytes).first(o.size), int64_t(now_s * 1e6), up);
      }
    }
  }
};

TEST(NetSession, TwoPerformersJoinTheirSeatsAndAThirdFindsTheShowFull) {
  Wire wire;
  ParticipantSession& alice = wire.join(1, "alice");
  ParticipantSession& bob = wire.join(2, "bob");
  ASSERT_EQ(alice.state(), ParticipantSession::State::joined);
  ASSERT_EQ(bob.state(), ParticipantSession::State::joined);
  EXPECT_EQ(alice.seat(), 0);
  EXPECT_EQ(bob.seat(), 1);
  EXPECT_EQ(alice.seat_count(), 2);
  EXPECT_EQ(wire.studio.seat_of(2), 1);
  EXPECT_EQ(wire.studio.performer_in_seat(1), "bob");
  ParticipantSession& carol = wire.join(3, "carol");
  EXPECT_EQ(carol.state(), ParticipantSession::State::refused);
  EXPECT_EQ(carol.refused_because(), RefusedReason::show_full);
}

// Each joining participant gets the show's config after its Welcome (every head following its
// headset until the show says otherwise), and every joined one gets a change.
TEST(NetSession, TheShowConfigComesWithTheWelcomeAndWithEveryChange) {
  Wire wire;
  ParticipantSession& alice = wire.join(1, "alice");
  ASSERT_TRUE(alice.show_config().has_value());
  EXPECT_EQ(alice.show_config()->seat_count, 2);
  EXPECT_EQ(alice.show_config()->head_mode[0], 1);  // hmd
  EXPECT_EQ(alice.show_configs_received(), 1u);
  ShowConfig config = wire.studio.show_config();
  config.head_mode[1] = 2;  // blend
  config.blend_weight[1] = 0.3;
  config.seat_count = 5;  // the show's own count wins
  std::vector<Outgoing> down;
  wire.studio.set_show_config(config, down);
  ASSERT_EQ(down.size(), 1u);  // alice only: bob has not joined
  std::vector<Outgoing> up;
  alice.receive(std::span(down[0].bytes).first(down[0].size), 0, up);
  EXPECT_EQ(alice.show_configs_received(), 2u);
  EXPECT_EQ(alice.show_config()->head_mode[1], 2);
  EXPECT_DOUBLE_EQ(alice.show_config()->blend_weight[1], 0.3);
  EXPECT_EQ(alice.show_config()->seat_count, 2);
  ParticipantSession& bob = wire.join(2, "bob");
  ASSERT_TRUE(bob.show_config().has_value());
  EXPECT_EQ(bob.show_config()->head_mode[1], 2);
}

TEST(NetSession, AWrongSecretOrAnotherShowNeverJoins) {
  Wire wire;
  ParticipantSession& mallory = wire.join(1, "mallory", kAnySeat, SharedSecret::from_passphrase("guess"));
  EXPECT_EQ(mallory.state(), ParticipantSession::State::refused);
  EXPECT_EQ(mallory.refused_because(), RefusedReason::wrong_secret);
  EXPECT_FALSE(wire.studio.seat_of(1).has_value());
  ParticipantSession& lost = wire.join(2, "lost", kAnySeat, kSecret, "monday");
  EXPECT_EQ(lost.refused_because(), RefusedReason::unknown_show);
  // The seat mallory asked nothing for is still free for a performer with the secret.
  EXPECT_EQ(wire.join(3, "alice").state(), ParticipantSession::State::joined);
  EXPECT_EQ(wire.studio.refused_joins(), 2u);
}

TEST(NetSession, APerformerWhoComesBackGetsTheirSeatBack) {
  Wire wire;
  wire.join(1, "alice");
  wire.join(2, "bob");
  wire.studio.disconnected(1);
  EXPECT_FALSE(wire.studio.peer_in_seat(0).has_value());
  // Someone else cannot take the seat kept for alice.
  EXPECT_EQ(wire.join(3, "carol").refused_because(), RefusedReason::show_full);
  ParticipantSession& back = wire.join(4, "alice", 1);  // asks for seat b: gets her own seat a
  ASSERT_EQ(back.state(), ParticipantSession::State::joined);
  EXPECT_EQ(back.seat(), 0);
  EXPECT_TRUE(wire.studio.take_replaced().empty());
  // Alice again before her connection 4 has timed out (her PC crashed and she started again):
  // the new connection takes the seat, and the old one is to be dropped.
  ParticipantSession& again = wire.join(5, "alice");
  ASSERT_EQ(again.state(), ParticipantSession::State::joined);
  EXPECT_EQ(again.seat(), 0);
  EXPECT_EQ(wire.studio.peer_in_seat(0), 5u);
  EXPECT_EQ(wire.studio.take_replaced(), std::vector<uint32_t>{4});
  EXPECT_FALSE(wire.studio.seat_of(4).has_value());
  wire.studio.disconnected(4);  // its late disconnect leaves the seat with the new connection
  EXPECT_EQ(wire.studio.peer_in_seat(0), 5u);
}

TEST(NetSession, JoinAttemptsAreRateLimited) {
  StudioConfig config = Wire::make_config();
  config.attempts_per_window = 3;
  config.attempt_window_s = 10.0;
  Wire wire(config);
  for (uint32_t peer = 1; peer <= 3; ++peer) wire.join(peer, "guess" + std::to_string(peer), kAnySeat, SharedSecret::from_passphrase("x"));
  EXPECT_EQ(wire.join(4, "alice").refused_because(), RefusedReason::too_many_attempts);
  wire.now_s += 11.0;  // the window has passed
  EXPECT_EQ(wire.join(5, "alice").state(), ParticipantSession::State::joined);
}

TEST(NetSession, TrackingGoesUpSeatStatesComeDownAndTheClocksAgree) {
  Wire wire;
  ParticipantSession& alice = wire.join(1, "alice");
  Tracking t;
  t.time_ticks = 42;
  t.head = gaze::Pose{{0.0, 1.2, 0.0}, glm::angleAxis(0.2, glm::dvec3(0, 1, 0))};
  std::vector<Outgoing> up;
  ASSERT_TRUE(alice.send(t, Channel::unreliable, up));
  wire.deliver(1, up);
  ASSERT_TRUE(wire.studio.tracking(0).has_value());
  EXPECT_EQ(wire.studio.tracking(0)->time_ticks, 42u);
  SeatState bob;
  bob.seat = 1;
  bob.head_yaw_deg = 15.0;
  std::vector<Outgoing> down;
  ASSERT_TRUE(wire.studio.send(1, bob, Channel::unreliable, down));
  for (const Outgoing& o : down) alice.receive(std::span(o.bytes).first(o.size), 0, up);
  ASSERT_TRUE(alice.seat_state(1).has_value());
  EXPECT_NEAR(alice.seat_state(1)->head_yaw_deg, 15.0, 0.01);
  // Pings and pongs with no delay: the participant's clock is the studio's (offset 0).
  for (int i = 0; i < 6; ++i) {
    up.clear();
    ASSERT_TRUE(alice.ping(int64_t(wire.now_s * 1e6), up));
    wire.deliver(1, up);
  }
  ASSERT_TRUE(alice.clock().ready());
  EXPECT_NEAR(alice.clock().offset_us(), 0.0, 1.0);
}

TEST(NetSession, NothingIsTakenFromAPeerThatHasNotJoinedOrUnderAnotherKey) {
  Wire wire;
  ParticipantSession& alice = wire.join(1, "alice");
  // A stranger's tracking, MACed under a key it made up.
  SessionKey made_up;
  made_up.bytes.fill(9);
  Outgoing forged;
  Tracking t;
  t.time_ticks = 7;
  forged.size = encode(t, &made_up, forged.bytes);
  std::vector<Outgoing> out;
  wire.studio.receive(9, std::span(forged.bytes).first(forged.size), wire.now_s, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(wire.studio.rejects().of(DecodeError::bad_mac), 1u);
  // The same forgery on alice's connection: its MAC is not under her key.
  wire.studio.receive(1, std::span(forged.bytes).first(forged.size), wire.now_s, out);
  EXPECT_EQ(wire.studio.rejects().of(DecodeError::bad_mac), 2u);
  EXPECT_FALSE(wire.studio.tracking(0).has_value());
  EXPECT_EQ(alice.state(), ParticipantSession::State::joined);
}

}  // namespace
}  // namespace mesen::net
