// Joining a show without sending its secret (libsodium): the participant proves it knows the
// shared secret by an HMAC-SHA-256 over both sides' fresh nonces and the names it asks with;
// both sides then derive the session key every later packet's MAC is under. A passphrase is turned
// into the secret by BLAKE2b (fast: the passphrase must be long and random, as the docs say; the
// studio rate-limits join attempts).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "mesen/net/codec.hpp"
#include "mesen/net/messages.hpp"

namespace mesen::net {

struct SharedSecret {
  std::array<uint8_t, 32> bytes{};
  static SharedSecret from_passphrase(std::string_view passphrase);
};

// A nonce from the system's random source (randombytes).
Nonce fresh_nonce();

std::array<uint8_t, 32> join_proof(const SharedSecret& secret, const Nonce& client_nonce, const Nonce& server_nonce,
                                   std::string_view show, std::string_view performer);
// In constant time.
bool proof_matches(const std::array<uint8_t, 32>& proof, const SharedSecret& secret, const Nonce& client_nonce,
                   const Nonce& server_nonce, std::string_view show, std::string_view performer);
SessionKey session_key(const SharedSecret& secret, const Nonce& client_nonce, const Nonce& server_nonce);

}  // namespace mesen::net
