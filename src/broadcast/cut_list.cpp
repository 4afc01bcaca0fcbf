#include "mesen/broadcast/cut_list.hpp"

#include <charconv>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mesen::broadcast {
namespace {

long frames_of(double time_s, int fps) { return std::lround(std::max(0.0, time_s) * fps); }

std::string timecode_of_frames(long frames, int fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld:%02ld", frames / (3600L * fps), frames / (60L * fps) % 60,
                frames / fps % 60, frames % fps);
  return text;
}

std::string reel_of(const Shot& shot) {
  std::string reel;
  for (const char c : shot_name(shot))
    if (std::isalnum(static_cast<unsigned char>(c)) && reel.size() < 8) reel += char(std::toupper(static_cast<unsigned char>(c)));
  return reel;
}

// Frames of "HH:MM:SS:FF"; -1 when it is not one.
long parse_timecode(std::string_view text, int fps) {
  int h = 0, m = 0, s = 0, f = 0;
  char tail = 0;
  const std::string copy(text);
  if (text.size() != 11 || std::sscanf(copy.c_str(), "%2d:%2d:%2d:%2d%c", &h, &m, &s, &f, &tail) != 4) return -1;
  if (m > 59 || s > 59 || f >= fps) return -1;
  return ((long(h) * 60 + m) * 60 + s) * fps + f;
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::string cuts_csv(const std::vector<Cut>& cuts) {
  std::string text = "t_s,camera,reason,dissolve_s\n";
  char time[32], dissolve[32];
  for (const Cut& cut : cuts) {
    std::snprintf(time, sizeof time, "%.3f", cut.time_s);
    std::snprintf(dissolve, sizeof dissolve, "%.3f", cut.dissolve_s);
    text += std::string(time) + "," + shot_name(cut.shot) + "," + cut.reason + "," + dissolve + "\n";
  }
  return text;
}

std::string timecode(double time_s, int fps) { return timecode_of_frames(frames_of(time_s, fps), fps); }

std::string cuts_edl(const std::vector<Cut>& cuts, double end_s, int fps, std::string_view title) {
  std::string text = "TITLE: " + std::string(title) + "\nFCM: NON-DROP FRAME\n\n";
  char line[128];
  int event = 0;
  for (size_t i = 0; i < cuts.size(); ++i) {
    const long in = frames_of(cuts[i].time_s, fps);
    const long out = frames_of(i + 1 < cuts.size() ? cuts[i + 1].time_s : end_s, fps);
    if (out <= in) continue;  // a cut the next one replaced within the same frame
    const std::string tc_in = timecode_of_frames(in, fps), tc_out = timecode_of_frames(out, fps);
    // A video cut event, source timecodes equal to the record ones.
    const auto cut_line = [&](int number, const Shot& shot, const std::string& from, const std::string& to) {
      std::snprintf(line, sizeof line, "%03d  %-8s V     C        %s %s %s %s\n", number, reel_of(shot).c_str(), from.c_str(),
                    to.c_str(), from.c_str(), to.c_str());
      text += line;
    };
    const long dissolve_frames = i > 0 ? std::min(frames_of(cuts[i].dissolve_s, fps), 999L) : 0;
    if (dissolve_frames > 0) {
      // CMX 3600's dissolve: the outgoing shot for no time at the transition's start, then the
      // incoming one with the transition (D) and its length in frames, under one event number.
      cut_line(++event, cuts[i - 1].shot, tc_in, tc_in);
      std::snprintf(line, sizeof line, "%03d  %-8s V     D    %03ld %s %s %s %s\n", event, reel_of(cuts[i].shot).c_str(),
                    dissolve_frames, tc_in.c_str(), tc_out.c_str(), tc_in.c_str(), tc_out.c_str());
      text += line;
      text += "* FROM CLIP NAME: " + shot_name(cuts[i - 1].shot) + "\n";
      text += "* TO CLIP NAME: " + shot_name(cuts[i].shot) + "\n";
    } else {
      cut_line(++event, cuts[i].shot, tc_in, tc_out);
      text += "* FROM CLIP NAME: " + shot_name(cuts[i].shot) + "\n";
    }
    text += "* COMMENT: " + cuts[i].reason + "\n\n";
  }
  return text;
}

std::vector<Cut> parse_cuts_edl(std::string_view text, int fps, int seats) {
  std::vector<Cut> cuts;
  int line_number = 0;
  bool in_event = false, named = false, dissolve = false;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto fail = [&](const std::string& what) {
      throw std::runtime_error("EDL line " + std::to_string(line_number) + ": " + what);
    };
    if (line.empty() || line.starts_with("TITLE:") || line.starts_with("FCM:")) continue;
    const bool to_clip = line.starts_with("* TO CLIP NAME:");
    if (line.starts_with("* FROM CLIP NAME:") || to_clip) {
      if (!in_event) fail("a clip name before any event");
      if (dissolve != to_clip) continue;  // a dissolve's FROM names the outgoing shot, its TO the cut's
      std::string_view name = line.substr(to_clip ? 15 : 17);
      while (name.starts_with(' ')) name.remove_prefix(1);
      const std::optional<Shot> shot = parse_shot(name, seats);
      if (!shot) fail("'" + std::string(name) + "' is not a camera of this show");
      cuts.back().shot = *shot;
      named = true;
      continue;
    }
    if (line.starts_with("* COMMENT:")) {
      if (!in_event) fail("a comment before any event");
      std::string_view reason = line.substr(10);
      while (reason.starts_with(' ')) reason.remove_prefix(1);
      cuts.back().reason = std::string(reason);
      continue;
    }
    if (line.starts_with('*')) continue;
    const std::vector<std::string_view> words = words_of(line);
    if (in_event && !named) fail("the event before this one has no clip name");
    const bool is_dissolve = words.size() == 9 && words[2] == "V" && words[3] == "D";
    if (!is_dissolve && (words.size() != 8 || words[2] != "V" || words[3] != "C"))
      fail("not a video cut or dissolve event: '" + std::string(line) + "'");
    const size_t tc = is_dissolve ? 7 : 6;
    const long record_in = parse_timecode(words[tc], fps), record_out = parse_timecode(words[tc + 1], fps);
    if (record_in < 0 || record_out < 0) fail("a timecode is not HH:MM:SS:FF at " + std::to_string(fps) + " fps");
    if (!is_dissolve && record_out == record_in) continue;  // a dissolve's outgoing half: its D line follows
    long frames = 0;
    if (is_dissolve && (std::from_chars(words[4].data(), words[4].data() + words[4].size(), frames).ec != std::errc() || frames <= 0))
      fail("a dissolve's length is not a number of frames: '" + std::string(words[4]) + "'");
    cuts.push_back(Cut{double(record_in) / fps, Shot{}, "", double(frames) / fps});
    in_event = true;
    named = false;
    dissolve = is_dissolve;
  }
  if (in_event && !named)
    throw std::runtime_error("EDL: the last event has no clip name");
  return cuts;
}

}  // namespace mesen::broadcast
