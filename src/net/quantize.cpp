#include "mesen/net/quantize.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::net {
namespace {

constexpr double kComponentMax = 0.70710678118654752440;  // 1/√2: no smaller-three component exceeds it
constexpr uint32_t kSteps = 1023;                          // 10 bits

uint32_t component_bits(double v) {
  const double u = (std::clamp(v / kComponentMax, -1.0, 1.0) + 1.0) * 0.5;
  return uint32_t(std::lround(u * kSteps));
}

double component_value(uint32_t bits) { return (double(bits) / kSteps * 2.0 - 1.0) * kComponentMax; }

}  // namespace

int16_t to_mm(double metres) {
  if (!std::isfinite(metres)) return 0;
  return int16_t(std::clamp(std::lround(metres * 1000.0), -32767L, 32767L));
}

double from_mm(int16_t mm) { return double(mm) / 1000.0; }

uint32_t pack_rotation(const glm::dquat& rotation) {
  glm::dquat q = glm::length(rotation) > 0.0 ? glm::normalize(rotation) : glm::dquat(1.0, 0.0, 0.0, 0.0);
  // Component order w, x, y, z: index 0 is w.
  const double c[4] = {q.w, q.x, q.y, q.z};
  int largest = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(c[i]) > std::abs(c[largest])) largest = i;
  const double sign = c[largest] < 0.0 ? -1.0 : 1.0;  // q and −q are one rotation: keep the largest positive
  uint32_t bits = uint32_t(largest) << 30;
  int shift = 20;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    bits |= component_bits(sign * c[i]) << shift;
    shift -= 10;
  }
  return bits;
}

std::optional<glm::dquat> unpack_rotation(uint32_t bits) {
  const int largest = int(bits >> 30);
  double c[4];
  double sum = 0.0;
  int shift = 20;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    c[i] = component_value((bits >> shift) & kSteps);
    sum += c[i] * c[i];
    shift -= 10;
  }
  // Rounding can push a true unit quaternion's three a hair over 1.
  if (sum > 1.0 + 1e-3) return std::nullopt;
  c[largest] = std::sqrt(std::max(0.0, 1.0 - sum));
  return glm::normalize(glm::dquat(c[0], c[1], c[2], c[3]));
}

int16_t to_centideg(double degrees) {
  if (!std::isfinite(degrees)) return 0;
  return int16_t(std::clamp(std::lround(degrees * 100.0), -32767L, 32767L));
}

double from_centideg(int16_t centideg) { return double(centideg) / 100.0; }

uint8_t to_unit8(double weight) {
  if (!std::isfinite(weight)) return 0;
  return uint8_t(std::lround(std::clamp(weight, 0.0, 1.0) * 255.0));
}

double from_unit8(uint8_t v) { return double(v) / 255.0; }

uint8_t to_power_code(double mean_square) {
  if (!(mean_square > 0.0)) return 0;  // NaN too
  const double db = 10.0 * std::log10(mean_square);
  return uint8_t(std::clamp(std::lround(db * 2.0) + 255L, 0L, 255L));
}

double from_power_code(uint8_t code) { return code == 0 ? 0.0 : std::pow(10.0, (double(code) - 255.0) * 0.5 / 10.0); }

namespace {
constexpr int kVowelSteps = 12;
constexpr int kVowelPairs = speech::kVisemeCount * (speech::kVisemeCount - 1);
}  // namespace

uint8_t to_vowel_code(const speech::VowelShares& vowel) {
  int first = 0;
  for (int v = 1; v < speech::kVisemeCount; ++v)
    if (vowel[size_t(v)] > vowel[size_t(first)]) first = v;
  int second = first == 0 ? 1 : 0;
  for (int v = 0; v < speech::kVisemeCount; ++v)
    if (v != first && vowel[size_t(v)] > vowel[size_t(second)]) second = v;
  const double a = vowel[size_t(first)], b = vowel[size_t(second)];
  if (!(a > 0.0) || !std::isfinite(a + b)) return kNoVowel;
  const double share = a / (a + b);  // ½…1
  const int step = int(std::lround(std::clamp((share - 0.5) * 2.0, 0.0, 1.0) * (kVowelSteps - 1)));
  const int pair = first * (speech::kVisemeCount - 1) + (second < first ? second : second - 1);
  return uint8_t(pair * kVowelSteps + step);
}

std::optional<speech::VowelShares> from_vowel_code(uint8_t code) {
  speech::VowelShares vowel{};
  if (code == kNoVowel) return vowel;
  if (code >= kVowelPairs * kVowelSteps) return std::nullopt;
  const int pair = code / kVowelSteps, step = code % kVowelSteps;
  const int first = pair / (speech::kVisemeCount - 1);
  int second = pair % (speech::kVisemeCount - 1);
  if (second >= first) ++second;
  const float share = 0.5f + 0.5f * float(step) / float(kVowelSteps - 1);
  vowel[size_t(first)] = share;
  vowel[size_t(second)] = 1.0f - share;
  return vowel;
}

}  // namespace mesen::net
