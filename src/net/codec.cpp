// The wire layout of every message, and its checks. Sizes (payload, without header and MAC):
// Tracking 49 bytes, SeatState 54: with the 3-byte header and the 8-byte MAC, 60 and 65 bytes,
// 43.2 and 46.8 kbit/s at 90 Hz (issue 13's budget: 48 kbit/s each way per seat). A performer's
// mic adds 2 bytes and 3 a frame to Tracking: 100 frames a second in 90 messages, about 3.8 kbit/s.
#include "mesen/net/codec.hpp"

#include <sodium.h>

#include <algorithm>
#include <cmath>

#include "mesen/net/quantize.hpp"
#include "mesen/net/wire.hpp"

namespace mesen::net {
namespace {

// Valid-bits of Tracking and SeatState.
constexpr uint8_t kHead = 1, kChest = 2, kLeft = 4, kRight = 8, kGaze = 16, kMic = 32;

bool printable(std::string_view s) {
  for (const char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

void write_pose(Writer& w, const std::optional<gaze::Pose>& p) {
  const gaze::Pose v = p.value_or(gaze::Pose{});
  w.i16(to_mm(v.position_m.x));
  w.i16(to_mm(v.position_m.y));
  w.i16(to_mm(v.position_m.z));
  w.u32(pack_rotation(v.orientation));
}

void write_rotation(Writer& w, const std::optional<glm::dquat>& q) { w.u32(pack_rotation(q.value_or(glm::dquat(1, 0, 0, 0)))); }

// Reads what write_pose wrote; a rotation that is none fails the whole message (out_of_range).
std::optional<gaze::Pose> read_pose(Reader& r, bool present, bool& bad) {
  gaze::Pose p;
  p.position_m.x = from_mm(r.i16());
  p.position_m.y = from_mm(r.i16());
  p.position_m.z = from_mm(r.i16());
  const auto q = unpack_rotation(r.u32());
  if (!q) bad = true;
  if (!present) return std::nullopt;
  p.orientation = q.value_or(glm::dquat(1, 0, 0, 0));
  return p;
}

std::optional<glm::dquat> read_rotation(Reader& r, bool present, bool& bad) {
  const auto q = unpack_rotation(r.u32());
  if (!q) bad = true;
  return present ? q : std::nullopt;
}

bool angle_ok(double deg, double limit) { return std::abs(deg) <= limit; }

// The payload's size for the fixed-size types (Hello's is bounded instead).
size_t fixed_payload(MessageType t) {
  switch (t) {
    case MessageType::challenge: return kNonceBytes;
    case MessageType::proof: return 32;
    case MessageType::welcome: return 2;
    case MessageType::refused: return 1;
    case MessageType::tracking: return 0;  // 49 bytes, then with mic frames 2 and 3 a frame (read_payload checks)
    case MessageType::seat_state: return 4 + 1 + 1 + 4 + 4 + 10 + 10 + 1 + 4 + 8 + 1 + 5 + 1;
    case MessageType::clock_ping: return 4 + 8;
    case MessageType::clock_pong: return 4 + 8 + 8 + 8;
    case MessageType::show_config: return 1 + 2 * kMaxSeats;
    case MessageType::hello: return 0;
    case MessageType::model_info: return 0;  // its name is bounded instead
  }
  return 0;
}

void write_payload(Writer& w, const Hello& m) {
  w.text(m.show, kMaxNameBytes);
  w.text(m.performer, kMaxNameBytes);
  w.u8(m.seat_wanted);
  w.bytes(m.client_nonce);
}
void write_payload(Writer& w, const Challenge& m) { w.bytes(m.server_nonce); }
void write_payload(Writer& w, const Proof& m) { w.bytes(m.hmac); }
void write_payload(Writer& w, const Welcome& m) {
  w.u8(m.seat);
  w.u8(m.seat_count);
}
void write_payload(Writer& w, const Refused& m) { w.u8(uint8_t(m.reason)); }
void write_payload(Writer& w, const Tracking& m) {
  w.u32(m.time_ticks);
  const uint8_t mics = std::min<uint8_t>(m.mic_frames, kMaxMicFrames);
  w.u8(uint8_t((m.head ? kHead : 0) | (m.chest ? kChest : 0) | (m.left_grip ? kLeft : 0) | (m.right_grip ? kRight : 0) |
               (m.gaze_yaw_pitch_deg ? kGaze : 0) | (mics > 0 ? kMic : 0)));
  write_pose(w, m.head);
  write_rotation(w, m.chest);
  write_pose(w, m.left_grip);
  write_pose(w, m.right_grip);
  w.u8(to_unit8(m.avatar_scale - 0.5));
  for (int h = 0; h < 2; ++h) {
    w.u8(to_unit8(m.trigger[size_t(h)]));
    w.u8(to_unit8(m.squeeze[size_t(h)]));
  }
  w.u8(m.buttons);
  const glm::dvec2 g = m.gaze_yaw_pitch_deg.value_or(glm::dvec2(0.0));
  w.i16(to_centideg(g.x));
  w.i16(to_centideg(g.y));
  if (mics == 0) return;
  w.u8(mics);
  // The first frame as an offset from the tracking time's frame: one byte, not four.
  const int64_t offset = int64_t(m.first_mic_frame) - int64_t(m.time_ticks / 100);
  w.i8(int8_t(std::clamp<int64_t>(offset, -127, 127)));
  for (size_t f = 0; f < mics; ++f) {
    w.u8(to_power_code(m.mic[f].power));
    w.u8(to_power_code(m.mic[f].high_power));
    w.u8(to_vowel_code(m.mic[f].vowel));
  }
}
void write_payload(Writer& w, const SeatState& m) {
  w.u32(m.time_ticks);
  w.u8(m.seat);
  w.u8(uint8_t((m.head ? kHead : 0) | (m.chest ? kChest : 0) | (m.left_grip ? kLeft : 0) | (m.right_grip ? kRight : 0)));
  write_rotation(w, m.head);
  write_rotation(w, m.chest);
  write_pose(w, m.left_grip);
  write_pose(w, m.right_grip);
  w.u8(to_unit8(m.avatar_scale - 0.5));
  for (const double c : m.curls) w.u8(to_unit8(c));
  for (const double a : {m.head_yaw_deg, m.head_pitch_deg, m.eye_yaw_deg, m.eye_pitch_deg}) w.i16(to_centideg(a));
  w.u8(to_unit8(m.eyelids));
  for (const double v : m.visemes) w.u8(to_unit8(v));
  w.u8(uint8_t(m.speech_state));
}
void write_payload(Writer& w, const ModelInfo& m) {
  w.u8(m.seat);
  w.bytes(m.hash);
  w.text(m.name, kMaxNameBytes);
}
void write_payload(Writer& w, const ClockPing& m) {
  w.u32(m.id);
  w.i64(m.participant_send_us);
}
void write_payload(Writer& w, const ShowConfig& m) {
  w.u8(m.seat_count);
  for (size_t k = 0; k < size_t(kMaxSeats); ++k) {
    w.u8(m.head_mode[k]);
    w.u8(uint8_t(std::lround(std::clamp(m.blend_weight[k], 0.0, 1.0) * 100.0)));
  }
}
void write_payload(Writer& w, const ClockPong& m) {
  w.u32(m.id);
  w.i64(m.participant_send_us);
  w.i64(m.studio_receive_us);
  w.i64(m.studio_send_us);
}

DecodeError read_payload(Reader& r, MessageType type, Message& out) {
  bool bad = false;
  switch (type) {
    case MessageType::hello: {
      Hello m;
      m.show = r.text(kMaxNameBytes);
      m.performer = r.text(kMaxNameBytes);
      m.seat_wanted = r.u8();
      r.bytes(m.client_nonce);
      if (r.failed()) return DecodeError::bad_size;
      if (!printable(m.show) || !printable(m.performer) || (m.seat_wanted != kAnySeat && m.seat_wanted >= kMaxSeats))
        return DecodeError::out_of_range;
      out = m;
      break;
    }
    case MessageType::challenge: {
      Challenge m;
      r.bytes(m.server_nonce);
      out = m;
      break;
    }
    case MessageType::proof: {
      Proof m;
      r.bytes(m.hmac);
      out = m;
      break;
    }
    case MessageType::welcome: {
      Welcome m;
      m.seat = r.u8();
      m.seat_count = r.u8();
      if (m.seat_count == 0 || m.seat_count > kMaxSeats || m.seat >= m.seat_count) return DecodeError::out_of_range;
      out = m;
      break;
    }
    case MessageType::refused: {
      const uint8_t reason = r.u8();
      if (reason == 0 || reason > kLastRefusedReason) return DecodeError::out_of_range;
      out = Refused{RefusedReason(reason)};
      break;
    }
    case MessageType::tracking: {
      Tracking m;
      m.time_ticks = r.u32();
      const uint8_t valid = r.u8();
      if ((valid & ~uint8_t(kHead | kChest | kLeft | kRight | kGaze | kMic)) != 0) return DecodeError::out_of_range;
      m.head = read_pose(r, valid & kHead, bad);
      m.chest = read_rotation(r, valid & kChest, bad);
      m.left_grip = read_pose(r, valid & kLeft, bad);
      m.right_grip = read_pose(r, valid & kRight, bad);
      m.avatar_scale = 0.5 + from_unit8(r.u8());
      for (size_t h = 0; h < 2; ++h) {
        m.trigger[h] = from_unit8(r.u8());
        m.squeeze[h] = from_unit8(r.u8());
      }
      m.buttons = r.u8();
      const glm::dvec2 g{from_centideg(r.i16()), from_centideg(r.i16())};
      if (valid & kGaze) m.gaze_yaw_pitch_deg = g;
      if (valid & kMic) {
        m.mic_frames = r.u8();
        if (m.mic_frames == 0 || m.mic_frames > kMaxMicFrames) return DecodeError::out_of_range;
        const int64_t first = int64_t(m.time_ticks / 100) + r.i8();
        if (first < 0) bad = true;
        m.first_mic_frame = uint32_t(std::max<int64_t>(first, 0));
        for (size_t f = 0; f < m.mic_frames; ++f) {
          m.mic[f].power = from_power_code(r.u8());
          m.mic[f].high_power = from_power_code(r.u8());
          const std::optional<speech::VowelShares> vowel = from_vowel_code(r.u8());
          if (!vowel) bad = true;
          m.mic[f].vowel = vowel.value_or(speech::VowelShares{});
        }
      }
      if (r.failed()) return DecodeError::bad_size;
      if (bad || (m.buttons & 0xf0) != 0 || !angle_ok(g.x, 180.0) || !angle_ok(g.y, 90.0)) return DecodeError::out_of_range;
      out = m;
      break;
    }
    case MessageType::seat_state: {
      SeatState m;
      m.time_ticks = r.u32();
      m.seat = r.u8();
      const uint8_t valid = r.u8();
      if (m.seat >= kMaxSeats || (valid & ~uint8_t(kHead | kChest | kLeft | kRight)) != 0) return DecodeError::out_of_range;
      m.head = read_rotation(r, valid & kHead, bad);
      m.chest = read_rotation(r, valid & kChest, bad);
      m.left_grip = read_pose(r, valid & kLeft, bad);
      m.right_grip = read_pose(r, valid & kRight, bad);
      m.avatar_scale = 0.5 + from_unit8(r.u8());
      for (double& c : m.curls) c = from_unit8(r.u8());
      m.head_yaw_deg = from_centideg(r.i16());
      m.head_pitch_deg = from_centideg(r.i16());
      m.eye_yaw_deg = from_centideg(r.i16());
      m.eye_pitch_deg = from_centideg(r.i16());
      m.eyelids = from_unit8(r.u8());
      for (double& v : m.visemes) v = from_unit8(r.u8());
      const uint8_t state = r.u8();
      if (bad || state >= gaze::kSpeechStateCount || !angle_ok(m.head_yaw_deg, 180.0) || !angle_ok(m.head_pitch_deg, 90.0) ||
          !angle_ok(m.eye_yaw_deg, 90.0) || !angle_ok(m.eye_pitch_deg, 90.0))
        return DecodeError::out_of_range;
      m.speech_state = gaze::SpeechState(state);
      out = m;
      break;
    }
    case MessageType::clock_ping: {
      ClockPing m;
      m.id = r.u32();
      m.participant_send_us = r.i64();
      out = m;
      break;
    }
    case MessageType::show_config: {
      ShowConfig m;
      m.seat_count = r.u8();
      bool in_range = m.seat_count >= 1 && m.seat_count <= kMaxSeats;
      for (size_t k = 0; k < size_t(kMaxSeats); ++k) {
        m.head_mode[k] = r.u8();
        const uint8_t hundredths = r.u8();
        m.blend_weight[k] = hundredths / 100.0;
        in_range = in_range && m.head_mode[k] < kHeadModeCount && hundredths <= 100;
      }
      if (!in_range) return DecodeError::out_of_range;
      out = m;
      break;
    }
    case MessageType::model_info: {
      ModelInfo m;
      m.seat = r.u8();
      r.bytes(m.hash);
      m.name = r.text(kMaxNameBytes);
      if (r.failed()) return DecodeError::bad_size;
      if ((m.seat >= kMaxSeats && m.seat != kSetModel) || m.name.empty() || !printable(m.name)) return DecodeError::out_of_range;
      out = m;
      break;
    }
    case MessageType::clock_pong: {
      ClockPong m;
      m.id = r.u32();
      m.participant_send_us = r.i64();
      m.studio_receive_us = r.i64();
      m.studio_send_us = r.i64();
      out = m;
      break;
    }
  }
  return r.failed() ? DecodeError::bad_size : DecodeError::none;
}

// Keyed BLAKE2b-128 over the bytes, its first kMacBytes.
std::array<uint8_t, kMacBytes> mac_of(std::span<const uint8_t> bytes, const SessionKey& key) {
  std::array<uint8_t, crypto_generichash_BYTES_MIN> full{};
  crypto_generichash(full.data(), full.size(), bytes.data(), bytes.size(), key.bytes.data(), key.bytes.size());
  std::array<uint8_t, kMacBytes> mac{};
  std::copy(full.begin(), full.begin() + kMacBytes, mac.begin());
  return mac;
}

}  // namespace

std::array<uint8_t, kModelHashBytes> content_hash(std::span<const uint8_t> bytes) {
  std::array<uint8_t, kModelHashBytes> hash{};
  if (sodium_init() >= 0) crypto_generichash(hash.data(), hash.size(), bytes.data(), bytes.size(), nullptr, 0);
  return hash;
}

MessageType type_of(const Message& m) { return MessageType(uint8_t(m.index() + 1)); }

const char* message_name(MessageType type) {
  static constexpr const char* names[] = {"?", "hello", "challenge", "proof", "welcome", "refused",
                                          "tracking", "seat_state", "clock_ping", "clock_pong", "show_config",
                                          "model_info"};
  return uint8_t(type) <= kLastMessageType ? names[uint8_t(type)] : "?";
}

const char* refused_reason_name(RefusedReason reason) {
  switch (reason) {
    case RefusedReason::wrong_secret: return "wrong secret";
    case RefusedReason::seat_taken: return "seat taken";
    case RefusedReason::show_full: return "show full";
    case RefusedReason::unknown_show: return "unknown show";
    case RefusedReason::too_many_attempts: return "too many attempts";
    case RefusedReason::version: return "protocol version";
  }
  return "?";
}

bool needs_mac(MessageType type) {
  return type != MessageType::hello && type != MessageType::challenge && type != MessageType::proof &&
         type != MessageType::refused;
}

const char* decode_error_name(DecodeError e) {
  static constexpr const char* names[] = {"none", "too short", "too long", "bad version",
                                          "unknown type", "bad size", "bad MAC", "out of range"};
  return names[size_t(e)];
}

uint64_t RejectCounts::total() const {
  uint64_t sum = 0;
  for (const uint64_t n : by_reason_) sum += n;
  return sum;
}

size_t encode(const Message& m, const SessionKey* key, std::span<uint8_t> out) {
  const MessageType type = type_of(m);
  const bool mac = needs_mac(type);
  if (mac && key == nullptr) return 0;
  if (const Hello* hello = std::get_if<Hello>(&m); hello && (!printable(hello->show) || !printable(hello->performer))) return 0;
  if (const ModelInfo* model = std::get_if<ModelInfo>(&m); model && (model->name.empty() || !printable(model->name))) return 0;
  Writer w(out);
  w.u8(kProtocolVersion);
  w.u8(uint8_t(type));
  w.u8(0);  // the payload's length, filled in below
  std::visit([&](const auto& message) { write_payload(w, message); }, m);
  const size_t payload = w.size() - kHeaderBytes;
  if (w.overflowed() || payload > 255) return 0;
  out[2] = uint8_t(payload);
  if (mac) {
    if (sodium_init() < 0) return 0;
    w.bytes(mac_of(w.written(), *key));
  }
  return w.overflowed() ? 0 : w.size();
}

bool seal(std::span<uint8_t> packet, const SessionKey& key) {
  if (packet.size() < kHeaderBytes + kMacBytes || packet[1] == 0 || packet[1] > kLastMessageType ||
      !needs_mac(MessageType(packet[1])) || sodium_init() < 0)
    return false;
  const size_t body = packet.size() - kMacBytes;
  const std::array<uint8_t, kMacBytes> mac = mac_of(packet.first(body), key);
  std::copy(mac.begin(), mac.end(), packet.begin() + long(body));
  return true;
}

DecodeError decode(std::span<const uint8_t> packet, const SessionKey* key, Message& out) {
  if (packet.size() > kMaxPacketBytes) return DecodeError::too_long;
  if (packet.size() < kHeaderBytes) return DecodeError::too_short;
  if (packet[0] != kProtocolVersion) return DecodeError::bad_version;
  if (packet[1] == 0 || packet[1] > kLastMessageType) return DecodeError::unknown_type;
  const auto type = MessageType(packet[1]);
  const size_t payload = packet[2];
  const size_t fixed = fixed_payload(type);
  if (fixed != 0 && payload != fixed) return DecodeError::bad_size;
  const bool mac = needs_mac(type);
  const size_t expected = kHeaderBytes + payload + (mac ? kMacBytes : 0);
  if (packet.size() < expected) return DecodeError::too_short;
  if (packet.size() > expected) return DecodeError::too_long;
  if (mac) {
    if (key == nullptr || sodium_init() < 0) return DecodeError::bad_mac;
    const std::array<uint8_t, kMacBytes> want = mac_of(packet.first(kHeaderBytes + payload), *key);
    if (sodium_memcmp(want.data(), packet.data() + kHeaderBytes + payload, kMacBytes) != 0) return DecodeError::bad_mac;
  }
  Reader r(packet.subspan(kHeaderBytes, payload));
  const DecodeError e = read_payload(r, type, out);
  if (e != DecodeError::none) return e;
  return r.left() == 0 ? DecodeError::none : DecodeError::bad_size;  // Hello: nothing after its fields
}

}  // namespace mesen::net
