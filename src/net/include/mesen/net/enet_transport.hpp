// The session's bytes over UDP with ENet (Debian's libenet): one host per process, the studio's
// listening for participants, a participant's connected to the studio; two channels (reliable for
// the handshake and state changes, unreliable sequenced for poses). Polling never blocks past its
// timeout, so the show's loops stay in charge of their time.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mesen/net/impairment.hpp"
#include "mesen/net/session.hpp"

struct _ENetHost;
struct _ENetPeer;

namespace mesen::net {

// "127.0.0.1", "localhost", "::1" and the like: a studio without a secret listens only there.
bool is_loopback(const std::string& host);

class Transport {
 public:
  struct Event {
    enum class Kind { none, connected, received, disconnected } kind = Kind::none;
    uint32_t peer = 0;
    std::vector<uint8_t> packet;  // for received (the buffer is reused from event to event)
  };

  // Throws std::runtime_error naming the address when it cannot be bound (in use, not ours).
  static std::unique_ptr<Transport> listen(const std::string& host, uint16_t port, size_t max_peers);
  // Starts connecting; Event::Kind::connected says when it has (peer 0 is the studio).
  static std::unique_ptr<Transport> connect(const std::string& host, uint16_t port);
  ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  uint16_t port() const;  // the port bound (listen with 0 picks a free one)
  // The next event, waiting at most timeout_ms for one: false when none came.
  bool poll(Event& event, uint32_t timeout_ms);
  void send(const Outgoing& o);  // to o.peer (a participant's: the studio, whatever o.peer says)
  void flush();
  void disconnect(uint32_t peer);
  // The peer's smoothed round trip [ms] and ENet's count of its lost reliable packets.
  uint32_t round_trip_ms(uint32_t peer) const;
  uint64_t packets_sent() const { return sent_; }
  // From now on what arrives on the unreliable channel goes through impairment (a bad network on
  // purpose, for fault tests), timed by now_us (microseconds, any steady origin).
  void impair(const ImpairmentSpec& spec, std::function<int64_t()> now_us);
  const Impairment* impairment() const { return impairment_.get(); }

 private:
  Transport() = default;
  _ENetPeer* find(uint32_t peer) const;
  bool poll_host(Event& event, uint32_t timeout_ms, uint8_t& channel);

  _ENetHost* host_ = nullptr;
  std::map<uint32_t, _ENetPeer*> peers_;
  uint32_t next_peer_ = 1;
  _ENetPeer* studio_ = nullptr;  // a participant's one peer
  uint64_t sent_ = 0;
  std::unique_ptr<Impairment> impairment_;
  std::function<int64_t()> now_us_;
};

}  // namespace mesen::net
