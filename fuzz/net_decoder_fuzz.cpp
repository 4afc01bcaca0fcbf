// libFuzzer target for the session protocol's decoder (src/net/codec): any bytes either decode
// into a message or give a DecodeError; a message decoded is encoded again, and that packet must
// decode and encode to the same bytes (the codec has one form for each message). The first byte
// chooses the key: with its low bit set, the rest is sealed under a fixed key first, so that the
// fuzzer reaches the payloads behind the MAC too. Build and run: README.md "Fuzzing".
#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "mesen/net/codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mesen::net;
  if (size == 0) return 0;
  SessionKey key;
  for (size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = std::uint8_t(i * 7 + 1);
  const bool sealed = (data[0] & 1) != 0;
  std::vector<std::uint8_t> packet(data + 1, data + size);
  if (sealed) seal(packet, key);  // false for what is no MACed packet: then it stays as it came
  Message message;
  if (decode(packet, &key, message) != DecodeError::none) return 0;
  std::array<std::uint8_t, kMaxPacketBytes> once{}, twice{};
  const size_t once_size = encode(message, &key, once);
  if (once_size == 0) std::abort();  // a message the decoder accepted must be encodable
  Message again;
  if (decode(std::span<const std::uint8_t>(once.data(), once_size), &key, again) != DecodeError::none) std::abort();
  const size_t twice_size = encode(again, &key, twice);
  if (twice_size != once_size || once != twice) std::abort();  // one form per message
  return 0;
}
