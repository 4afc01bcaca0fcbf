#include "demo/demo_run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "demo/child_process.hpp"
#include "demo/demo_conversation.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

std::atomic<bool> demo_stop{false};
extern "C" void on_demo_stop(int) { demo_stop = true; }

char seat_letter(int seat) { return static_cast<char>('a' + seat); }

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last line of text that starts with prefix, or empty.
std::string last_line_starting(const std::string& text, const std::string& prefix) {
  std::string found, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) found = line;
  return found;
}

// The numbers of a line the studio or a participant printed ("studio: 600 ticks, 1200 …").
uint64_t number_before(const std::string& line, const std::string& words) {
  std::smatch m;
  if (std::regex_search(line, m, std::regex("([0-9]+) " + words))) return std::stoull(m[1]);
  return 0;
}

// Our own frames from an earlier run go; anything else in the folder is the user's and stays.
void clear_frames(const std::filesystem::path& dir, const std::string& prefix) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw cli::UsageError(fmt::format("--out: cannot make {}: {}", dir.string(), ec.message()));
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.path().extension() == ".png") std::filesystem::remove(entry.path(), ec);
  }
}

size_t count_frames(const std::filesystem::path& dir, const std::string& prefix) {
  size_t n = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    n += entry.path().filename().string().rfind(prefix, 0) == 0 && entry.path().extension() == ".png" ? 1 : 0;
  return n;
}

// The studio's port, from its first line ("studio: show 'demo' with 2 seats on 127.0.0.1:40123").
std::optional<int> studio_port(const std::filesystem::path& log) {
  std::smatch m;
  const std::string text = read_file(log);
  if (std::regex_search(text, m, std::regex("seats on [^ ]+:([0-9]+)"))) return std::stoi(m[1]);
  return std::nullopt;
}

}  // namespace

void run_demo(const DemoOptions& o) {
  if (o.seats != 2 && o.seats != 3)
    throw cli::UsageError(fmt::format("--seats {}: the demo seats 2 or 3 (the bundled sets have two and three seats)", o.seats));
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  clear_frames(out / "program", "program_");
  for (int k = 0; k < o.seats; ++k) clear_frames(out / fmt::format("seat_{}", seat_letter(k)), "frame_");
  const std::string exe = own_executable().string();
  const std::string rate = fmt::format("{:g}", o.headset_rate_hz);
  const auto frames = uint64_t(std::ceil(o.seconds * o.headset_rate_hz - 1e-9));
  const auto capture_every = std::max<int64_t>(1, std::llround(o.frames_every_s * o.headset_rate_hz));

  fmt::print("demo: {:g} s of show, {} seats, {} clock, headsets at {} Hz; writing into {}\n", o.seconds, o.seats,
             o.real_time ? "real" : "virtual", rate, out.string());
  std::fflush(stdout);
  // The bundled conversation has two mics; a show of three gets one made for it.
  std::filesystem::path conversation;
  if (o.seats != 2 && !o.show_has_audio) {
    fmt::print("demo: making a {}-mic conversation of {:g} s for the show (espeak-ng voices)\n", o.seats, o.seconds);
    std::fflush(stdout);
    conversation = make_demo_conversation(o.seats, o.seconds, o.seed, out);
    fmt::print("demo: made a {}-mic conversation for the show: {}\n", o.seats, conversation.string());
    std::fflush(stdout);
  }
  std::vector<std::string> studio_args = {exe, "studio", "--listen", "127.0.0.1:0", "--show", "demo", "--rate", rate,
                                          "--seconds", fmt::format("{:g}", o.seconds), "--seed", std::to_string(o.seed),
                                          "--program-dir", (out / "program").string(), "--program-camera", o.program_camera,
                                          "--program-every", fmt::format("{:g}", o.frames_every_s),
                                          "--cut-list", (out / "cuts.csv").string(),
                                          "--states-csv", (out / "states.csv").string(), "--progress-every", "1"};
  if (!o.program_size.empty()) studio_args.insert(studio_args.end(), {"--program-size", o.program_size});
  const std::filesystem::path record = o.no_record ? std::filesystem::path() : o.record.empty() ? out / "show.mp4" : std::filesystem::absolute(o.record);
  if (o.console) studio_args.push_back("--console");
  if (!record.empty())
    studio_args.insert(studio_args.end(), {"--record", record.string(), "--record-fps", std::to_string(o.record_fps)});
  if (!o.quality.empty()) studio_args.insert(studio_args.end(), {"--quality", o.quality});
  if (!o.real_time) studio_args.push_back("--virtual-clock");
  if (!o.net_impair.empty()) studio_args.insert(studio_args.end(), {"--net-impair", o.net_impair});
  if (!o.show_file.empty()) studio_args.insert(studio_args.end(), {"--show-file", std::filesystem::absolute(o.show_file).string()});
  studio_args.insert(studio_args.end(), {"--seats", std::to_string(o.seats)});
  if (!conversation.empty()) studio_args.insert(studio_args.end(), {"--conversation", conversation.string()});
  if (o.participant_mics) studio_args.push_back("--participant-mics");
  if (o.sync_flash_at_s) studio_args.insert(studio_args.end(), {"--sync-flash-at", fmt::format("{:g}", *o.sync_flash_at_s)});
  // What a participant whose seat's mic is its own plays as that mic: the show's conversation.
  const std::filesystem::path mic_file = !conversation.empty()            ? conversation
                                         : !o.show_conversation.empty() ? o.show_conversation
                                                                        : std::filesystem::path(bundled_conversation_path());

  demo_stop = false;
  const auto previous_int = std::signal(SIGINT, on_demo_stop);
  const auto previous_term = std::signal(SIGTERM, on_demo_stop);
  const auto restore_signals = [&] {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  };
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };

  std::vector<std::unique_ptr<ChildProcess>> children;
  std::vector<std::string> names;
  std::string failure;
  try {
    children.push_back(std::make_unique<ChildProcess>(studio_args, std::map<std::string, std::string>{}, out / "studio.log"));
    names.push_back("the studio");
    std::optional<int> port;
    while (!(port = studio_port(out / "studio.log")) && !children[0]->poll() && elapsed_s() < 60.0 && !demo_stop)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!port) throw std::runtime_error("the studio did not say its port (see its log)");
    for (int k = 0; k < o.seats; ++k) {
      const std::string seat(1, seat_letter(k));
      std::vector<std::string> args = {exe, "participant", "--studio", fmt::format("127.0.0.1:{}", *port), "--show", "demo",
                                       "--seat", seat, "--seats", std::to_string(o.seats),
                                       "--resolution-scale", fmt::format("{:g}", o.resolution_scale)};
      // On the virtual clock a participant draws the show's frames, all of them; on the real one
      // it runs until the studio ends the show (it may not draw every frame in time).
      if (!o.real_time) args.insert(args.end(), {"--frames", std::to_string(frames)});
      if (!o.quality.empty()) args.insert(args.end(), {"--quality", o.quality});
      if (!o.real_time) args.push_back("--virtual-clock");
      if (!o.net_impair.empty()) args.insert(args.end(), {"--net-impair", o.net_impair + fmt::format(",seed={}", 11 + k)});
      if (o.participant_mics || (size_t(k) < o.participant_seats.size() && o.participant_seats[size_t(k)]))
        args.insert(args.end(), {"--mic-file", mic_file.string(), "--mic-channel", std::to_string(k)});
      const std::map<std::string, std::string> env = {
          {"XR_RUNTIME_JSON", o.manifest.string()},
          {"MESEN_SIMXR_SCENARIO", bundled_scenario_path(k)},
          {"MESEN_SIMXR_DISPLAY_RATE_HZ", rate},
          {"MESEN_SIMXR_CLOCK", o.real_time ? "real" : "virtual"},
          {"MESEN_SIMXR_CAPTURE_DIR", (out / ("seat_" + seat)).string()},
          {"MESEN_SIMXR_CAPTURE_EVERY_FRAMES", std::to_string(capture_every)}};
      children.push_back(std::make_unique<ChildProcess>(args, env, out / ("seat_" + seat + ".log")));
      names.push_back("seat " + seat + "'s participant");
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }

  // Until every process has ended: the studio's progress shown, a failed process ending the rest.
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  std::string shown;
  const double limit_s = 120.0 + 60.0 * o.seconds;  // far beyond any show's pace: only a hang gets here
  bool stopping = !failure.empty();
  bool participants_stopped = false;
  for (;;) {
    bool all_done = true;
    for (size_t i = 0; i < children.size(); ++i) {
      const std::optional<int> code = children[i]->poll();
      all_done = all_done && code.has_value();
      if (code && *code != 0 && failure.empty()) {
        failure = fmt::format("{} ended with exit code {} (see {})", names[i], *code, children[i]->log().string());
        stopping = true;
      }
    }
    if (all_done) break;
    // On the real clock the studio ends the show; the participants are then asked to stop.
    if (o.real_time && children[0]->poll() == 0 && !participants_stopped) {
      for (size_t i = 1; i < children.size(); ++i) children[i]->terminate();
      participants_stopped = true;
    }
    if ((demo_stop || elapsed_s() > limit_s) && !stopping) {
      if (!demo_stop) failure = fmt::format("the show took over {:.0f} s: stopped", limit_s);
      stopping = true;
    }
    if (stopping) {
      for (auto& child : children) child->terminate();
      for (auto& child : children) child->finish(10.0);
      break;
    }
    const std::string progress = last_line_starting(read_file(out / "studio.log"), "show: ");
    if (!progress.empty() && progress != shown) {
      shown = progress;
      if (terminal) fmt::print(stderr, "\r\033[Kdemo: {}", progress.substr(6));
      else fmt::print(stderr, "demo: {}\n", progress.substr(6));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (terminal && !shown.empty()) fmt::print(stderr, "\n");
  restore_signals();

  // What was written, and the show summed up from what each process said at its end.
  const std::string studio_log = read_file(out / "studio.log");
  fmt::print("demo: {} after {:.1f} s\n", demo_stop ? "interrupted" : failure.empty() ? "done" : "failed", elapsed_s());
  fmt::print("wrote:\n");
  {
    // The studio's own words for the recording and the cuts.
    std::istringstream in(studio_log);
    for (std::string line; std::getline(in, line);)
      if (line.starts_with("studio: recorded ") || line.starts_with("studio: the director cut ") ||
          line.starts_with("studio: program: "))
        fmt::print("  {}\n", line.substr(8));
  }
  fmt::print("  {}/program/program_*.png: {} frames of the program ({})\n", out.string(),
             count_frames(out / "program", "program_"), o.program_camera == "auto" ? "the director's cameras" : o.program_camera);
  for (int k = 0; k < o.seats; ++k)
    fmt::print("  {}/seat_{}/frame_*.png: {} frames of seat {}'s eyes (left and right)\n", out.string(), seat_letter(k),
               count_frames(out / fmt::format("seat_{}", seat_letter(k)), "frame_"), seat_letter(k));
  fmt::print("  {}/states.csv: every tick's speech states and gaze targets\n", out.string());
  fmt::print("  {}/studio.log, seat_*.log: what each process said\n", out.string());
  fmt::print("summary:\n");
  std::istringstream studio_lines(studio_log);
  for (std::string line; std::getline(studio_lines, line);) {
    if (line.rfind("seat ", 0) == 0) fmt::print("  {}\n", line);
    // The seats whose mics their participants measured: what came of them.
    if (line.rfind("studio: seat ", 0) == 0 && line.find("'s mic (its participant's): ") != std::string::npos)
      fmt::print("  {}\n", line.substr(8));
  }
  uint64_t tracking_sent = 0, states_received = 0, late = 0;
  for (int k = 0; k < o.seats; ++k) {
    const std::string log = read_file(out / fmt::format("seat_{}.log", seat_letter(k)));
    const std::string frames_line = last_line_starting(log, "frames: ");
    const std::string network = last_line_starting(log, "network: ");
    fmt::print("  seat {} {}\n", seat_letter(k), frames_line.empty() ? "drew no frames" : frames_line);
    tracking_sent += number_before(network, "tracking messages sent");
    states_received += number_before(network, "seat states received");
    std::smatch m;
    if (std::regex_search(network, m, std::regex("\\(([0-9]+) late\\)"))) late += std::stoull(m[1]);
  }
  std::string totals;
  {
    std::istringstream in(studio_log);
    for (std::string line; std::getline(in, line);)
      if (line.find(" ticks, ") != std::string::npos) totals = line;
  }
  const uint64_t states_sent = number_before(totals, "seat states sent");
  const uint64_t tracking_received = number_before(totals, "tracking messages received");
  // What was sent and not received was lost, or still on its way when its receiver ended.
  fmt::print("  network: tracking up {} sent, {} not received; seat states down {} sent, {} not received, {} late; {} "
             "packets rejected\n",
             tracking_sent, tracking_sent - std::min(tracking_sent, tracking_received), states_sent,
             states_sent - std::min(states_sent, states_received), late, number_before(totals, "packets rejected"));
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace mesen::app
