#include "mesen/show/conversation_driver.hpp"

#include <stdexcept>
#include <string>

#include "mesen/random/rng.hpp"

namespace mesen::show {
namespace {

gaze::SpeechStateRules rules_of(const gaze::GazePreset& preset) {
  gaze::SpeechStateRules rules;
  rules.turn_yielding = preset.turn_yielding;
  rules.yielding_s = preset.yielding_s;
  rules.yielding_min_utterance_s = preset.yielding_min_utterance_s;
  return rules;
}

int checked_seats(const ConversationSetup& setup) {
  if (setup.seats.empty()) throw std::invalid_argument("a conversation needs at least one seat");
  // The detector hops 10 ms of whole samples, and its frames' times are hop × 10 ms.
  if (setup.sample_rate_hz < 8000 || setup.sample_rate_hz % 100 != 0)
    throw std::invalid_argument("a conversation's audio at " + std::to_string(setup.sample_rate_hz) +
                                " Hz: 8000 Hz or more, a multiple of 100 (resample it first)");
  return static_cast<int>(setup.seats.size());
}

}  // namespace

ConversationDriver::ConversationDriver(ConversationSetup setup)
    : setup_(std::move(setup)),
      detector_(checked_seats(setup_), setup_.sample_rate_hz),
      tracker_(static_cast<int>(setup_.seats.size()), rules_of(setup_.preset)),
      bridge_(static_cast<int>(setup_.seats.size()), setup_.bridge_pauses_s),
      points_(seat_points(setup_.seats)),
      voice_(setup_.seats.size()),
      gaze_(setup_.seats.size()) {
  for (size_t k = 0; k < setup_.seats.size(); ++k) {
    const gaze::Personality who = k < setup_.personalities.size() ? setup_.personalities[k] : gaze::Personality{};
    const gaze::GazePreset& preset = k < setup_.presets.size() ? setup_.presets[k] : setup_.preset;
    // The same per-seat streams as gaze-sim's (derive_seed(seed, 100 + seat)).
    controllers_.emplace_back(preset, who, random::derive_seed(setup_.seed, 100 + static_cast<int>(k)));
    tracker_.set_rules(int(k), rules_of(preset));
  }
}

void ConversationDriver::set_preset(int seat, const gaze::GazePreset& preset) {
  controllers_.at(size_t(seat)).set_preset(preset);
  tracker_.set_rules(seat, rules_of(preset));
}

double ConversationDriver::hop_s() const { return double(detector_.hop_samples()) / double(setup_.sample_rate_hz); }

double ConversationDriver::now_s() const { return double(hops_) * hop_s(); }

void ConversationDriver::push(std::span<const std::span<const float>> hops) { advance(detector_.push(hops)); }

void ConversationDriver::push_frames(std::span<const speech::MicFrame> mics) { advance(detector_.push_frames(mics)); }

void ConversationDriver::advance(std::span<const speech::VoiceFrame> frames) {
  const int n = static_cast<int>(setup_.seats.size());
  for (int k = 0; k < n; ++k) voice_[static_cast<size_t>(k)] = frames[static_cast<size_t>(k)];
  const double t_s = now_s();
  tracker_.update(t_s, bridge_.update(t_s + hop_s(), frames));  // turns as of this hop's end
  for (int k = 0; k < n; ++k) points_[static_cast<size_t>(k)].state = tracker_.state(k);
  for (int k = 0; k < n; ++k) {
    const GazeSeat& seat = setup_.seats[static_cast<size_t>(k)];
    gaze::GazeInputs in;
    in.world_from_torso = seat.world_from_torso;
    in.torso_eyes_m = seat.torso_eyes_m;
    in.self_seat = k;
    in.seats = points_;
    in.camera_world_m = setup_.camera_world_m;
    gaze_[static_cast<size_t>(k)] = controllers_[static_cast<size_t>(k)].update(hop_s(), in);
  }
  ++hops_;
}

}  // namespace mesen::show
