// The CSV pose trace reader (see pose_trace.hpp): every row checked, every error with its line.
#include "pose_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mesen::simxr {
namespace {

constexpr std::string_view header = "t_s,device,px,py,pz,qx,qy,qz,qw";
constexpr size_t column_count = 9;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const size_t comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size() && !text.empty() && std::isfinite(value);
}

std::string header_without_spaces(std::string_view line) {
  std::string out;
  for (const char c : line)
    if (c != ' ' && c != '\t' && c != '\r') out += c;
  return out;
}

}  // namespace

std::optional<PoseTrace> parse_pose_trace(std::string_view text, const std::string& path,
                                          const std::vector<std::string>& known, std::string& error) {
  static constexpr const char* names[column_count] = {"t_s", "device", "px", "py", "pz", "qx", "qy", "qz", "qw"};
  PoseTrace trace;
  bool header_seen = false;
  size_t line_number = 0;
  auto fail = [&](const std::string& what) {
    error = path + ":" + std::to_string(line_number) + ": " + what;
    return std::nullopt;
  };
  while (!text.empty()) {
    const size_t newline = text.find('\n');
    const std::string_view line = trim(text.substr(0, newline));
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    if (!header_seen) {
      if (header_without_spaces(line) != header)
        return fail("the header must be '" + std::string(header) + "', not '" + std::string(line) + "'");
      header_seen = true;
      continue;
    }
    const auto fields = split(line);
    if (fields.size() != column_count)
      return fail(std::to_string(fields.size()) + " fields, but a row has " + std::to_string(column_count) + " (" +
                  std::string(header) + ")");
    double v[column_count] = {};
    for (size_t i = 0; i < column_count; ++i) {
      if (i == 1) continue;
      if (!parse_number(fields[i], v[i]))
        return fail(std::string(names[i]) + " '" + std::string(fields[i]) + "' is not a finite number");
    }
    const std::string_view device = fields[1];
    if (std::find(known.begin(), known.end(), device) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      return fail("unknown device '" + std::string(device) + "' (this scenario has " + list + ")");
    }
    const Quat q{v[5], v[6], v[7], v[8]};
    if (std::fabs(norm(q) - 1.0) > 1e-3) {
      std::ostringstream msg;
      msg << "orientation (qx, qy, qz, qw) has length " << norm(q) << ", not 1 (a unit quaternion is needed)";
      return fail(msg.str());
    }
    auto& keys = trace.by_device[std::string(device)];
    if (!keys.empty() && v[0] <= keys.back().t_s) {
      std::ostringstream msg;
      msg << "t_s " << v[0] << " for '" << device << "' is not after its previous row (" << keys.back().t_s
          << "): times must increase";
      return fail(msg.str());
    }
    keys.push_back({v[0], {{v[2], v[3], v[4]}, normalized(q)}});
  }
  if (!header_seen) {
    error = path + ": empty trace (the first line must be '" + std::string(header) + "')";
    return std::nullopt;
  }
  return trace;
}

std::optional<PoseTrace> read_pose_trace(const std::string& path, const std::vector<std::string>& known,
                                         std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the pose trace (missing file?)";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_pose_trace(text.str(), path, known, error);
}

}  // namespace mesen::simxr
