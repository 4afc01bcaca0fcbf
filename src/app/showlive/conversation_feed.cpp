#include "showlive/conversation_feed.hpp"

#include <cmath>

namespace mesen::app {

ConversationFeed::ConversationFeed(speech::AudioClip clip, show::ConversationSetup setup)
    : clip_(std::move(clip)), driver_(std::move(setup)) {
  const size_t seats = driver_.gaze().size();
  for (size_t k = 0; k < seats; ++k) mics_.push_back(speech::channel_of(clip_, static_cast<int>(k)));
  silence_.assign(size_t(driver_.hop_samples()), 0.0f);
  spans_.resize(seats);
  live_read_.resize(seats);
  live_hop_.resize(seats);
}

void ConversationFeed::set_live_seat(int seat, LiveRead read) {
  live_read_.at(size_t(seat)) = std::move(read);
  live_hop_[size_t(seat)].assign(silence_.size(), 0.0f);
}

void ConversationFeed::advance_to(double time_s) {
  const size_t hop = size_t(driver_.hop_samples());
  const long due = static_cast<long>(std::floor(time_s / driver_.hop_s() + 1e-9));
  for (; hops_ < due; ++hops_) {
    const size_t start = size_t(hops_) * hop;
    for (size_t k = 0; k < mics_.size(); ++k) {
      if (live_read_[k]) {
        spans_[k] = live_read_[k](live_hop_[k]) ? std::span<const float>(live_hop_[k]) : std::span<const float>(silence_);
        continue;
      }
      spans_[k] = start + hop <= mics_[k].samples.size() ? std::span<const float>(mics_[k].samples).subspan(start, hop)
                                                         : std::span<const float>(silence_);
    }
    driver_.push(spans_);
    if (hop_listener_) hop_listener_(spans_);
  }
}

}  // namespace mesen::app
