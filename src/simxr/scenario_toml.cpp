// The scenario file (TOML, read with toml++): every key checked for name, type and range, so a
// typo or a bad value is an error naming the file, the line and what is wrong, never a surprise.
// The schema is in docs/simxr.md and `mesen sim-runtime --help`.
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "pose_trace.hpp"
#include "scenario.hpp"
#include "scenario_impl.hpp"

namespace mesen::simxr {
namespace {

constexpr double deg_to_rad = std::numbers::pi / 180.0;
constexpr double default_press_s = 0.2;

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (const auto name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

bool contains(const std::vector<std::string_view>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// "a string", "an integer": the node's TOML type for messages.
std::string type_name(const toml::node& n) {
  std::ostringstream out;
  out << n.type();
  const std::string name = out.str();
  const bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

// Reads one scenario file into a Scenario, stopping at the first problem (error_ says where).
class Reader {
 public:
  Reader(std::string path, std::string& error) : path_(std::move(path)), error_(error) {}

  bool read(const toml::table& root, Scenario& s, Scenario::Impl& impl);

 private:
  bool fail(const toml::source_region& at, const std::string& what) {
    error_ = path_ + ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column) + ": " + what;
    return false;
  }

  // Every key of t is one of allowed; name is the table's dotted name in messages.
  bool check_keys(const toml::table& t, const std::string& name, const std::vector<std::string_view>& allowed) {
    for (auto&& [key, node] : t) {
      if (contains(allowed, key.str())) continue;
      return fail(key.source(), "unknown key '" + std::string(key.str()) + "' in " + name + " (known keys: " +
                                    join(allowed) + ")");
    }
    return true;
  }

  const toml::table* table(const toml::node* n, const std::string& name) {
    if (n == nullptr) return nullptr;
    if (const toml::table* t = n->as_table()) return t;
    fail(n->source(), name + " must be a table, not " + type_name(*n));
    return nullptr;
  }

  // Optional members: absent leaves out as it is; a wrong type or range is an error.
  bool number(const toml::table& t, std::string_view key, const std::string& name, double lo, double hi,
              double& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    const std::string full = name + "." + std::string(key);
    if (!n->is_number()) return fail(n->source(), full + " must be a number, not " + type_name(*n));
    const double v = n->value<double>().value_or(0.0);
    if (!(v >= lo && v <= hi))
      return fail(n->source(), full + " = " + number_text(v) + " is out of range (" + number_text(lo) + " to " +
                                   number_text(hi) + ")");
    out = v;
    return true;
  }

  bool integer(const toml::table& t, std::string_view key, const std::string& name, int64_t lo, int64_t hi,
               int64_t& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    const std::string full = name + "." + std::string(key);
    if (!n->is_integer()) return fail(n->source(), full + " must be a whole number, not " + type_name(*n));
    const int64_t v = n->value<int64_t>().value_or(0);
    if (v < lo || v > hi)
      return fail(n->source(), full + " = " + std::to_string(v) + " is out of range (" + std::to_string(lo) +
                                   " to " + std::to_string(hi) + ")");
    out = v;
    return true;
  }

  bool text(const toml::table& t, std::string_view key, const std::string& name, std::string& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    const std::string full = name + "." + std::string(key);
    if (!n->is_string()) return fail(n->source(), full + " must be a string, not " + type_name(*n));
    out = n->value<std::string>().value_or("");
    if (out.empty()) return fail(n->source(), full + " must not be empty");
    return true;
  }

  bool one_of(const toml::table& t, std::string_view key, const std::string& name,
              const std::vector<std::string_view>& choices, std::string& out) {
    if (!text(t, key, name, out)) return false;
    const toml::node* n = t.get(key);
    if (n == nullptr || contains(choices, out)) return true;
    return fail(n->source(), name + "." + std::string(key) + " = \"" + out + "\" is not one of " + join(choices));
  }

  bool flag(const toml::table& t, std::string_view key, const std::string& name, bool& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    if (!n->is_boolean())
      return fail(n->source(), name + "." + std::string(key) + " must be true or false, not " + type_name(*n));
    out = n->value<bool>().value_or(false);
    return true;
  }

  bool required(const toml::table& t, std::string_view key, const std::string& name) {
    if (t.get(key) != nullptr) return true;
    return fail(t.source(), name + " needs " + std::string(key));
  }

  bool position(const toml::table& t, std::string_view key, const std::string& name, Vec3& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return true;
    const std::string full = name + "." + std::string(key);
    const toml::array* a = n->as_array();
    bool ok = a != nullptr && a->size() == 3;
    double v[3] = {};
    for (size_t i = 0; ok && i < 3; ++i) {
      ok = (*a)[i].is_number();
      v[i] = (*a)[i].value<double>().value_or(0.0);
      ok = ok && std::fabs(v[i]) <= 100.0;
    }
    if (!ok) return fail(n->source(), full + " must be [x, y, z] in metres (3 numbers, each within ±100)");
    out = {v[0], v[1], v[2]};
    return true;
  }

  // yaw_deg, pitch_deg, roll_deg (each optional, 0 by default) as an orientation.
  bool angles(const toml::table& t, const std::string& name, Quat& out) {
    double yaw = 0.0, pitch = 0.0, roll = 0.0;
    if (!number(t, "yaw_deg", name, -360.0, 360.0, yaw) || !number(t, "pitch_deg", name, -90.0, 90.0, pitch) ||
        !number(t, "roll_deg", name, -180.0, 180.0, roll))
      return false;
    if (t.get("yaw_deg") || t.get("pitch_deg") || t.get("roll_deg"))
      out = from_yaw_pitch_roll(yaw * deg_to_rad, pitch * deg_to_rad, roll * deg_to_rad);
    return true;
  }

  bool read_display(const toml::table& root, Scenario& s);
  bool read_session(const toml::table& root, Scenario& s, Scenario::Impl& impl);
  bool read_capture(const toml::table& root, Scenario& s);
  bool read_tracker_list(const toml::table& root, Scenario& s, std::vector<const toml::table*>& tables);
  bool read_motion(const toml::table& t, const std::string& name, const std::string& device,
                   const std::vector<std::string_view>& extra_keys, Motion& motion);
  bool read_keyframes(const toml::node& n, const std::string& name, std::vector<Keyframe>& keys);
  bool read_trace(const toml::node& n, const std::string& name, const std::string& device,
                  std::vector<Keyframe>& keys);
  bool read_events(const toml::table& root, Scenario::Impl& impl);

  std::string path_;
  std::string& error_;
  uint64_t seed_ = 0;
  std::vector<std::string> devices_;                    // every device this scenario has
  std::map<std::string, PoseTrace> traces_;             // by resolved path, each file read once
};

bool Reader::read(const toml::table& root, Scenario& s, Scenario::Impl& impl) {
  if (!check_keys(root, "the scenario", {"description", "seat", "clock", "seed", "eye_gaze", "display", "session",
                                          "capture", "devices", "trackers", "events"}))
    return false;
  std::string ignored;
  if (!text(root, "description", "scenario", ignored)) return false;
  if (!text(root, "seat", "scenario", s.seat)) return false;
  if (const toml::node* n = root.get("seat"); n != nullptr) {
    const bool ok = s.seat.size() <= 32 && std::all_of(s.seat.begin(), s.seat.end(), [](char c) {
                      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                    });
    if (!ok) return fail(n->source(), "seat = \"" + s.seat + "\" must be a short name of a-z, 0-9 and _ (\"a\", \"b\")");
  }
  std::string clock;
  if (!one_of(root, "clock", "scenario", {"virtual", "real"}, clock)) return false;
  if (clock == "real") s.clock = Clock::real_time;
  int64_t seed = 0;
  if (!integer(root, "seed", "scenario", 0, INT64_MAX, seed)) return false;
  s.seed = seed_ = static_cast<uint64_t>(seed);
  if (!flag(root, "eye_gaze", "scenario", s.eye_gaze)) return false;
  if (!read_display(root, s) || !read_session(root, s, impl) || !read_capture(root, s)) return false;

  std::vector<const toml::table*> tracker_tables;
  if (!read_tracker_list(root, s, tracker_tables)) return false;
  devices_ = {"hmd", "left_controller", "right_controller"};
  for (const auto& tracker : s.trackers) devices_.push_back(tracker.role);

  // Each device starts from its default pose; a tracker role without a default at the origin.
  const auto defaults = default_motions();
  for (const auto& device : devices_) {
    const auto it = defaults.find(device);
    impl.motions[device] = it != defaults.end() ? it->second : Motion{};
  }
  const toml::table* devices = table(root.get("devices"), "devices");
  if (devices == nullptr && !error_.empty()) return false;
  if (devices != nullptr) {
    // "eyes": the gaze (XR_EXT_eye_gaze_interaction) in the head's frame.
    if (!check_keys(*devices, "[devices]", {"hmd", "left_controller", "right_controller", "eyes"})) return false;
    for (auto&& [key, node] : *devices) {
      const std::string name = "devices." + std::string(key.str());
      const toml::table* t = table(&node, name);
      if (t == nullptr || !read_motion(*t, name, std::string(key.str()), {}, impl.motions[std::string(key.str())]))
        return false;
    }
  }
  for (size_t i = 0; i < tracker_tables.size(); ++i) {
    const std::string& role = s.trackers[i].role;
    if (!read_motion(*tracker_tables[i], "trackers[" + std::to_string(i) + "]", role, {"role", "serial"},
                     impl.motions[role]))
      return false;
  }
  return read_events(root, impl);
}

bool Reader::read_display(const toml::table& root, Scenario& s) {
  const toml::table* t = table(root.get("display"), "display");
  if (t == nullptr) return error_.empty();
  if (!check_keys(*t, "[display]", {"rate_hz", "eye_width_px", "eye_height_px"})) return false;
  // The runtime's largest swapchain image is 4096 on a side (runtime.hpp max_image_side_px).
  int64_t width = s.eye_width_px, height = s.eye_height_px;
  if (!number(*t, "rate_hz", "display", 10.0, 500.0, s.display_rate_hz) ||
      !integer(*t, "eye_width_px", "display", 16, 4096, width) ||
      !integer(*t, "eye_height_px", "display", 16, 4096, height))
    return false;
  s.eye_width_px = static_cast<uint32_t>(width);
  s.eye_height_px = static_cast<uint32_t>(height);
  return true;
}

bool Reader::read_session(const toml::table& root, Scenario& s, Scenario::Impl& impl) {
  const toml::table* t = table(root.get("session"), "session");
  if (t == nullptr) return error_.empty();
  if (!check_keys(*t, "[session]", {"stop_after_frames", "lose_at_s", "visibility_mask_change_at_s", "recenter_at_s"}))
    return false;
  double lose_at_s = -1.0;
  double mask_change_at_s = -1.0;
  double recenter_at_s = -1.0;
  if (!integer(*t, "stop_after_frames", "session", 1, 1'000'000'000, s.stop_after_frames) ||
      !number(*t, "lose_at_s", "session", 0.0, 1e6, lose_at_s) ||
      !number(*t, "visibility_mask_change_at_s", "session", 0.0, 1e6, mask_change_at_s) ||
      !number(*t, "recenter_at_s", "session", 0.0, 1e6, recenter_at_s))
    return false;
  if (t->get("recenter_at_s") != nullptr) s.recenter_at_s = recenter_at_s;
  if (t->get("lose_at_s") != nullptr) impl.session_loss_at_s = lose_at_s;
  if (t->get("visibility_mask_change_at_s") != nullptr) s.visibility_mask_change_at_s = mask_change_at_s;
  return true;
}

bool Reader::read_capture(const toml::table& root, Scenario& s) {
  const toml::table* t = table(root.get("capture"), "capture");
  if (t == nullptr) return error_.empty();
  if (!check_keys(*t, "[capture]", {"every_frames", "dir"})) return false;
  return integer(*t, "every_frames", "capture", 1, 1'000'000, s.capture_every_frames) &&
         text(*t, "dir", "capture", s.capture_dir);
}

bool Reader::read_tracker_list(const toml::table& root, Scenario& s, std::vector<const toml::table*>& tables) {
  const toml::node* n = root.get("trackers");
  if (n == nullptr) return true;  // the default chest tracker
  const toml::array* list = n->as_array();
  if (list == nullptr) return fail(n->source(), "trackers must be an array of tables ([[trackers]])");
  s.trackers.clear();
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string name = "trackers[" + std::to_string(i) + "]";
    const toml::table* t = table(list->get(i), name);
    if (t == nullptr) return false;
    TrackerSpec spec;
    if (!required(*t, "role", name) || !one_of(*t, "role", name, Scenario::tracker_roles(), spec.role)) return false;
    spec.serial = "MESEN-TRK-";
    for (const char c : spec.role) spec.serial += c == '_' ? '-' : static_cast<char>(c - 'a' + 'A');
    if (!text(*t, "serial", name, spec.serial)) return false;
    const bool serial_ok = std::all_of(spec.serial.begin(), spec.serial.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
             c == '.';
    });
    if (!serial_ok) return fail(t->get("serial")->source(), name + ".serial may hold only letters, digits, - _ and .");
    for (const auto& other : s.trackers) {
      if (other.role == spec.role) return fail(t->source(), name + ": a second tracker with role '" + spec.role + "'");
      if (other.serial == spec.serial)
        return fail(t->source(), name + ": serial '" + spec.serial + "' is already the " + other.role + " tracker's");
    }
    s.trackers.push_back(spec);
    tables.push_back(t);
  }
  return true;
}

bool Reader::read_motion(const toml::table& t, const std::string& name, const std::string& device,
                         const std::vector<std::string_view>& extra_keys, Motion& motion) {
  static const std::map<std::string, std::vector<std::string_view>> keys_of = {
      {"still", {"position", "yaw_deg", "pitch_deg", "roll_deg"}},
      {"idle", {"position", "yaw_deg", "pitch_deg", "roll_deg", "sway_mm", "breath_hz", "turn_deg"}},
      {"keyframes", {"keyframes"}},
      {"trace", {"trace"}},
  };
  std::string kind = "still";
  if (!one_of(t, "motion", name, {"still", "idle", "keyframes", "trace"}, kind)) return false;
  std::vector<std::string_view> allowed = extra_keys;
  allowed.push_back("motion");
  for (const auto key : keys_of.at(kind)) allowed.push_back(key);
  for (auto&& [key, node] : t) {
    if (contains(allowed, key.str())) continue;
    for (const auto& [other, keys] : keys_of) {
      if (contains(keys, key.str()))
        return fail(key.source(), name + "." + std::string(key.str()) + " belongs to motion = \"" + other +
                                      "\", but " + name + " has motion = \"" + kind + "\"");
    }
    return fail(key.source(),
                "unknown key '" + std::string(key.str()) + "' in " + name + " (known keys: " + join(allowed) + ")");
  }
  if (kind == "still" || kind == "idle") {
    motion.kind = kind == "idle" ? Motion::Kind::idle : Motion::Kind::still;
    if (!position(t, "position", name, motion.base.position) || !angles(t, name, motion.base.orientation))
      return false;
    if (kind == "idle") {
      double sway_mm = motion.idle.sway_m * 1000.0;
      double turn_deg = motion.idle.turn_rad / deg_to_rad;
      if (!number(t, "sway_mm", name, 0.0, 50.0, sway_mm) ||
          !number(t, "breath_hz", name, 0.05, 2.0, motion.idle.breath_hz) ||
          !number(t, "turn_deg", name, 0.0, 30.0, turn_deg))
        return false;
      motion.idle.sway_m = sway_mm / 1000.0;
      motion.idle.turn_rad = turn_deg * deg_to_rad;
      motion.idle.phase_rad = idle_phases(seed_, device);
    }
    return true;
  }
  motion.kind = Motion::Kind::keyframes;
  motion.keyframes.clear();
  const std::string key = kind == "keyframes" ? "keyframes" : "trace";
  if (!required(t, key, name)) return false;
  return kind == "keyframes" ? read_keyframes(*t.get(key), name + ".keyframes", motion.keyframes)
                             : read_trace(*t.get(key), name + ".trace", device, motion.keyframes);
}

bool Reader::read_keyframes(const toml::node& n, const std::string& name, std::vector<Keyframe>& keys) {
  const toml::array* list = n.as_array();
  if (list == nullptr || list->empty())
    return fail(n.source(), name + " must be a non-empty array of {t_s = …, position = [x, y, z], yaw_deg = …}");
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string item = name + "[" + std::to_string(i) + "]";
    const toml::table* t = table(list->get(i), item);
    if (t == nullptr) return false;
    if (!check_keys(*t, item, {"t_s", "position", "yaw_deg", "pitch_deg", "roll_deg"})) return false;
    Keyframe k;
    if (!required(*t, "t_s", item) || !required(*t, "position", item) ||
        !number(*t, "t_s", item, -1e6, 1e6, k.t_s) || !position(*t, "position", item, k.pose.position) ||
        !angles(*t, item, k.pose.orientation))
      return false;
    if (!keys.empty() && k.t_s <= keys.back().t_s)
      return fail(t->get("t_s")->source(), item + ".t_s = " + number_text(k.t_s) +
                                               " is not after the keyframe before it (" +
                                               number_text(keys.back().t_s) + "): times must increase");
    keys.push_back(k);
  }
  return true;
}

bool Reader::read_trace(const toml::node& n, const std::string& name, const std::string& device,
                        std::vector<Keyframe>& keys) {
  if (!n.is_string()) return fail(n.source(), name + " must be the CSV file's name, not " + type_name(n));
  const std::string file = n.value<std::string>().value_or("");
  // Relative to the scenario file, so a scenario and its traces move together.
  std::filesystem::path resolved(file);
  if (resolved.is_relative()) resolved = std::filesystem::path(path_).parent_path() / resolved;
  auto cached = traces_.find(resolved.string());
  if (cached == traces_.end()) {
    std::string trace_error;
    auto trace = read_pose_trace(resolved.string(), devices_, trace_error);
    if (!trace) return fail(n.source(), name + ": " + trace_error);
    cached = traces_.emplace(resolved.string(), std::move(*trace)).first;
  }
  const auto rows = cached->second.by_device.find(device);
  if (rows == cached->second.by_device.end())
    return fail(n.source(), name + ": '" + resolved.string() + "' has no rows for device '" + device + "'");
  keys = rows->second;
  return true;
}

bool Reader::read_events(const toml::table& root, Scenario::Impl& impl) {
  const toml::node* n = root.get("events");
  if (n == nullptr) return true;
  const toml::array* list = n->as_array();
  if (list == nullptr) return fail(n->source(), "events must be an array of tables ([[events]])");
  struct Change {
    ConnectionChange change;
    const toml::table* at;
    std::string name;
  };
  std::map<std::string, std::vector<Change>> changes;
  std::vector<std::string> inputs_ok = {"left_controller", "right_controller"};
  for (size_t i = 3; i < devices_.size(); ++i) inputs_ok.push_back(devices_[i]);  // the trackers
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string name = "events[" + std::to_string(i) + "]";
    const toml::table* t = table(list->get(i), name);
    if (t == nullptr) return false;
    std::string kind, device;
    double t_s = 0.0;
    if (!required(*t, "t_s", name) || !required(*t, "kind", name) || !required(*t, "device", name) ||
        !number(*t, "t_s", name, 0.0, 1e6, t_s) ||
        !one_of(*t, "kind", name, {"press", "value", "disconnect", "reconnect"}, kind) ||
        !text(*t, "device", name, device))
      return false;
    const toml::source_region& device_at = t->get("device")->source();
    if (std::find(inputs_ok.begin(), inputs_ok.end(), device) == inputs_ok.end()) {
      std::string known;
      for (const auto& d : inputs_ok) known += (known.empty() ? "" : ", ") + d;
      if (device == "hmd")
        return fail(device_at, name + ": the hmd has no buttons and does not disconnect (the devices here: " +
                                   known + "; [session] lose_at_s loses the session)");
      return fail(device_at, name + ".device '" + device + "' is not a device of this scenario (" + known +
                                 (contains(Scenario::tracker_roles(), device) ? "; declare it under [[trackers]])"
                                                                              : ")"));
    }
    if (kind == "disconnect" || kind == "reconnect") {
      if (!check_keys(*t, name + " (" + kind + ")", {"t_s", "kind", "device"})) return false;
      changes[device].push_back({{t_s, kind == "reconnect"}, t, name});
      continue;
    }
    const bool press = kind == "press";
    std::vector<std::string_view> keys = {"t_s", "kind", "device", "component", "duration_s"};
    if (!press) keys.push_back("value");
    if (!check_keys(*t, name + " (" + kind + ")", keys)) return false;
    InputWindow w;
    w.device = device;
    double duration_s = default_press_s;
    const auto& components = press ? Scenario::button_components() : Scenario::analog_components();
    if (!required(*t, "component", name) || !one_of(*t, "component", name, components, w.component) ||
        !number(*t, "duration_s", name, 1e-3, 1e6, duration_s))
      return false;
    w.start_s = t_s;
    w.end_s = t_s + duration_s;
    if (!press) {
      const double lo = w.component == "trigger/value" ? 0.0 : -1.0;
      double value = 0.0;
      if (!required(*t, "value", name) || !number(*t, "value", name, lo, 1.0, value)) return false;
      w.value = static_cast<float>(value);
    }
    impl.inputs.push_back(w);
    // What the hardware does with it: a pulled trigger reads full, a clicked trackpad is touched.
    if (w.component == "trigger/click") impl.inputs.push_back({w.device, "trigger/value", w.start_s, w.end_s, 1.0f});
    if (w.component == "trackpad/click") impl.inputs.push_back({w.device, "trackpad/touch", w.start_s, w.end_s, 1.0f});
  }
  std::stable_sort(impl.inputs.begin(), impl.inputs.end(),
                   [](const InputWindow& a, const InputWindow& b) { return a.start_s < b.start_s; });
  // Per device: disconnect first, then alternating, one change at a time.
  for (auto& [device, list_of] : changes) {
    std::stable_sort(list_of.begin(), list_of.end(),
                     [](const Change& a, const Change& b) { return a.change.t_s < b.change.t_s; });
    bool connected = true;
    double previous_s = -1.0;
    for (const Change& c : list_of) {
      if (c.change.t_s == previous_s)
        return fail(c.at->source(), c.name + ": a second connection event for '" + device + "' at " +
                                        number_text(c.change.t_s) + " s");
      if (c.change.connected == connected)
        return fail(c.at->source(), c.name + ": " + (connected ? "reconnect" : "disconnect") + " of '" + device +
                                        "' at " + number_text(c.change.t_s) + " s, but it is " +
                                        (connected ? "connected" : "disconnected") + " then");
      connected = c.change.connected;
      previous_s = c.change.t_s;
      impl.connections[device].push_back(c.change);
    }
  }
  return true;
}

}  // namespace

std::optional<Scenario> Scenario::parse(std::string_view toml_text, const std::string& path, std::string& error) {
  error.clear();
  try {
    const toml::table root = toml::parse(toml_text, path);
    Scenario s = defaults();
    s.source = path;
    auto impl = std::make_shared<Impl>();
    Reader reader(path, error);
    if (!reader.read(root, s, *impl)) return std::nullopt;
    s.impl_ = std::move(impl);
    return s;
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    error = path + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " +
            std::string(e.description()) + " (not valid TOML)";
  } catch (const std::exception& e) {
    error = path + ": " + e.what();
  }
  return std::nullopt;
}

}  // namespace mesen::simxr
