#include "mesen/show/turn_bridge.hpp"

namespace mesen::show {

TurnBridge::TurnBridge(int seats, double bridge_s)
    : bridge_s_(bridge_s), seats_(seats), turn_(std::make_unique<bool[]>(size_t(seats))) {}

std::span<const bool> TurnBridge::update(double now_s, std::span<const speech::VoiceFrame> frames) {
  for (int k = 0; k < seats_; ++k) {
    const speech::VoiceFrame& me = frames[size_t(k)];
    bool other_speaks = false;
    for (int j = 0; j < seats_; ++j) other_speaks = other_speaks || (j != k && frames[size_t(j)].speaking);
    bool& turn = turn_[size_t(k)];
    if (me.speaking) turn = true;
    else if (turn) turn = !other_speaks && now_s - me.voiced_until_s < bridge_s_;
  }
  return {turn_.get(), size_t(seats_)};
}

}  // namespace mesen::show
