#include "mesen/net/session.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::net {
namespace {

bool put(const Message& m, uint32_t peer, Channel channel, const SessionKey* key, std::vector<Outgoing>& out) {
  Outgoing o;
  o.peer = peer;
  o.channel = channel;
  o.size = encode(m, key, o.bytes);
  if (o.size == 0) return false;
  out.push_back(o);
  return true;
}

int64_t microseconds(double s) { return int64_t(std::llround(s * 1e6)); }

}  // namespace

StudioSession::StudioSession(StudioConfig config) : config_(std::move(config)), seats_(size_t(std::clamp(config_.seats, 1, kMaxSeats))) {
  // Until the show says otherwise, every head follows its headset (the participants' default).
  show_config_.seat_count = uint8_t(seats_.size());
  show_config_.head_mode.fill(1);
  show_config_.blend_weight.fill(0.5);
}

void StudioSession::refuse(uint32_t peer, RefusedReason reason, std::vector<Outgoing>& out) {
  ++refused_;
  put(Refused{reason}, peer, Channel::reliable, nullptr, out);
  peers_.erase(peer);
}

int StudioSession::seat_for(const Hello& hello, RefusedReason& why) const {
  // A performer who held a seat gets it back.
  for (size_t s = 0; s < seats_.size(); ++s)
    if (seats_[s].performer == hello.performer) {
      // Still connected as far as the transport knows: the performer came back before their old
      // connection timed out (a crash, a pulled cable), and the new one takes the seat over.
      return int(s);
    }
  if (hello.seat_wanted != kAnySeat) {
    if (hello.seat_wanted >= seats_.size()) {
      why = RefusedReason::show_full;
      return -1;
    }
    if (!seats_[hello.seat_wanted].performer.empty()) {
      why = RefusedReason::seat_taken;
      return -1;
    }
    return hello.seat_wanted;
  }
  for (size_t s = 0; s < seats_.size(); ++s)
    if (seats_[s].performer.empty()) return int(s);
  why = RefusedReason::show_full;
  return -1;
}

void StudioSession::on_hello(uint32_t peer, const Hello& hello, double now_s, std::vector<Outgoing>& out) {
  attempts_s_.erase(std::remove_if(attempts_s_.begin(), attempts_s_.end(),
                                   [&](double t) { return t <= now_s - config_.attempt_window_s; }),
                    attempts_s_.end());
  if (int(attempts_s_.size()) >= config_.attempts_per_window) return refuse(peer, RefusedReason::too_many_attempts, out);
  attempts_s_.push_back(now_s);
  if (hello.show != config_.show) return refuse(peer, RefusedReason::unknown_show, out);
  Peer p;
  p.state = Peer::State::challenged;
  p.hello = hello;
  p.server_nonce = fresh_nonce();
  peers_[peer] = p;
  put(Challenge{p.server_nonce}, peer, Channel::reliable, nullptr, out);
}

void StudioSession::on_proof(uint32_t peer, const Proof& proof, std::vector<Outgoing>& out) {
  Peer& p = peers_[peer];
  if (!proof_matches(proof.hmac, config_.secret, p.hello.client_nonce, p.server_nonce, p.hello.show, p.hello.performer))
    return refuse(peer, RefusedReason::wrong_secret, out);
  RefusedReason why = RefusedReason::show_full;
  const int seat = seat_for(p.hello, why);
  if (seat < 0) return refuse(peer, why, out);
  if (const std::optional<uint32_t> old = seats_[size_t(seat)].peer; old && *old != peer) {
    peers_.erase(*old);  // nothing more is taken from it; the transport is told to drop it
    replaced_.push_back(*old);
  }
  p.key = session_key(config_.secret, p.hello.client_nonce, p.server_nonce);
  p.state = Peer::State::joined;
  p.seat = seat;
  seats_[size_t(seat)].performer = p.hello.performer;
  seats_[size_t(seat)].peer = peer;
  put(Welcome{uint8_t(seat), uint8_t(seats_.size())}, peer, Channel::reliable, &p.key, out);
  put(show_config_, peer, Channel::reliable, &p.key, out);
  for (const ModelInfo& model : models_) put(model, peer, Channel::reliable, &p.key, out);
}

void StudioSession::set_show_config(const ShowConfig& config, std::vector<Outgoing>& out) {
  show_config_ = config;
  show_config_.seat_count = uint8_t(seats_.size());
  for (const auto& [peer, p] : peers_)
    if (p.state == Peer::State::joined) put(show_config_, peer, Channel::reliable, &p.key, out);
}

void StudioSession::receive(uint32_t peer, std::span<const uint8_t> packet, double now_s, std::vector<Outgoing>& out) {
  const auto known = peers_.find(peer);
  const bool joined = known != peers_.end() && known->second.state == Peer::State::joined;
  Message m;
  const DecodeError e = decode(packet, joined ? &known->second.key : nullptr, m);
  if (e != DecodeError::none) {
    rejects_.count(e);
    return;
  }
  if (const Hello* hello = std::get_if<Hello>(&m)) {
    if (!joined) on_hello(peer, *hello, now_s, out);
    return;
  }
  if (const Proof* proof = std::get_if<Proof>(&m)) {
    if (known != peers_.end() && known->second.state == Peer::State::challenged) on_proof(peer, *proof, out);
    return;
  }
  if (!joined) {
    rejects_.count(DecodeError::bad_mac);  // anything else from a stranger is not to be trusted
    return;
  }
  Peer& p = known->second;
  if (const Tracking* t = std::get_if<Tracking>(&m)) {
    seats_[size_t(p.seat)].tracking = *t;
  } else if (const ClockPing* ping = std::get_if<ClockPing>(&m)) {
    const int64_t now_us = microseconds(now_s);
    put(ClockPong{ping->id, ping->participant_send_us, now_us, now_us}, peer, Channel::unreliable, &p.key, out);
  }
}

void StudioSession::disconnected(uint32_t peer) {
  const auto known = peers_.find(peer);
  if (known == peers_.end()) return;
  if (known->second.seat >= 0) seats_[size_t(known->second.seat)].peer.reset();
  peers_.erase(known);
}

bool StudioSession::send(uint32_t peer, const Message& m, Channel channel, std::vector<Outgoing>& out) const {
  const auto known = peers_.find(peer);
  if (known == peers_.end() || known->second.state != Peer::State::joined) return false;
  return put(m, peer, channel, &known->second.key, out);
}

std::optional<int> StudioSession::seat_of(uint32_t peer) const {
  const auto known = peers_.find(peer);
  if (known == peers_.end() || known->second.state != Peer::State::joined) return std::nullopt;
  return known->second.seat;
}

std::optional<uint32_t> StudioSession::peer_in_seat(int seat) const {
  if (seat < 0 || size_t(seat) >= seats_.size()) return std::nullopt;
  return seats_[size_t(seat)].peer;
}

ParticipantSession::ParticipantSession(std::string show, std::string performer, uint8_t seat_wanted, SharedSecret secret)
    : secret_(secret) {
  hello_.show = std::move(show);
  hello_.performer = std::move(performer);
  hello_.seat_wanted = seat_wanted;
}

void ParticipantSession::start(std::vector<Outgoing>& out) {
  hello_.client_nonce = fresh_nonce();
  state_ = State::asked;
  seat_ = -1;
  refused_because_.reset();
  put(hello_, 0, Channel::reliable, nullptr, out);
}

void ParticipantSession::receive(std::span<const uint8_t> packet, int64_t now_local_us, std::vector<Outgoing>& out) {
  Message m;
  const bool keyed = state_ == State::answered || state_ == State::joined;
  const DecodeError e = decode(packet, keyed ? &key_ : nullptr, m);
  if (e != DecodeError::none) {
    rejects_.count(e);
    return;
  }
  if (const Challenge* c = std::get_if<Challenge>(&m)) {
    if (state_ != State::asked) return;
    put(Proof{join_proof(secret_, hello_.client_nonce, c->server_nonce, hello_.show, hello_.performer)}, 0, Channel::reliable,
        nullptr, out);
    key_ = session_key(secret_, hello_.client_nonce, c->server_nonce);
    state_ = State::answered;
  } else if (const Refused* r = std::get_if<Refused>(&m)) {
    if (state_ == State::joined) return;  // a stray refusal cannot undo a join under our key
    state_ = State::refused;
    refused_because_ = r->reason;
  } else if (const Welcome* w = std::get_if<Welcome>(&m)) {
    if (state_ != State::answered) return;
    state_ = State::joined;
    seat_ = w->seat;
    seat_count_ = w->seat_count;
  } else if (const SeatState* s = std::get_if<SeatState>(&m)) {
    if (state_ == State::joined && s->seat < seat_count_) states_[s->seat] = *s;
  } else if (const ShowConfig* config = std::get_if<ShowConfig>(&m)) {
    if (state_ != State::joined) return;
    show_config_ = *config;
    ++show_configs_;
  } else if (const ModelInfo* model = std::get_if<ModelInfo>(&m)) {
    if (state_ != State::joined) return;
    if (model->seat == kSetModel) set_model_ = *model;
    else if (model->seat < seat_count_) seat_models_[model->seat] = *model;
    else return;
    ++models_received_;
  } else if (const ClockPong* p = std::get_if<ClockPong>(&m)) {
    if (state_ == State::joined)
      clock_.add({p->participant_send_us, p->studio_receive_us, p->studio_send_us, now_local_us});
  }
}

bool ParticipantSession::send(const Message& m, Channel channel, std::vector<Outgoing>& out) const {
  return state_ == State::joined && put(m, 0, channel, &key_, out);
}

bool ParticipantSession::ping(int64_t now_local_us, std::vector<Outgoing>& out) {
  return send(ClockPing{next_ping_++, now_local_us}, Channel::unreliable, out);
}

}  // namespace mesen::net
