// One seat's state as the studio sends it: the body its participant sent (already in the world),
// the face from the studio's gaze controller and voice for that seat.
#pragma once

#include <cstdint>
#include <optional>

#include "mesen/net/messages.hpp"
#include "showlive/conversation_feed.hpp"

namespace mesen::app {

net::SeatState seat_state_of(int seat, uint32_t time_ticks, const std::optional<net::Tracking>& tracking,
                             const ConversationFeed& feed);

}  // namespace mesen::app
