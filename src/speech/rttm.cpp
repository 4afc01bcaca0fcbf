// Reading and writing RTTM speech labels, with errors that name the file and line.
#include "mesen/speech/rttm.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace mesen::speech {
namespace {

constexpr int kMaxSeats = 64;

bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

// seat<k> → k, else -1.
int seat_index_of(const std::string& name) {
  if (name.size() < 5 || name.compare(0, 4, "seat") != 0) return -1;
  int k = 0;
  const char* end = name.data() + name.size();
  auto [ptr, ec] = std::from_chars(name.data() + 4, end, k);
  return ec == std::errc() && ptr == end && k >= 0 && k < kMaxSeats ? k : -1;
}

}  // namespace

VoiceActivity parse_rttm(std::istream& in, const std::string& where) {
  std::map<std::string, std::vector<Interval>> by_name;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string word; fields >> word;) f.push_back(word);
    if (f.empty() || f[0].starts_with("#") || f[0].starts_with(";;")) continue;
    if (f[0] != "SPEAKER") continue;  // other RTTM types (LEXEME, …) carry no speech turns
    if (f.size() < 8)
      throw RttmError(fmt::format("labels file '{}', line {}: a SPEAKER line needs at least 8 "
                                  "fields (type file channel start duration NA NA name), found {}",
                                  where, line_no, f.size()));
    double start_s = 0.0;
    double duration_s = 0.0;
    if (!parse_number(f[3], start_s) || start_s < 0.0)
      throw RttmError(fmt::format("labels file '{}', line {}: start '{}' is not a time in "
                                  "seconds (a number ≥ 0)", where, line_no, f[3]));
    if (!parse_number(f[4], duration_s) || duration_s < 0.0)
      throw RttmError(fmt::format("labels file '{}', line {}: duration '{}' is not a length in "
                                  "seconds (a number ≥ 0)", where, line_no, f[4]));
    if (start_s + duration_s > 1e7)
      throw RttmError(fmt::format("labels file '{}', line {}: a turn ending at {} s is past any "
                                  "plausible recording (over 115 days)", where, line_no, start_s + duration_s));
    by_name[f[7]].push_back({start_s, start_s + duration_s});
  }
  if (in.bad())
    throw RttmError(fmt::format("labels file '{}': read error after line {}", where, line_no));
  if (by_name.empty())
    throw RttmError(fmt::format("labels file '{}': no SPEAKER lines (is it an RTTM file?)", where));
  if (static_cast<int>(by_name.size()) > kMaxSeats)
    throw RttmError(fmt::format("labels file '{}': {} speakers; mesen seats at most {}", where,
                                by_name.size(), kMaxSeats));

  VoiceActivity activity;
  const bool all_seat_names = std::all_of(by_name.begin(), by_name.end(),
                                          [](const auto& kv) { return seat_index_of(kv.first) >= 0; });
  int seats = static_cast<int>(by_name.size());
  if (all_seat_names)
    for (const auto& kv : by_name) seats = std::max(seats, seat_index_of(kv.first) + 1);
  activity.per_seat.resize(seats);
  activity.seat_names.resize(seats);
  int next = 0;
  for (auto& [name, intervals] : by_name) {  // std::map: sorted by name
    const int seat = all_seat_names ? seat_index_of(name) : next++;
    activity.seat_names[seat] = name;
    activity.per_seat[seat] = std::move(intervals);
  }
  for (int k = 0; k < seats; ++k) {
    if (activity.seat_names[k].empty()) activity.seat_names[k] = fmt::format("seat{}", k);
    normalise(activity.per_seat[k]);
    if (!activity.per_seat[k].empty())
      activity.length_s = std::max(activity.length_s, activity.per_seat[k].back().end_s);
  }
  return activity;
}

VoiceActivity read_rttm(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw RttmError(fmt::format("labels file '{}': cannot open it (does it exist and is it "
                                "readable?)", path));
  return parse_rttm(in, path);
}

std::vector<std::string> rttm_file_ids(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> ids;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string type, id;
    if (!(fields >> type >> id) || type != "SPEAKER") continue;
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  return ids;
}

void write_rttm(std::ostream& out, const VoiceActivity& activity, const std::string& file_id) {
  for (int k = 0; k < activity.seats(); ++k)
    for (const Interval& i : activity.per_seat[k])
      out << fmt::format("SPEAKER {} 1 {:.3f} {:.3f} <NA> <NA> {} <NA> <NA>\n", file_id, i.start_s,
                         i.length_s(), activity.seat_names[k]);
}

}  // namespace mesen::speech
