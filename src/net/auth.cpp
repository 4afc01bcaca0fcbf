#include "mesen/net/auth.hpp"

#include <sodium.h>

#include <stdexcept>
#include <vector>

namespace mesen::net {
namespace {

void start_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not start (sodium_init)");
}

// What the proof covers, each part length-prefixed so no two inputs read alike.
std::vector<uint8_t> proof_input(const Nonce& client, const Nonce& server, std::string_view show, std::string_view performer) {
  std::vector<uint8_t> in;
  const std::string_view label = "mesen join v1";
  for (const std::string_view part : {label, show, performer}) {
    in.push_back(uint8_t(part.size()));
    in.insert(in.end(), part.begin(), part.end());
  }
  in.insert(in.end(), client.begin(), client.end());
  in.insert(in.end(), server.begin(), server.end());
  return in;
}

}  // namespace

SharedSecret SharedSecret::from_passphrase(std::string_view passphrase) {
  start_sodium();
  SharedSecret s;
  static constexpr uint8_t kContext[] = "mesen show secret v1";
  crypto_generichash(s.bytes.data(), s.bytes.size(), reinterpret_cast<const uint8_t*>(passphrase.data()), passphrase.size(),
                     kContext, sizeof kContext - 1);
  return s;
}

Nonce fresh_nonce() {
  start_sodium();
  Nonce n;
  randombytes_buf(n.data(), n.size());
  return n;
}

std::array<uint8_t, 32> join_proof(const SharedSecret& secret, const Nonce& client_nonce, const Nonce& server_nonce,
                                   std::string_view show, std::string_view performer) {
  start_sodium();
  const std::vector<uint8_t> in = proof_input(client_nonce, server_nonce, show, performer);
  std::array<uint8_t, crypto_auth_hmacsha256_BYTES> mac{};
  crypto_auth_hmacsha256(mac.data(), in.data(), in.size(), secret.bytes.data());
  return mac;
}

bool proof_matches(const std::array<uint8_t, 32>& proof, const SharedSecret& secret, const Nonce& client_nonce,
                   const Nonce& server_nonce, std::string_view show, std::string_view performer) {
  start_sodium();
  const std::vector<uint8_t> in = proof_input(client_nonce, server_nonce, show, performer);
  return crypto_auth_hmacsha256_verify(proof.data(), in.data(), in.size(), secret.bytes.data()) == 0;
}

SessionKey session_key(const SharedSecret& secret, const Nonce& client_nonce, const Nonce& server_nonce) {
  start_sodium();
  std::array<uint8_t, 5 + 2 * kNonceBytes> in{'s', 'e', 's', 's', '1'};
  std::copy(client_nonce.begin(), client_nonce.end(), in.begin() + 5);
  std::copy(server_nonce.begin(), server_nonce.end(), in.begin() + 5 + kNonceBytes);
  SessionKey k;
  crypto_generichash(k.bytes.data(), k.bytes.size(), in.data(), in.size(), secret.bytes.data(), secret.bytes.size());
  return k;
}

}  // namespace mesen::net
