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
  remote_.resize(seats);
  frames_.resize(seats);
}

namespace {
constexpr size_t kRemoteRingFrames = 128;  // 1.28 s: more than any wait
constexpr int kConcealedRepeats = 3;       // a lost frame is the previous one again, this often
constexpr long kSendingWithinFrames = 50;  // a seat that has sent in the last 0.5 s is waited for
constexpr double kWaitMarginS = 0.005;     // over the lateness seen
constexpr double kLatenessDecay = 0.998;   // a frame: the lateness seen shrinks by a fifth a second
}  // namespace

void ConversationFeed::set_remote_seat(int seat) {
  Remote& r = remote_.at(size_t(seat));
  r.on = true;
  r.ring.assign(kRemoteRingFrames, {});
  r.ring_frame.assign(kRemoteRingFrames, -1);
  if (!any_remote_)
    for (size_t k = 0; k < remote_.size(); ++k) analysers_.emplace_back(clip_.sample_rate_hz);
  any_remote_ = true;
}

void ConversationFeed::offer(int seat, uint32_t first_frame, std::span<const speech::MicFrame> frames, double arrived_s) {
  if (seat < 0 || size_t(seat) >= remote_.size() || !remote_[size_t(seat)].on) return;
  Remote& r = remote_[size_t(seat)];
  for (size_t i = 0; i < frames.size(); ++i) {
    const int64_t f = int64_t(first_frame) + int64_t(i);
    ++r.counts.received;
    lateness_s_ = std::max(lateness_s_, arrived_s - double(f + 1) * driver_.hop_s());
    if (f < hops_) {  // its frame has gone in without it
      ++r.counts.late;
      continue;
    }
    if (f >= hops_ + long(kRemoteRingFrames)) continue;  // far ahead of the show: not kept
    r.ring[size_t(f) % kRemoteRingFrames] = frames[i];
    r.ring_frame[size_t(f) % kRemoteRingFrames] = f;
    r.newest = std::max(r.newest, f);
  }
}

double ConversationFeed::wait_s() const { return std::clamp(lateness_s_ + kWaitMarginS, 0.0, wait_cap_s_); }

bool ConversationFeed::waits_for_remote(long frame, double time_s) const {
  const double frame_end_s = double(frame + 1) * driver_.hop_s();
  if (time_s >= frame_end_s + wait_s() - 1e-9) return false;
  for (const Remote& r : remote_)
    if (r.on && r.newest >= frame - kSendingWithinFrames && r.ring_frame[size_t(frame) % kRemoteRingFrames] != frame) return true;
  return false;
}

speech::MicFrame ConversationFeed::remote_frame(Remote& r, long frame) {
  if (r.ring_frame[size_t(frame) % kRemoteRingFrames] == frame) {
    r.missing_run = 0;
    r.last = r.ring[size_t(frame) % kRemoteRingFrames];
    return r.last;
  }
  ++r.counts.concealed;
  if (++r.missing_run > kConcealedRepeats) r.last = speech::MicFrame{.heard = false};
  return r.last;
}

void ConversationFeed::set_live_seat(int seat, LiveRead read) {
  live_read_.at(size_t(seat)) = std::move(read);
  live_hop_[size_t(seat)].assign(silence_.size(), 0.0f);
}

void ConversationFeed::advance_to(double time_s) {
  const size_t hop = size_t(driver_.hop_samples());
  const long due = static_cast<long>(std::floor(time_s / driver_.hop_s() + 1e-9));
  for (; hops_ < due; ++hops_) {
    if (any_remote_ && waits_for_remote(hops_, time_s)) break;
    lateness_s_ *= kLatenessDecay;
    const size_t start = size_t(hops_) * hop;
    for (size_t k = 0; k < mics_.size(); ++k) {
      if (live_read_[k]) {
        spans_[k] = live_read_[k](live_hop_[k]) ? std::span<const float>(live_hop_[k]) : std::span<const float>(silence_);
        continue;
      }
      spans_[k] = start + hop <= mics_[k].samples.size() ? std::span<const float>(mics_[k].samples).subspan(start, hop)
                                                         : std::span<const float>(silence_);
    }
    if (any_remote_) {
      // Every mic as a frame: the local ones measured here, as the remote ones were at home.
      for (size_t k = 0; k < mics_.size(); ++k) {
        if (remote_[k].on) {
          frames_[k] = remote_frame(remote_[k], hops_);
          spans_[k] = silence_;
        } else {
          frames_[k] = analysers_[k].push(spans_[k]);
        }
      }
      driver_.push_frames(frames_);
    } else {
      driver_.push(spans_);
    }
    if (hop_listener_) hop_listener_(spans_);
  }
}

}  // namespace mesen::app
