// The protocol over real UDP on loopback (ENet): a participant connects to a studio listening on
// a port the system picks, joins with the secret, and its tracking at 90 Hz arrives; the studio's
// seat states come back; a participant with a wrong secret is refused. The two are pumped in one
// thread, each poll waiting at most a millisecond, until done or a 5 s deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>

#include "mesen/net/enet_transport.hpp"

namespace mesen::net {
namespace {

using Clock = std::chrono::steady_clock;
const SharedSecret kSecret = SharedSecret::from_passphrase("loopback test secret, long enough to be a secret");

struct Studio {
  std::unique_ptr<Transport> transport = Transport::listen("127.0.0.1", 0, 4);
  StudioSession session{[] {
    StudioConfig c;
    c.show = "loop";
    c.secret = kSecret;
    return c;
  }()};
  void pump(double now_s) {
    Transport::Event e;
    std::vector<Outgoing> out;
    while (transport->poll(e, 0)) {
      if (e.kind == Transport::Event::Kind::received) session.receive(e.peer, e.packet, now_s, out);
      if (e.kind == Transport::Event::Kind::disconnected) session.disconnected(e.peer);
    }
    for (const Outgoing& o : out) transport->send(o);
    transport->flush();
  }
};

struct Performer {
  std::unique_ptr<Transport> transport;
  ParticipantSession session;
  bool started = false;
  Performer(uint16_t port, const std::string& name, const SharedSecret& secret)
      : transport(Transport::connect("127.0.0.1", port)), session("loop", name, kAnySeat, secret) {}
  void pump() {
    Transport::Event e;
    std::vector<Outgoing> out;
    while (transport->poll(e, 1)) {
      if (e.kind == Transport::Event::Kind::connected && !started) {
        session.start(out);
        started = true;
      }
      if (e.kind == Transport::Event::Kind::received) session.receive(e.packet, 0, out);
    }
    for (const Outgoing& o : out) transport->send(o);
    transport->flush();
  }
};

// Pumps both until done() or the deadline; false at the deadline.
bool run_until(Studio& studio, std::vector<Performer*> performers, const std::function<bool()>& done) {
  const Clock::time_point start = Clock::now(), deadline = start + std::chrono::seconds(5);
  while (Clock::now() < deadline) {
    studio.pump(std::chrono::duration<double>(Clock::now() - start).count());
    for (Performer* p : performers) p->pump();
    if (done()) return true;
  }
  return false;
}

TEST(NetLoopback, AParticipantJoinsAndItsTrackingArrives) {
  Studio studio;
  ASSERT_NE(studio.transport->port(), 0);
  Performer alice(studio.transport->port(), "alice", kSecret);
  ASSERT_TRUE(run_until(studio, {&alice}, [&] { return alice.session.state() == ParticipantSession::State::joined; }));
  EXPECT_EQ(alice.session.seat(), 0);
  // 90 tracking messages, one a pump, on the unreliable channel: loopback loses none.
  uint32_t sent = 0;
  ASSERT_TRUE(run_until(studio, {&alice}, [&] {
    if (sent < 90) {
      Tracking t;
      t.time_ticks = ++sent;
      std::vector<Outgoing> out;
      EXPECT_TRUE(alice.session.send(t, Channel::unreliable, out));
      for (const Outgoing& o : out) alice.transport->send(o);
      alice.transport->flush();
    }
    return studio.session.tracking(0) && studio.session.tracking(0)->time_ticks == 90;
  }));
  // A seat state down.
  SeatState other;
  other.seat = 1;
  other.eyelids = 1.0;
  std::vector<Outgoing> out;
  ASSERT_TRUE(studio.session.send(*studio.session.peer_in_seat(0), other, Channel::unreliable, out));
  for (const Outgoing& o : out) studio.transport->send(o);
  ASSERT_TRUE(run_until(studio, {&alice}, [&] { return alice.session.seat_state(1).has_value(); }));
  EXPECT_DOUBLE_EQ(alice.session.seat_state(1)->eyelids, 1.0);
  EXPECT_EQ(studio.session.rejects().total(), 0u);
}

TEST(NetLoopback, AWrongSecretIsRefusedOverTheWireToo) {
  Studio studio;
  Performer mallory(studio.transport->port(), "mallory", SharedSecret::from_passphrase("wrong"));
  ASSERT_TRUE(run_until(studio, {&mallory}, [&] { return mallory.session.state() == ParticipantSession::State::refused; }));
  EXPECT_EQ(mallory.session.refused_because(), RefusedReason::wrong_secret);
  EXPECT_FALSE(studio.session.peer_in_seat(0).has_value());
}

TEST(NetLoopback, AnAddressInUseIsRefusedByName) {
  Studio studio;
  try {
    Transport::listen("127.0.0.1", studio.transport->port(), 4);
    ADD_FAILURE() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(studio.transport->port())), std::string::npos) << e.what();
  }
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_FALSE(is_loopback("192.168.1.20"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
}

}  // namespace
}  // namespace mesen::net
