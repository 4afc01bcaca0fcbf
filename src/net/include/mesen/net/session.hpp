// Both ends of the session protocol as state machines with no I/O: packets in, packets out, time
// given in. The studio (StudioSession) challenges each joining participant, checks its proof,
// gives it a seat (the same one again for a performer who comes back) and from then on takes its
// Tracking and answers its clock pings, every packet under that participant's session key. The
// participant (ParticipantSession) asks, answers the challenge, and then sends its tracking and
// takes the other seats' states. A transport (enet_transport.hpp) carries the bytes.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mesen/net/auth.hpp"
#include "mesen/net/clock_sync.hpp"
#include "mesen/net/codec.hpp"

namespace mesen::net {

// ENet's two channels: the handshake, seat assignment and state changes must arrive; poses are
// sent again next frame anyway.
enum class Channel : uint8_t { reliable = 0, unreliable = 1 };
inline constexpr size_t kChannelCount = 2;

struct Outgoing {
  uint32_t peer = 0;  // the transport's id of the other end (the participant's: always the studio)
  Channel channel = Channel::reliable;
  std::array<uint8_t, kMaxPacketBytes> bytes{};
  size_t size = 0;
};

struct StudioConfig {
  std::string show = "mesen";
  SharedSecret secret;
  int seats = 2;
  // Join attempts (Hellos) allowed in any window of this many seconds, from everyone together:
  // a guessing peer gets too_many_attempts; the performers' own rejoins fit easily.
  double attempt_window_s = 10.0;
  int attempts_per_window = 10;
};

class StudioSession {
 public:
  explicit StudioSession(StudioConfig config);

  void receive(uint32_t peer, std::span<const uint8_t> packet, double now_s, std::vector<Outgoing>& out);
  // The transport lost the peer: its seat waits for its performer to come back.
  void disconnected(uint32_t peer);
  // A message to a joined peer under its key (false: not joined, or not encodable).
  bool send(uint32_t peer, const Message& m, Channel channel, std::vector<Outgoing>& out) const;

  std::optional<int> seat_of(uint32_t peer) const;
  std::optional<uint32_t> peer_in_seat(int seat) const;
  // The newest tracking a seat's participant sent, and when it arrived.
  const std::optional<Tracking>& tracking(int seat) const { return seats_[size_t(seat)].tracking; }
  const std::string& performer_in_seat(int seat) const { return seats_[size_t(seat)].performer; }
  const RejectCounts& rejects() const { return rejects_; }
  uint64_t refused_joins() const { return refused_; }
  // How the seats' heads are posed: sent to each participant as it joins, and to every joined
  // one when it changes (seat_count is the show's, whatever is given).
  void set_show_config(const ShowConfig& config, std::vector<Outgoing>& out);
  const ShowConfig& show_config() const { return show_config_; }
  // Which set and avatar files the studio draws: sent to each participant as it joins.
  void set_models(std::vector<ModelInfo> models) { models_ = std::move(models); }
  // Peers whose seat a new connection of the same performer took over since the last call: the
  // transport should drop them.
  std::vector<uint32_t> take_replaced() { return std::exchange(replaced_, {}); }

 private:
  struct Peer {
    enum class State { asked, challenged, joined } state = State::asked;
    Hello hello;
    Nonce server_nonce{};
    SessionKey key;
    int seat = -1;
  };
  struct Seat {
    std::string performer;  // who holds it, connected or not (empty: free)
    std::optional<uint32_t> peer;
    std::optional<Tracking> tracking;
  };
  void refuse(uint32_t peer, RefusedReason reason, std::vector<Outgoing>& out);
  void on_hello(uint32_t peer, const Hello& hello, double now_s, std::vector<Outgoing>& out);
  void on_proof(uint32_t peer, const Proof& proof, std::vector<Outgoing>& out);
  int seat_for(const Hello& hello, RefusedReason& why) const;

  StudioConfig config_;
  std::map<uint32_t, Peer> peers_;
  std::vector<Seat> seats_;
  std::vector<double> attempts_s_;  // Hello times in the current window
  RejectCounts rejects_;
  uint64_t refused_ = 0;
  std::vector<uint32_t> replaced_;
  ShowConfig show_config_;
  std::vector<ModelInfo> models_;
};

class ParticipantSession {
 public:
  enum class State { starting, asked, answered, joined, refused };
  ParticipantSession(std::string show, std::string performer, uint8_t seat_wanted, SharedSecret secret);

  // The Hello (again, after a lost connection: the seat is asked for anew).
  void start(std::vector<Outgoing>& out);
  void receive(std::span<const uint8_t> packet, int64_t now_local_us, std::vector<Outgoing>& out);
  bool send(const Message& m, Channel channel, std::vector<Outgoing>& out) const;
  // A clock ping stamped now (the pong's four times feed clock()).
  bool ping(int64_t now_local_us, std::vector<Outgoing>& out);

  State state() const { return state_; }
  int seat() const { return seat_; }
  int seat_count() const { return seat_count_; }
  std::optional<RefusedReason> refused_because() const { return refused_because_; }
  const ClockSync& clock() const { return clock_; }
  // The newest state of each other seat, by seat (none until one arrives).
  const std::optional<SeatState>& seat_state(int seat) const { return states_[size_t(seat)]; }
  // The studio's newest ShowConfig (none until one arrives), and how many have come.
  const std::optional<ShowConfig>& show_config() const { return show_config_; }
  uint64_t show_configs_received() const { return show_configs_; }
  // Which file the studio draws for a seat, and for the set (none until its ModelInfo arrives).
  const std::optional<ModelInfo>& model_of_seat(int seat) const { return seat_models_[size_t(seat)]; }
  const std::optional<ModelInfo>& model_of_set() const { return set_model_; }
  uint64_t models_received() const { return models_received_; }
  const RejectCounts& rejects() const { return rejects_; }

 private:
  Hello hello_;
  SharedSecret secret_;
  SessionKey key_;
  State state_ = State::starting;
  int seat_ = -1, seat_count_ = 0;
  std::optional<RefusedReason> refused_because_;
  ClockSync clock_;
  uint32_t next_ping_ = 1;
  std::array<std::optional<SeatState>, kMaxSeats> states_{};
  std::optional<ShowConfig> show_config_;
  uint64_t show_configs_ = 0;
  std::array<std::optional<ModelInfo>, kMaxSeats> seat_models_{};
  std::optional<ModelInfo> set_model_;
  uint64_t models_received_ = 0;
  RejectCounts rejects_;
};

}  // namespace mesen::net
