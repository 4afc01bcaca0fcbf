// The director's cuts as files: a CSV (time, camera, reason) and a CMX 3600 edit decision list,
// so an editor can re-cut the show from the recorded angles (each event's source timecode is the
// record timecode: every angle is recorded from the show's start).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mesen/broadcast/director.hpp"

namespace mesen::broadcast {

// "t_s,camera,reason,dissolve_s" and a line per cut (dissolve_s 0: a cut).
std::string cuts_csv(const std::vector<Cut>& cuts);

// "HH:MM:SS:FF" of a time at fps frames a second (non-drop frame).
std::string timecode(double time_s, int fps);

// One event per cut, each lasting to the next cut (the last to end_s), its camera as the reel
// (8 characters: CLOSEUPA) and as "* FROM CLIP NAME:", its reason as "* COMMENT:".
std::string cuts_edl(const std::vector<Cut>& cuts, double end_s, int fps, std::string_view title);

// The cuts an EDL of ours holds (times to the frame). Throws std::runtime_error naming the line
// that is not an event, a timecode or a known camera.
std::vector<Cut> parse_cuts_edl(std::string_view text, int fps, int seats);

}  // namespace mesen::broadcast
