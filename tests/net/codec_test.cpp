// The session protocol's codec: every message round-trips within its quantisation; every
// malformed form (truncated at every length, one byte too long, any bit of it flipped, a wrong
// key, a wrong version, an unknown type, a value out of its range, NaN from the sender) is
// rejected with its reason or made harmless, and counted; the per-frame messages fit the budget.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "mesen/net/auth.hpp"
#include "mesen/net/codec.hpp"
#include "mesen/net/quantize.hpp"

namespace mesen::net {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_deg(const glm::dquat& a, const glm::dquat& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))))) * 180.0 / kPi;
}

glm::dquat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(glm::dquat(n(rng), n(rng), n(rng), n(rng)));
}

SessionKey test_key(uint8_t seed = 7) {
  SessionKey k;
  for (size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = uint8_t(seed + 13 * i);
  return k;
}

Tracking sample_tracking() {
  Tracking t;
  t.time_ticks = 123456;
  t.head = gaze::Pose{{0.012, 1.204, -0.031}, glm::angleAxis(0.3, glm::dvec3(0, 1, 0))};
  t.chest = glm::angleAxis(0.1, glm::dvec3(1, 0, 0));
  t.left_grip = gaze::Pose{{-0.2, 0.8, -0.3}, glm::angleAxis(-0.5, glm::dvec3(1, 0, 0))};
  t.right_grip = gaze::Pose{{0.25, 1.1, -0.35}, glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 1, 0)))};
  t.trigger = {0.0, 0.75};
  t.squeeze = {1.0, 0.0};
  t.buttons = 0b0101;
  t.gaze_yaw_pitch_deg = glm::dvec2(12.5, -4.25);
  return t;
}

// A performer's mic in the tracking: two frames, the first 3 frames before the tracking's time.
Tracking sample_tracking_with_mic() {
  Tracking t = sample_tracking();
  t.mic_frames = 2;
  t.first_mic_frame = t.time_ticks / 100 - 3;
  t.mic[0] = {1e-3, 2e-5, {0.7f, 0.0f, 0.2f, 0.1f, 0.0f}};
  t.mic[1] = {0.25, 0.01, {}};
  return t;
}

SeatState sample_seat_state() {
  SeatState s;
  s.time_ticks = 99;
  s.seat = 1;
  s.head = glm::angleAxis(0.2, glm::dvec3(0, 1, 0));
  s.chest = glm::angleAxis(0.05, glm::dvec3(0, 1, 0));
  s.left_grip = gaze::Pose{{0.1, 0.9, 1.2}, glm::angleAxis(1.0, glm::dvec3(0, 0, 1))};
  s.avatar_scale = 1.12;
  s.curls = {0.0, 0.5, 1.0, 0.25};
  s.head_yaw_deg = -12.34;
  s.head_pitch_deg = 3.21;
  s.eye_yaw_deg = 8.0;
  s.eye_pitch_deg = -2.5;
  s.eyelids = 0.4;
  s.visemes = {0.9, 0.0, 0.1, 0.0, 0.2};
  s.speech_state = gaze::SpeechState::SpeakingShort;
  return s;
}

ShowConfig sample_show_config() {
  ShowConfig c;
  c.seat_count = 3;
  c.head_mode = {0, 1, 2, 1, 1, 1, 1, 1};
  c.blend_weight = {0.5, 0.5, 0.25, 0.5, 0.5, 0.5, 0.5, 0.5};
  return c;
}

std::vector<Message> every_message() {
  Hello hello{"friday-show", "alice", 1, fresh_nonce()};
  return {hello, Challenge{fresh_nonce()}, Proof{{1, 2, 3}}, Welcome{1, 2}, Refused{RefusedReason::seat_taken},
          sample_tracking(), sample_tracking_with_mic(), sample_seat_state(), ClockPing{7, -42}, ClockPong{7, -42, 1000, 1010},
          sample_show_config(), ModelInfo{1, content_hash(std::vector<uint8_t>{1, 2, 3}), "guest.vrm"},
          ModelInfo{kSetModel, {}, "studio.glb"}};
}

std::vector<uint8_t> packet_of(const Message& m, const SessionKey& key) {
  std::vector<uint8_t> out(kMaxPacketBytes);
  out.resize(encode(m, &key, out));
  return out;
}

TEST(NetQuantize, PositionsToTheMillimetreAndRotationsWithinAQuarterOfADegree) {
  EXPECT_EQ(to_mm(1.2344), 1234);
  EXPECT_EQ(to_mm(-0.0006), -1);
  EXPECT_EQ(to_mm(100.0), 32767);
  EXPECT_EQ(to_mm(NAN), 0);
  std::mt19937 rng(3);
  double worst_deg = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const glm::dquat q = random_rotation(rng);
    const auto back = unpack_rotation(pack_rotation(q));
    ASSERT_TRUE(back.has_value());
    worst_deg = std::max(worst_deg, angle_deg(q, *back));
  }
  EXPECT_LT(worst_deg, 0.25);
  // Bits that are no rotation: three components of 1/√2 each square to 1.5.
  EXPECT_FALSE(unpack_rotation(0x3fffffffu).has_value());
}

TEST(NetCodec, EveryMessageRoundTrips) {
  const SessionKey key = test_key();
  for (const Message& m : every_message()) {
    const std::vector<uint8_t> packet = packet_of(m, key);
    ASSERT_FALSE(packet.empty()) << message_name(type_of(m));
    Message back;
    ASSERT_EQ(decode(packet, &key, back), DecodeError::none) << message_name(type_of(m));
    ASSERT_EQ(back.index(), m.index());
    // Re-encoding what came back gives the same bytes: nothing was lost beyond the quantisation.
    EXPECT_EQ(packet_of(back, key), packet) << message_name(type_of(m));
  }
  Message back;
  ASSERT_EQ(decode(packet_of(sample_tracking(), key), &key, back), DecodeError::none);
  const Tracking& t = std::get<Tracking>(back);
  const Tracking want = sample_tracking();
  EXPECT_LT(glm::length(t.head->position_m - want.head->position_m), 0.001);
  EXPECT_LT(angle_deg(t.right_grip->orientation, want.right_grip->orientation), 0.2);
  EXPECT_NEAR(t.trigger[1], 0.75, 1.0 / 255);
  EXPECT_EQ(t.buttons, 0b0101);
  EXPECT_NEAR(t.gaze_yaw_pitch_deg->x, 12.5, 0.01);
  ASSERT_EQ(decode(packet_of(sample_seat_state(), key), &key, back), DecodeError::none);
  EXPECT_NEAR(std::get<SeatState>(back).avatar_scale, 1.12, 0.5 / 255);
  ASSERT_EQ(decode(packet_of(sample_show_config(), key), &key, back), DecodeError::none);
  EXPECT_EQ(std::get<ShowConfig>(back).seat_count, 3);
  EXPECT_EQ(std::get<ShowConfig>(back).head_mode[2], 2);
  EXPECT_DOUBLE_EQ(std::get<ShowConfig>(back).blend_weight[2], 0.25);
}

// A ShowConfig of no seats or too many, a head mode past the last, a blend over 100%: out of
// range under a valid MAC.
TEST(NetCodec, ShowConfigOutOfRangeIsRejected) {
  const SessionKey key = test_key();
  const std::vector<uint8_t> packet = packet_of(sample_show_config(), key);
  const auto patched = [&](size_t at, uint8_t value) {
    std::vector<uint8_t> q = packet;
    q[kHeaderBytes + at] = value;
    EXPECT_TRUE(seal(q, key));
    Message out;
    return decode(q, &key, out);
  };
  EXPECT_EQ(patched(0, 0), DecodeError::out_of_range);
  EXPECT_EQ(patched(0, uint8_t(kMaxSeats + 1)), DecodeError::out_of_range);
  EXPECT_EQ(patched(1, kHeadModeCount), DecodeError::out_of_range);
  EXPECT_EQ(patched(2, 101), DecodeError::out_of_range);
  EXPECT_EQ(patched(2, 100), DecodeError::none);  // the control
}

TEST(NetCodec, ThePerFrameMessagesFitTheBudget) {
  const SessionKey key = test_key();
  const size_t up = packet_of(sample_tracking(), key).size(), down = packet_of(sample_seat_state(), key).size();
  EXPECT_EQ(up, 60u);
  EXPECT_EQ(down, 65u);
  // 48 kbit/s at 90 Hz is 66 bytes a message (before ENet's and UDP's headers).
  EXPECT_LE(up * 8 * 90, 48000u);
  EXPECT_LE(down * 8 * 90, 48000u);
  // With the performer's mic: 100 frames a second in 90 messages, 80 with one frame and 10 with two.
  Tracking one = sample_tracking_with_mic(), two = one;
  one.mic_frames = 1;
  const size_t with_one = packet_of(one, key).size(), with_two = packet_of(two, key).size();
  EXPECT_EQ(with_one, 65u);
  EXPECT_EQ(with_two, 68u);
  EXPECT_LE((80 * with_one + 10 * with_two) * 8, 48000u);  // 47.0 kbit/s
  Tracking most = one;  // a participant drawing slowly: every frame still fits a packet
  most.mic_frames = kMaxMicFrames;
  EXPECT_GT(packet_of(most, key).size(), 0u);
}

// A mic frame's powers to half a decibel (silence stays silence), and its vowel's two largest
// shares in their proportion to a twentieth.
TEST(NetQuantize, MicPowersToHalfADecibelAndTheVowelsTopTwo) {
  for (const double db : {-99.7, -60.2, -31.0, -3.3, 0.0}) {
    const double back = from_power_code(to_power_code(std::pow(10.0, db / 10.0)));
    EXPECT_NEAR(10.0 * std::log10(back), db, 0.25 + 1e-9) << db;
  }
  EXPECT_EQ(from_power_code(to_power_code(0.0)), 0.0);
  EXPECT_EQ(to_power_code(NAN), 0);
  EXPECT_EQ(to_power_code(4.0), 255);  // over full scale: clamped
  const std::optional<speech::VowelShares> v = from_vowel_code(to_vowel_code({0.1f, 0.6f, 0.0f, 0.3f, 0.0f}));
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR((*v)[1], 0.6 / 0.9, 0.05);
  EXPECT_NEAR((*v)[3], 0.3 / 0.9, 0.05);
  EXPECT_EQ((*v)[0] + (*v)[2] + (*v)[4], 0.0f);
  EXPECT_EQ(to_vowel_code({}), kNoVowel);
  EXPECT_EQ(*from_vowel_code(kNoVowel), speech::VowelShares{});
  // Every vowel code is either a vowel whose shares sum to 1 or none (240…254).
  int vowels = 0;
  for (int code = 0; code < 255; ++code) {
    const std::optional<speech::VowelShares> w = from_vowel_code(uint8_t(code));
    if (!w) continue;
    ++vowels;
    EXPECT_NEAR((*w)[0] + (*w)[1] + (*w)[2] + (*w)[3] + (*w)[4], 1.0, 1e-6) << code;
    EXPECT_EQ(from_vowel_code(to_vowel_code(*w)), w) << code;  // (a share of 1 has no second: one code for all)
  }
  EXPECT_EQ(vowels, 240);
}

// Which file the studio draws: a seat past the last (and not the set's mark), an empty or
// unprintable name are out of range; encode refuses what it could not decode.
TEST(NetCodec, ModelInfoNamesASeatOrTheSet) {
  const SessionKey key = test_key();
  const std::vector<uint8_t> packet = packet_of(ModelInfo{2, content_hash(std::vector<uint8_t>{9}), "panelist.vrm"}, key);
  Message out;
  ASSERT_EQ(decode(packet, &key, out), DecodeError::none);
  EXPECT_EQ(std::get<ModelInfo>(out).name, "panelist.vrm");
  EXPECT_EQ(std::get<ModelInfo>(out).hash, content_hash(std::vector<uint8_t>{9}));
  EXPECT_NE(content_hash(std::vector<uint8_t>{9}), content_hash(std::vector<uint8_t>{8}));
  const auto patched = [&](size_t at, uint8_t value) {
    std::vector<uint8_t> q = packet;
    q[kHeaderBytes + at] = value;
    EXPECT_TRUE(seal(q, key));
    return decode(q, &key, out);
  };
  EXPECT_EQ(patched(0, uint8_t(kMaxSeats)), DecodeError::out_of_range);
  EXPECT_EQ(patched(1 + kModelHashBytes + 1, '\n'), DecodeError::out_of_range);  // the name's first byte
  EXPECT_EQ(patched(0, kSetModel), DecodeError::none);  // the control
  std::array<uint8_t, kMaxPacketBytes> buffer{};
  EXPECT_EQ(encode(ModelInfo{0, {}, ""}, &key, buffer), 0u);
  EXPECT_EQ(encode(ModelInfo{0, {}, "tab\there"}, &key, buffer), 0u);
}

TEST(NetCodec, TrackingCarriesMicFramesAndRefusesBadOnes) {
  const SessionKey key = test_key();
  const Tracking want = sample_tracking_with_mic();
  Message out;
  const std::vector<uint8_t> packet = packet_of(want, key);
  ASSERT_EQ(decode(packet, &key, out), DecodeError::none);
  const Tracking& t = std::get<Tracking>(out);
  ASSERT_EQ(t.mic_frames, 2);
  EXPECT_EQ(t.first_mic_frame, want.first_mic_frame);
  EXPECT_NEAR(10.0 * std::log10(t.mic[0].power), -30.0, 0.25);
  EXPECT_NEAR(10.0 * std::log10(t.mic[1].high_power), -20.0, 0.25);
  EXPECT_GT(t.mic[0].vowel[0], 0.7f);
  EXPECT_EQ(t.mic[1].vowel, speech::VowelShares{});
  // Under a valid MAC: an unknown valid-bit, a count of none or too many or not what follows, a
  // vowel code that is no vowel, a first frame before time 0.
  const auto patched = [&](size_t at, uint8_t value) {
    std::vector<uint8_t> q = packet;
    q[kHeaderBytes + at] = value;
    EXPECT_TRUE(seal(q, key));
    return decode(q, &key, out);
  };
  const size_t valid_at = 4, count_at = 49, offset_at = 50, first_vowel_at = 53;
  EXPECT_EQ(patched(valid_at, uint8_t(packet[kHeaderBytes + valid_at] | 0x40)), DecodeError::out_of_range);
  EXPECT_EQ(patched(count_at, 0), DecodeError::out_of_range);
  EXPECT_EQ(patched(count_at, uint8_t(kMaxMicFrames + 1)), DecodeError::out_of_range);
  EXPECT_EQ(patched(count_at, 1), DecodeError::bad_size);  // says one, carries two
  EXPECT_EQ(patched(first_vowel_at, 245), DecodeError::out_of_range);
  Tracking early = want;
  early.time_ticks = 50;  // frame 0
  early.first_mic_frame = 0;
  std::vector<uint8_t> q = packet_of(early, key);
  q[kHeaderBytes + offset_at] = uint8_t(int8_t(-2));
  EXPECT_TRUE(seal(q, key));
  EXPECT_EQ(decode(q, &key, out), DecodeError::out_of_range);
  EXPECT_EQ(patched(first_vowel_at, kNoVowel), DecodeError::none);  // the control
}

TEST(NetCodec, TruncatedAndOversizedPacketsAreRejected) {
  const SessionKey key = test_key();
  RejectCounts counts;
  uint64_t cuts = 0;
  for (const Message& m : every_message()) {
    const std::vector<uint8_t> packet = packet_of(m, key);
    cuts += packet.size();
    for (size_t n = 0; n < packet.size(); ++n) {
      Message out;
      const DecodeError e = decode(std::span(packet).first(n), &key, out);
      EXPECT_NE(e, DecodeError::none) << message_name(type_of(m)) << " cut to " << n;
      counts.count(e);
    }
    std::vector<uint8_t> longer = packet;
    longer.push_back(0);
    Message out;
    EXPECT_NE(decode(longer, &key, out), DecodeError::none) << message_name(type_of(m));
    const std::vector<uint8_t> huge(kMaxPacketBytes + 1, 1);
    EXPECT_EQ(decode(huge, &key, out), DecodeError::too_long);
  }
  EXPECT_EQ(counts.total(), cuts);  // every cut packet rejected, and counted
  EXPECT_GT(counts.of(DecodeError::too_short), 0u);
}

TEST(NetCodec, AnyFlippedBitOrAWrongKeyFailsTheMac) {
  const SessionKey key = test_key(), other = test_key(8);
  for (const Message& m : {Message(sample_tracking()), Message(sample_seat_state()), Message(ClockPong{1, 2, 3, 4})}) {
    const std::vector<uint8_t> packet = packet_of(m, key);
    Message out;
    EXPECT_EQ(decode(packet, &other, out), DecodeError::bad_mac);
    EXPECT_EQ(decode(packet, nullptr, out), DecodeError::bad_mac);
    for (size_t byte = kHeaderBytes; byte < packet.size(); ++byte)
      for (int bit = 0; bit < 8; ++bit) {
        std::vector<uint8_t> flipped = packet;
        flipped[byte] ^= uint8_t(1 << bit);
        EXPECT_EQ(decode(flipped, &key, out), DecodeError::bad_mac) << "byte " << byte << " bit " << bit;
      }
  }
}

TEST(NetCodec, WrongVersionsTypesAndValuesAreRejectedByReason) {
  const SessionKey key = test_key();
  std::vector<uint8_t> packet = packet_of(sample_seat_state(), key);
  Message out;
  std::vector<uint8_t> p = packet;
  p[0] = kProtocolVersion + 1;
  EXPECT_EQ(decode(p, &key, out), DecodeError::bad_version);
  p = packet;
  p[1] = kLastMessageType + 1;
  EXPECT_EQ(decode(p, &key, out), DecodeError::unknown_type);
  p = packet;
  p[2] = uint8_t(p[2] - 1);  // a payload length that is not the type's
  EXPECT_EQ(decode(p, &key, out), DecodeError::bad_size);
  // Out of range under a valid MAC: a seat past the last, a speech state past the last, a
  // rotation that is none, a head turned 200°.
  const auto patched = [&](size_t at, std::vector<uint8_t> bytes) {
    std::vector<uint8_t> q = packet;
    std::copy(bytes.begin(), bytes.end(), q.begin() + long(kHeaderBytes + at));
    EXPECT_TRUE(seal(q, key));
    return decode(q, &key, out);
  };
  EXPECT_EQ(patched(4, {uint8_t(kMaxSeats)}), DecodeError::out_of_range);         // seat
  EXPECT_EQ(patched(53, {uint8_t(gaze::kSpeechStateCount)}), DecodeError::out_of_range);  // speech state
  EXPECT_EQ(patched(6, {0xff, 0xff, 0xff, 0x3f}), DecodeError::out_of_range);    // head rotation
  const int16_t turned = to_centideg(200.0);
  EXPECT_EQ(patched(39, {uint8_t(turned), uint8_t(uint16_t(turned) >> 8)}), DecodeError::out_of_range);  // head yaw
  EXPECT_EQ(patched(4, {1}), DecodeError::none);  // the control: a patch that stays in range
  // A Hello with a control character in its name, or a seat past the last.
  Hello hello{"show", "bob", 1, {}};
  std::vector<uint8_t> h = packet_of(hello, key);
  h[kHeaderBytes + 1] = '\n';
  EXPECT_EQ(decode(h, nullptr, out), DecodeError::out_of_range);
  hello.seat_wanted = kMaxSeats;
  EXPECT_EQ(decode(packet_of(hello, key), nullptr, out), DecodeError::out_of_range);
  // Encode refuses what it cannot write: a name too long, a MACed message without a key.
  std::array<uint8_t, kMaxPacketBytes> buffer{};
  EXPECT_EQ(encode(Hello{std::string(kMaxNameBytes + 1, 'a'), "bob", 0, {}}, nullptr, buffer), 0u);
  EXPECT_EQ(encode(sample_tracking(), nullptr, buffer), 0u);
}

TEST(NetCodec, NotANumberFromTheSenderArrivesAsZero) {
  const SessionKey key = test_key();
  Tracking t = sample_tracking();
  t.head->position_m.x = NAN;
  t.trigger[0] = NAN;
  t.gaze_yaw_pitch_deg->x = INFINITY;
  Message out;
  ASSERT_EQ(decode(packet_of(t, key), &key, out), DecodeError::none);
  const Tracking& back = std::get<Tracking>(out);
  EXPECT_EQ(back.head->position_m.x, 0.0);
  EXPECT_EQ(back.trigger[0], 0.0);
  EXPECT_EQ(back.gaze_yaw_pitch_deg->x, 0.0);
}

TEST(NetAuth, TheRightSecretJoinsAndAWrongOneNever) {
  const SharedSecret secret = SharedSecret::from_passphrase("correct horse battery staple, twice over");
  const SharedSecret wrong = SharedSecret::from_passphrase("correct horse battery staple, twice ovr");
  const Nonce client = fresh_nonce(), server = fresh_nonce();
  EXPECT_NE(client, server);
  const auto proof = join_proof(secret, client, server, "show", "alice");
  EXPECT_TRUE(proof_matches(proof, secret, client, server, "show", "alice"));
  EXPECT_FALSE(proof_matches(join_proof(wrong, client, server, "show", "alice"), secret, client, server, "show", "alice"));
  // Replayed against a fresh challenge, or for another performer, the proof fails.
  EXPECT_FALSE(proof_matches(proof, secret, client, fresh_nonce(), "show", "alice"));
  EXPECT_FALSE(proof_matches(proof, secret, client, server, "show", "mallory"));
  // Both sides derive the same session key; another session's differs.
  EXPECT_EQ(session_key(secret, client, server).bytes, session_key(secret, client, server).bytes);
  EXPECT_NE(session_key(secret, client, server).bytes, session_key(secret, client, fresh_nonce()).bytes);
  EXPECT_NE(session_key(secret, client, server).bytes, session_key(wrong, client, server).bytes);
}

}  // namespace
}  // namespace mesen::net
