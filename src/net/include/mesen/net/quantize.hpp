// The show's numbers in few bits, for the per-frame messages (issue 13's budgets): positions in
// whole millimetres (int16: ±32.767 m, a stage is ±3 m), rotations as "smallest three" (the
// largest quaternion component dropped and rebuilt from the others, which are ±1/√2: 2 bits for
// which, 10 bits each, under 0.25° of error), angles in hundredths of a degree, weights in 1/255.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/speech/lip_sync.hpp"

namespace mesen::net {

int16_t to_mm(double metres);  // clamped to ±32 767 mm; not finite: 0
double from_mm(int16_t mm);

uint32_t pack_rotation(const glm::dquat& q);  // any non-zero quaternion (normalised first)
// None when the bits are no rotation (the three kept components square to more than 1).
std::optional<glm::dquat> unpack_rotation(uint32_t bits);

int16_t to_centideg(double degrees);  // clamped to ±327.67°
double from_centideg(int16_t centideg);

uint8_t to_unit8(double weight);  // 0…1 in 1/255 steps, clamped
double from_unit8(uint8_t v);

// A mic frame's power (mean square, 0…1) in half-decibel steps: 255 is 0 dBFS, 1 is −127 dBFS,
// 0 is anything quieter (the detector's own floor is −100 dBFS).
uint8_t to_power_code(double mean_square);
double from_power_code(uint8_t code);

// A vowel in one byte: its two largest shares, in order (20 pairs), and the first's part of
// their sum in 12 steps from ½ to 1 (code = pair × 12 + step, 0…239); kNoVowel when none was
// found. The other three shares (small when a vowel is clear) are dropped.
inline constexpr uint8_t kNoVowel = 255;
uint8_t to_vowel_code(const speech::VowelShares& vowel);
// None for a code that is no vowel (240…254).
std::optional<speech::VowelShares> from_vowel_code(uint8_t code);

}  // namespace mesen::net
