// Bytes on the wire: little-endian integers written into and read from a fixed buffer with
// bounds kept (a write past the end or a read past the end is remembered, never performed), so a
// message's encoder and decoder are plain code with no I/O and no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace mesen::net {

class Writer {
 public:
  explicit Writer(std::span<uint8_t> out) : out_(out) {}
  void u8(uint8_t v) { put(&v, 1); }
  void i8(int8_t v) { u8(static_cast<uint8_t>(v)); }
  void u16(uint16_t v);
  void u32(uint32_t v);
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void i64(int64_t v);
  void bytes(std::span<const uint8_t> b) { put(b.data(), b.size()); }
  // A string as its length (one byte) and its bytes; longer than max_bytes is an overflow.
  void text(std::string_view s, size_t max_bytes);
  size_t size() const { return at_; }
  bool overflowed() const { return overflow_; }
  std::span<uint8_t> written() const { return out_.first(at_); }

 private:
  void put(const uint8_t* p, size_t n);
  std::span<uint8_t> out_;
  size_t at_ = 0;
  bool overflow_ = false;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> in) : in_(in) {}
  uint8_t u8();
  int8_t i8() { return static_cast<int8_t>(u8()); }
  uint16_t u16();
  uint32_t u32();
  int16_t i16() { return static_cast<int16_t>(u16()); }
  int64_t i64();
  void bytes(std::span<uint8_t> out);
  // A string written by Writer::text; one longer than max_bytes fails the reader.
  std::string text(size_t max_bytes);
  size_t left() const { return failed_ ? 0 : in_.size() - at_; }
  bool failed() const { return failed_; }
  void fail() { failed_ = true; }

 private:
  bool take(size_t n);
  std::span<const uint8_t> in_;
  size_t at_ = 0;
  bool failed_ = false;
};

}  // namespace mesen::net
