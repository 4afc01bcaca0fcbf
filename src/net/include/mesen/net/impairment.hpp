// A bad network on purpose (issue 13's fault tests, and `--net-impair` on the studio, the
// participant and the demo): packets that arrive are dropped, held back (a fixed delay plus a
// random jitter, which also reorders them), or delivered twice, each by its own seeded chance.
// Pure: times are given, the randomness is seeded, nothing is sent or read here. The transport
// puts what it receives on the unreliable channel through it; the reliable channel's messages are
// what ENet resends until they arrive, so they pass untouched.
#pragma once

#include <cstdint>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesen/random/rng.hpp"

namespace mesen::net {

struct ImpairmentSpec {
  double loss = 0.0;        // chance a packet is dropped, 0…1
  double duplicate = 0.0;   // chance a packet kept comes twice, 0…1
  double delay_ms = 0.0;    // added to every packet kept
  double jitter_ms = 0.0;   // plus a uniform 0…jitter_ms of its own (so packets overtake)
  std::uint64_t seed = 1;
  bool any() const { return loss > 0.0 || duplicate > 0.0 || delay_ms > 0.0 || jitter_ms > 0.0; }
};

// "loss=0.1,jitter_ms=50" (keys loss, duplicate, delay_ms, jitter_ms, seed; any order, each at
// most once): the spec, or none with error saying which part is wrong and why.
std::optional<ImpairmentSpec> parse_impairment(std::string_view text, std::string& error);
std::string describe(const ImpairmentSpec& spec);  // "10% loss, 0–50 ms jitter"

class Impairment {
 public:
  explicit Impairment(ImpairmentSpec spec);

  // A packet from peer that arrived at now_us: dropped, or held until its time (twice, maybe).
  void arrive(uint32_t peer, std::span<const uint8_t> packet, int64_t now_us);
  // The packet due first, if it is due by now_us (false: none is).
  bool take_due(int64_t now_us, uint32_t& peer, std::vector<uint8_t>& packet);
  // When the next held packet is due, if any is held.
  std::optional<int64_t> next_due_us() const;

  uint64_t dropped() const { return dropped_; }
  uint64_t duplicated() const { return duplicated_; }
  uint64_t delivered() const { return delivered_; }

 private:
  struct Held {
    int64_t due_us;
    uint64_t order;  // arrival order, for equal due times
    uint32_t peer;
    std::vector<uint8_t> packet;
    bool operator>(const Held& o) const { return due_us != o.due_us ? due_us > o.due_us : order > o.order; }
  };
  void hold(uint32_t peer, std::span<const uint8_t> packet, int64_t now_us);

  ImpairmentSpec spec_;
  random::Rng rng_;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held_;
  uint64_t arrivals_ = 0, dropped_ = 0, duplicated_ = 0, delivered_ = 0;
};

}  // namespace mesen::net
