# mesen_net: the session protocol between the studio and the participants (DESIGN.md net/). So far
# the messages, their wire codec (no I/O: unit-testable and fuzzable) and the join handshake's
# cryptography (libsodium: HMAC-SHA-256 proofs, keyed BLAKE2b MACs), the two ends' state machines
# and the UDP transport under them (ENet). Links mesen_gaze and mesen_speech for their
# plain types (poses, speech states, mic frames) only.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
pkg_check_modules(ENET REQUIRED IMPORTED_TARGET libenet)

add_library(mesen_net
  wire.cpp
  quantize.cpp
  codec.cpp
  auth.cpp
  clock_sync.cpp
  session.cpp
  enet_transport.cpp
  impairment.cpp
)
target_include_directories(mesen_net PUBLIC include)
target_link_libraries(mesen_net PUBLIC mesen_gaze mesen_speech mesen_random glm::glm PRIVATE PkgConfig::SODIUM PkgConfig::ENET fmt::fmt mesen_warnings)
