#include "mesen/net/enet_transport.hpp"

#include <enet/enet.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace mesen::net {
namespace {

void start_enet() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (enet_initialize() != 0) throw std::runtime_error("ENet could not start (enet_initialize)");
    std::atexit(enet_deinitialize);
  });
}

ENetAddress address_of(const std::string& host, uint16_t port) {
  ENetAddress a{};
  a.port = port;
  if (host.empty() || host == "*") {
    a.host = ENET_HOST_ANY;
  } else if (enet_address_set_host(&a, host.c_str()) != 0) {
    throw std::runtime_error("network address '" + host + "': not a host name or address this machine can resolve");
  }
  return a;
}

uint32_t id_of(ENetPeer* peer) { return uint32_t(reinterpret_cast<uintptr_t>(peer->data)); }

}  // namespace

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

std::unique_ptr<Transport> Transport::listen(const std::string& host, uint16_t port, size_t max_peers) {
  start_enet();
  const ENetAddress address = address_of(host, port);
  std::unique_ptr<Transport> t(new Transport());
  t->host_ = enet_host_create(&address, max_peers, kChannelCount, 0, 0);
  if (t->host_ == nullptr)
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) +
                             " (in use by another program, or not an address of this machine)");
  return t;
}

std::unique_ptr<Transport> Transport::connect(const std::string& host, uint16_t port) {
  start_enet();
  const ENetAddress address = address_of(host, port);
  std::unique_ptr<Transport> t(new Transport());
  t->host_ = enet_host_create(nullptr, 1, kChannelCount, 0, 0);
  if (t->host_ == nullptr) throw std::runtime_error("cannot open a UDP socket to reach " + host + ":" + std::to_string(port));
  t->studio_ = enet_host_connect(t->host_, &address, kChannelCount, 0);
  if (t->studio_ == nullptr) throw std::runtime_error("cannot start connecting to " + host + ":" + std::to_string(port));
  t->studio_->data = nullptr;  // peer 0
  return t;
}

Transport::~Transport() {
  if (host_ == nullptr) return;
  for (auto& [id, peer] : peers_) enet_peer_disconnect_now(peer, 0);
  if (studio_ != nullptr) enet_peer_disconnect_now(studio_, 0);
  enet_host_flush(host_);
  enet_host_destroy(host_);
}

uint16_t Transport::port() const {
  ENetAddress a{};
  if (enet_socket_get_address(host_->socket, &a) != 0) return 0;
  return a.port;
}

ENetPeer* Transport::find(uint32_t peer) const {
  if (studio_ != nullptr) return studio_;
  const auto it = peers_.find(peer);
  return it == peers_.end() ? nullptr : it->second;
}

void Transport::impair(const ImpairmentSpec& spec, std::function<int64_t()> now_us) {
  impairment_ = std::make_unique<Impairment>(spec);
  now_us_ = std::move(now_us);
}

bool Transport::poll(Event& event, uint32_t timeout_ms) {
  uint8_t channel = 0;
  if (!impairment_) return poll_host(event, timeout_ms, channel);
  // Held packets come out when due; the host is serviced until then, never past the timeout.
  const int64_t until_us = now_us_() + int64_t(timeout_ms) * 1000;
  for (;;) {
    const int64_t now_us = now_us_();
    if (impairment_->take_due(now_us, event.peer, event.packet)) {
      event.kind = Event::Kind::received;
      return true;
    }
    int64_t wait_until_us = until_us;
    if (const std::optional<int64_t> due = impairment_->next_due_us()) wait_until_us = std::min(wait_until_us, *due);
    const auto wait_ms = uint32_t(std::max<int64_t>(0, (wait_until_us - now_us + 999) / 1000));
    if (!poll_host(event, wait_ms, channel)) {
      if (now_us_() >= until_us) return false;
      continue;
    }
    if (event.kind == Event::Kind::received && channel == uint8_t(Channel::unreliable)) {
      impairment_->arrive(event.peer, event.packet, now_us_());
      continue;
    }
    return true;
  }
}

bool Transport::poll_host(Event& event, uint32_t timeout_ms, uint8_t& channel) {
  ENetEvent e{};
  const int got = enet_host_service(host_, &e, timeout_ms);
  event.kind = Event::Kind::none;
  if (got <= 0) return false;
  switch (e.type) {
    case ENET_EVENT_TYPE_CONNECT:
      if (studio_ == nullptr) {  // a participant reaching the studio: give it an id
        const uint32_t id = next_peer_++;
        e.peer->data = reinterpret_cast<void*>(uintptr_t(id));
        peers_[id] = e.peer;
      }
      event.kind = Event::Kind::connected;
      event.peer = id_of(e.peer);
      return true;
    case ENET_EVENT_TYPE_RECEIVE:
      event.kind = Event::Kind::received;
      event.peer = id_of(e.peer);
      channel = e.channelID;
      event.packet.assign(e.packet->data, e.packet->data + e.packet->dataLength);
      enet_packet_destroy(e.packet);
      return true;
    case ENET_EVENT_TYPE_DISCONNECT:
      event.kind = Event::Kind::disconnected;
      event.peer = id_of(e.peer);
      peers_.erase(event.peer);
      return true;
    case ENET_EVENT_TYPE_NONE: break;
  }
  return false;
}

void Transport::send(const Outgoing& o) {
  ENetPeer* peer = find(o.peer);
  if (peer == nullptr) return;
  const enet_uint32 flags = o.channel == Channel::reliable ? ENET_PACKET_FLAG_RELIABLE : 0;
  ENetPacket* packet = enet_packet_create(o.bytes.data(), o.size, flags);
  if (packet == nullptr) return;
  if (enet_peer_send(peer, enet_uint8(o.channel), packet) != 0) {
    enet_packet_destroy(packet);
    return;
  }
  ++sent_;
}

void Transport::flush() { enet_host_flush(host_); }

void Transport::disconnect(uint32_t peer) {
  if (ENetPeer* p = find(peer)) enet_peer_disconnect(p, 0);
}

uint32_t Transport::round_trip_ms(uint32_t peer) const {
  const ENetPeer* p = find(peer);
  return p == nullptr ? 0 : p->roundTripTime;
}

}  // namespace mesen::net
