#include "mesen/net/wire.hpp"

#include <cstring>

namespace mesen::net {

void Writer::put(const uint8_t* p, size_t n) {
  if (overflow_ || n > out_.size() - at_) {
    overflow_ = true;
    return;
  }
  if (n > 0) std::memcpy(out_.data() + at_, p, n);
  at_ += n;
}

void Writer::u16(uint16_t v) {
  const uint8_t b[2] = {uint8_t(v), uint8_t(v >> 8)};
  put(b, 2);
}

void Writer::u32(uint32_t v) {
  const uint8_t b[4] = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
  put(b, 4);
}

void Writer::i64(int64_t v) {
  const auto u = static_cast<uint64_t>(v);
  u32(uint32_t(u));
  u32(uint32_t(u >> 32));
}

void Writer::text(std::string_view s, size_t max_bytes) {
  if (s.size() > max_bytes || s.size() > 255) {
    overflow_ = true;
    return;
  }
  u8(uint8_t(s.size()));
  put(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

bool Reader::take(size_t n) {
  if (failed_ || n > in_.size() - at_) {
    failed_ = true;
    return false;
  }
  return true;
}

uint8_t Reader::u8() {
  if (!take(1)) return 0;
  return in_[at_++];
}

uint16_t Reader::u16() {
  if (!take(2)) return 0;
  const uint16_t v = uint16_t(in_[at_] | (in_[at_ + 1] << 8));
  at_ += 2;
  return v;
}

uint32_t Reader::u32() {
  if (!take(4)) return 0;
  const uint32_t v = uint32_t(in_[at_]) | (uint32_t(in_[at_ + 1]) << 8) | (uint32_t(in_[at_ + 2]) << 16) |
                     (uint32_t(in_[at_ + 3]) << 24);
  at_ += 4;
  return v;
}

int64_t Reader::i64() {
  const uint64_t low = u32(), high = u32();
  return static_cast<int64_t>(low | (high << 32));
}

void Reader::bytes(std::span<uint8_t> out) {
  if (!take(out.size())) return;
  if (!out.empty()) std::memcpy(out.data(), in_.data() + at_, out.size());
  at_ += out.size();
}

std::string Reader::text(size_t max_bytes) {
  const size_t n = u8();
  if (failed_ || n > max_bytes || !take(n)) {
    failed_ = true;
    return {};
  }
  std::string s(reinterpret_cast<const char*>(in_.data() + at_), n);
  at_ += n;
  return s;
}

}  // namespace mesen::net
