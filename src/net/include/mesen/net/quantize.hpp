// The show's numbers in few bits, for the per-frame messages (issue 13's budgets): positions in
// whole millimetres (int16: ±32.767 m, a stage is ±3 m), rotations as "smallest three" (the
// largest quaternion component dropped and rebuilt from the others, which are ±1/√2: 2 bits for
// which, 10 bits each, under 0.25° of error), angles in hundredths of a degree, weights in 1/255.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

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

}  // namespace mesen::net
