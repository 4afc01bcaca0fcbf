// Messages to packets and back, with no I/O: a 3-byte header (protocol version, message type,
// payload length), the payload in the type's fixed layout (Hello's two names are the one
// variable part, each bounded), and after the handshake an 8-byte MAC (keyed BLAKE2b, truncated)
// over header and payload. Decoding trusts nothing: a packet of the wrong size, an unknown version
// or type, a bad MAC, a value out of its range or not finite is rejected with its reason, and the
// caller counts it (RejectCounts).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "mesen/net/messages.hpp"

namespace mesen::net {

inline constexpr size_t kHeaderBytes = 3;
inline constexpr size_t kMacBytes = 8;
inline constexpr size_t kMaxPacketBytes = 128;  // the largest message (Hello) fits with room

struct SessionKey {
  std::array<uint8_t, 32> bytes{};
};

// The packet for m into out: its size, or 0 when it cannot be written (out too small, a name too
// long or not printable, a MACed type without a key). Allocates nothing.
size_t encode(const Message& m, const SessionKey* key, std::span<uint8_t> out);

enum class DecodeError : uint8_t {
  none, too_short, too_long, bad_version, unknown_type, bad_size, bad_mac, out_of_range,
};
inline constexpr size_t kDecodeErrorCount = 8;
const char* decode_error_name(DecodeError e);

// The message in packet into out. A MACed type needs the key (without one it is bad_mac).
DecodeError decode(std::span<const uint8_t> packet, const SessionKey* key, Message& out);

// Writes a MACed packet's MAC anew over its header and payload (for tests and tools that make
// packets by hand; the codec's own are sealed by encode). False when the packet is no such packet.
bool seal(std::span<uint8_t> packet, const SessionKey& key);

// ModelInfo's hash of a file's bytes: BLAKE2b-128, unkeyed.
std::array<uint8_t, kModelHashBytes> content_hash(std::span<const uint8_t> bytes);

// Rejected packets by reason, for the console and the end-of-show summary.
class RejectCounts {
 public:
  void count(DecodeError e) {
    if (e != DecodeError::none) ++by_reason_[size_t(e)];
  }
  uint64_t of(DecodeError e) const { return by_reason_[size_t(e)]; }
  uint64_t total() const;

 private:
  std::array<uint64_t, kDecodeErrorCount> by_reason_{};
};

}  // namespace mesen::net
