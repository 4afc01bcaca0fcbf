#include "studio/show_file.hpp"

#include <cmath>
#include <initializer_list>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "cli/usage_error.hpp"
#include "mesen/net/messages.hpp"
#include "studio/address.hpp"

namespace mesen::app {
namespace {

// The bundled sets have 2 and 3 seats; a set of the show's own may have up to the session's most.
constexpr size_t kMaxBundledSeats = 3;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const toml::source_region& at, const std::string& what) const {
    throw cli::UsageError(fmt::format("{}:{}:{}: {}", file, at.begin.line, at.begin.column, what));
  }
  void only(const toml::table& t, std::initializer_list<std::string_view> keys, const char* where) const {
    for (const auto& [key, node] : t) {
      (void)node;
      bool known = false;
      for (const std::string_view k : keys) known = known || key.str() == k;
      if (!known) {
        std::string list;
        for (const std::string_view k : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", k);
        fail(key.source(), fmt::format("unknown key '{}' in {} (expected {})", key.str(), where, list));
      }
    }
  }
  std::optional<std::string> text(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_string()) fail(n->source(), fmt::format("'{}' must be text in quotes", key));
    return n->value<std::string>();
  }
  std::optional<double> number(const toml::table& t, std::string_view key, double low, double high) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    const std::optional<double> v = n->value<double>();
    if (!v || !std::isfinite(*v) || *v < low || *v > high)
      fail(n->source(), fmt::format("'{}' must be a number from {:g} to {:g}", key, low, high));
    return v;
  }
  // An audio table: the show's [audio] (a file optional: else the bundled one; channel k is seat k)
  // or a seat's own (its file needed, and a channel). File paths made whole by `relative`.
  template <typename Relative>
  SeatAudio audio(const toml::table& t, bool seat, const Relative& relative) const {
    if (seat) only(t, {"source", "file", "device", "channel"}, "a seat's audio");
    else only(t, {"source", "file", "device"}, "[audio]");
    SeatAudio out;
    const std::string source = text(t, "source").value_or("file");
    const auto file_name = text(t, "file");
    const auto device = text(t, "device");
    if (source == "file") {
      if (seat && !file_name) fail(t.source(), "source = \"file\" needs file = \"…\"");
      if (device) fail(t.get("device")->source(), "'device' is for source = \"interface\"");
      if (file_name) out.file = relative(*file_name);
    } else if (source == "interface") {
      if (file_name) fail(t.get("file")->source(), "'file' is for source = \"file\"");
      if (!device) fail(t.source(), "source = \"interface\" needs device = \"…\" (`mesen audio-devices` lists them)");
      out.source = SeatAudio::Source::interface;
      out.device = speech::CaptureDevice::from_text(*device);
    } else if (source == "participant" && seat) {
      // The performer's own mic, measured at their PC (`mesen participant --mic`): nothing else here.
      for (const char* key : {"file", "device", "channel"})
        if (const toml::node* n = t.get(key)) fail(n->source(), fmt::format("'{}' is the participant's (--mic), not the show's", key));
      out.source = SeatAudio::Source::participant;
    } else {
      fail(t.get("source")->source(), fmt::format("source '{}': expected file{}or interface", source, seat ? ", participant " : " "));
    }
    if (const auto channel = number(t, "channel", 0.0, 255.0)) {
      if (*channel != std::floor(*channel)) fail(t.get("channel")->source(), "'channel' must be a whole number");
      out.channel = int(*channel);
    }
    return out;
  }
  std::optional<bool> flag(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_boolean()) fail(n->source(), fmt::format("'{}' must be true or false", key));
    return n->value<bool>();
  }
};

}  // namespace

ShowFile default_show(int seats) {
  ShowFile show;
  const char* names[] = {"Host", "Guest", "Panelist"};
  for (int k = 0; k < seats; ++k) {
    ShowSeat seat;
    seat.name = k < 3 ? names[k] : fmt::format("Seat {}", char('A' + k));
    show.seats.push_back(std::move(seat));
  }
  return show;
}

ShowFile read_show_file(const std::filesystem::path& path) {
  const Reader r{path.string()};
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    const toml::source_region& at = e.source();
    if (at.begin.line == 0) throw cli::UsageError(fmt::format("{}: cannot read the show file ({})", path.string(), e.description()));
    r.fail(at, std::string(e.description()));
  }
  r.only(root, {"name", "rate_hz", "seed", "preset", "set", "audio", "seats", "director"}, "the show");
  ShowFile show = default_show();
  if (const auto name = r.text(root, "name")) {
    try {
      show.name = check_show_name("name", *name);
    } catch (const cli::UsageError& e) {
      r.fail(root.get("name")->source(), e.what());
    }
  }
  if (const auto rate = r.number(root, "rate_hz", 10.0, 500.0)) show.rate_hz = *rate;
  if (const auto seed = r.number(root, "seed", 0.0, 9e15)) {
    if (*seed != std::floor(*seed)) r.fail(root.get("seed")->source(), "'seed' must be a whole number");
    show.seed = std::uint64_t(*seed);
  }
  if (const auto preset = r.text(root, "preset")) {
    if (!gaze::preset_by_name(*preset)) r.fail(root.get("preset")->source(), fmt::format("preset '{}': expected paper or natural", *preset));
    show.preset = *preset;
  }
  const auto relative = [&](const std::string& file) { return (path.parent_path() / file).lexically_normal().string(); };
  if (const auto set = r.text(root, "set")) show.set = relative(*set);
  if (const toml::node* audio_node = root.get("audio")) {
    const toml::table* audio = audio_node->as_table();
    if (audio == nullptr) r.fail(audio_node->source(), "'audio' must be a table ([audio])");
    const SeatAudio all = r.audio(*audio, false, relative);
    if (all.source == SeatAudio::Source::file && !all.file.empty()) show.conversation = all.file;
    if (all.source == SeatAudio::Source::interface) show.mics = all.device;
  }
  if (const toml::node* seats_node = root.get("seats")) {
    const toml::array* seats = seats_node->as_array();
    if (seats == nullptr || !seats->is_array_of_tables()) r.fail(seats_node->source(), "'seats' must be tables ([[seats]])");
    if (seats->size() < 2 || seats->size() > size_t(net::kMaxSeats))
      r.fail(seats_node->source(), fmt::format("{} seats: a show has 2 to {}", seats->size(), net::kMaxSeats));
    if (show.set.empty() && seats->size() > kMaxBundledSeats)
      r.fail(seats_node->source(), fmt::format("{} seats: the bundled sets have 2 or 3; give set = \"…\" with a set of {} seats",
                                               seats->size(), seats->size()));
    show.seats = default_show(int(seats->size())).seats;
    for (size_t k = 0; k < seats->size(); ++k) {
      const toml::table& t = *(*seats)[k].as_table();
      r.only(t, {"name", "avatar", "audio", "preset", "head", "blend", "alpha", "beta", "sigma", "host"}, "[[seats]]");
      if (const auto preset = r.text(t, "preset")) {
        if (!gaze::preset_by_name(*preset))
          r.fail(t.get("preset")->source(), fmt::format("preset '{}': expected paper or natural", *preset));
        show.seats[k].preset = *preset;
      }
      if (const toml::node* audio_node = t.get("audio")) {
        const toml::table* audio = audio_node->as_table();
        if (audio == nullptr) r.fail(audio_node->source(), "a seat's 'audio' must be a table: { source = \"file\", file = \"…\" }");
        show.seats[k].audio = r.audio(*audio, true, relative);
      }
      ShowSeat& seat = show.seats[k];
      seat.name = r.text(t, "name").value_or(seat.name);
      if (const auto avatar = r.text(t, "avatar")) seat.avatar = relative(*avatar);
      if (const auto head = r.text(t, "head")) {
        const std::optional<show::HeadMode> mode = show::head_mode_from_name(*head);
        if (!mode) r.fail(t.get("head")->source(), fmt::format("head '{}': expected model, hmd or blend", *head));
        seat.head_mode = *mode;
      }
      seat.blend_weight = r.number(t, "blend", 0.0, 1.0).value_or(seat.blend_weight);
      if (seat.avatar.empty() && k >= kMaxBundledSeats)
        r.fail(t.source(), fmt::format("seat {} needs avatar = \"…\" (the bundled avatars are for three seats)", k + 1));
      if (seat.name.empty() || seat.name.size() > 32) r.fail(t.source(), "a seat's name must be 1 to 32 characters");
      seat.personality.alpha = r.number(t, "alpha", 0.0, 1.5).value_or(seat.personality.alpha);
      seat.personality.beta = r.number(t, "beta", 0.0, 1.5).value_or(seat.personality.beta);
      const double sigma = r.number(t, "sigma", 0.0, 0.5).value_or(seat.personality.sigma_alpha);
      seat.personality.sigma_alpha = seat.personality.sigma_beta = sigma;
      seat.personality.is_host = r.flag(t, "host").value_or(seat.personality.is_host);
    }
  }
  if (const toml::node* director_node = root.get("director")) {
    const toml::table* t = director_node->as_table();
    if (t == nullptr) r.fail(director_node->source(), "'director' must be a table ([director])");
    r.only(*t, {"min_shot_s", "turn_before_cut_s", "backchannel_s", "overlap_to_group_s", "quiet_to_group_s", "max_shot_s",
                "reaction_after_s", "reaction_chance", "wide_every_s", "dissolve_s"},
           "[director]");
    broadcast::DirectorRules& d = show.director;
    d.min_shot_s = r.number(*t, "min_shot_s", 0.1, 600.0).value_or(d.min_shot_s);
    d.turn_before_cut_s = r.number(*t, "turn_before_cut_s", 0.0, 60.0).value_or(d.turn_before_cut_s);
    d.backchannel_s = r.number(*t, "backchannel_s", 0.0, 60.0).value_or(d.backchannel_s);
    d.overlap_to_group_s = r.number(*t, "overlap_to_group_s", 0.0, 600.0).value_or(d.overlap_to_group_s);
    d.quiet_to_group_s = r.number(*t, "quiet_to_group_s", 0.0, 600.0).value_or(d.quiet_to_group_s);
    d.max_shot_s = r.number(*t, "max_shot_s", 0.2, 3600.0).value_or(d.max_shot_s);
    d.reaction_after_s = r.number(*t, "reaction_after_s", 0.1, 3600.0).value_or(d.reaction_after_s);
    d.reaction_chance = r.number(*t, "reaction_chance", 0.0, 1.0).value_or(d.reaction_chance);
    d.wide_every_s = r.number(*t, "wide_every_s", 1.0, 36000.0).value_or(d.wide_every_s);
    d.dissolve_s = r.number(*t, "dissolve_s", 0.0, 60.0).value_or(d.dissolve_s);
    d.seed = show.seed;
    try {
      broadcast::check_rules(d);
    } catch (const std::invalid_argument& e) {
      r.fail(t->source(), e.what());
    }
  }
  show.director.seed = show.seed;
  return show;
}

}  // namespace mesen::app
