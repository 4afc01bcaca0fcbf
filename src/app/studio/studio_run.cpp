#include "studio/studio_run.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <memory>
#include <utility>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "gazesim/statistics.hpp"
#include "mesen/net/enet_transport.hpp"
#include "mesen/ui/console.hpp"
#include "showlive/conversation_feed.hpp"
#include "showlive/model_identity.hpp"
#include "showlive/tracking_playout.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"
#include "studio/seat_audio.hpp"
#include "studio/seat_state_of.hpp"

namespace mesen::app {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<bool> studio_stop{false};
extern "C" void on_studio_stop(int) { studio_stop = true; }

// Real clock: the most the speech pipeline waits for a participant's mic frame. A headset's
// participant sends every 11 ms; one drawing slowly (a software device) in bursts.
constexpr double kRemoteMicWaitCapS = 0.25;
// A seat whose mic is its participant's is said to be silent when none has come this long after it joined.
constexpr double kMissingMicAfterS = 2.0;
// Virtual clock: how long a tick waits for a participant's frame before leaving it out of the step.
constexpr double kStepWaitS = 2.0;

char seat_letter(int seat) { return static_cast<char>('a' + seat); }
uint32_t ticks_of(double t_s) { return uint32_t(std::llround(std::max(0.0, t_s) * 1e4)); }

// The running show: the session with the participants, the audio's speech and gaze, what is
// recorded of it. The loops below decide when a tick comes; tick() does it.
struct StudioShow {
  const StudioOptions& options;
  ShowModels models;
  std::vector<gaze::GazePreset> presets;  // each seat's now (the console may change it; the recorders point at these)
  std::unique_ptr<ConversationFeed> feed;
  net::StudioSession session;
  std::unique_ptr<net::Transport> transport;
  std::vector<net::Outgoing> out;
  std::vector<std::optional<uint32_t>> seen;  // the peer in each seat at the last tick
  std::vector<bool> in_step;                  // virtual clock: the seats a tick waits for
  std::vector<SeatRecorder> recorders;
  std::vector<TrackingPlayout> playouts;  // the real clock: each seat's tracking through a jitter buffer
  std::vector<net::SeatState> states;
  std::unique_ptr<Program> program;
  std::array<bool, net::kMaxSeats> speaking{};  // who holds a turn, for the director
  std::vector<float> mix;                        // a hop of the mics mixed, for the recording
  std::ofstream states_csv;
  std::unique_ptr<speech::AudioCapture> mics;     // the studio's own, live; none: the files
  std::vector<int> capture_seat;                  // seat k's index in mics' seats (−1: from a file)
  std::vector<std::optional<speech::SeatState>> mic_states;  // what was said of each seat's mic
  uint64_t ticks = 0, states_sent = 0, tracking_received = 0;
  // What was said of the participants' mics: one sent where the show does not take it; a seat
  // whose mic is its participant's sending none (since when it was joined, to say so once).
  std::array<bool, net::kMaxSeats> said_unused_mic{}, said_missing_mic{};
  std::array<std::optional<double>, net::kMaxSeats> joined_at_s{};
  double next_progress_s = 0.0, last_tick_s = 0.0;
  Clock::time_point started_at = Clock::now();

  StudioShow(const StudioOptions& o, net::StudioConfig config, ShowModels m)
      : options(o), models(std::move(m)), session(std::move(config)) {}

  int seat_count() const { return int(models.avatars.size()); }
  std::string seat_name(int k) const { return size_t(k) < options.seats.size() ? options.seats[size_t(k)].name : ""; }
  void handle(const net::Transport::Event& event, double at_s);
  bool step_ready(uint32_t tick_ticks) const;
  void leave_laggards_out(uint32_t tick_ticks, double t_s);
  void tick(double t_s);
  void watch_mics(double t_s);
  void summary();
};

void StudioShow::handle(const net::Transport::Event& event, double at_s) {
  out.clear();
  if (event.kind == net::Transport::Event::Kind::received) {
    session.receive(event.peer, event.packet, at_s, out);
    if (event.packet.size() > 1 && event.packet[1] == uint8_t(net::MessageType::tracking)) {
      ++tracking_received;
      if (const std::optional<int> seat = session.seat_of(event.peer); seat && session.tracking(*seat)) {
        const net::Tracking& t = *session.tracking(*seat);
        playouts[size_t(*seat)].offer(t, at_s);
        feed->offer(*seat, t.first_mic_frame, std::span(t.mic).first(t.mic_frames), at_s);
        if (t.mic_frames > 0 && !feed->remote(*seat) && !std::exchange(said_unused_mic[size_t(*seat)], true)) {
          fmt::print("t={:.2f} s: seat {}'s participant sends its mic, but the show hears seat {} from its own audio "
                     "(audio = {{ source = \"participant\" }} in the show file, or --participant-mics, to take it)\n",
                     at_s, seat_letter(*seat), seat_letter(*seat));
          std::fflush(stdout);
        }
      }
    }
  } else if (event.kind == net::Transport::Event::Kind::disconnected) {
    session.disconnected(event.peer);
  }
  for (const net::Outgoing& o : out) transport->send(o);
  for (const uint32_t old : session.take_replaced()) {
    fmt::print("t={:.2f} s: a performer came back on a new connection before the old one timed out: the old one is "
               "dropped\n", at_s);
    transport->disconnect(old);
  }
}

bool StudioShow::step_ready(uint32_t tick_ticks) const {
  for (int k = 0; k < seat_count(); ++k) {
    if (!in_step[size_t(k)] || !session.peer_in_seat(k)) continue;
    const std::optional<net::Tracking>& t = session.tracking(k);
    if (!t || t->time_ticks + 1 < tick_ticks) return false;  // 1 tick (100 µs) for the clocks' rounding
  }
  return true;
}

void StudioShow::leave_laggards_out(uint32_t tick_ticks, double t_s) {
  for (int k = 0; k < seat_count(); ++k) {
    const std::optional<net::Tracking>& t = session.tracking(k);
    if (!in_step[size_t(k)] || !session.peer_in_seat(k) || (t && t->time_ticks + 1 >= tick_ticks)) continue;
    in_step[size_t(k)] = false;
    fmt::print("t={:.2f} s: seat {} sent nothing for this time in {:.0f} s: the show goes on without waiting for it "
               "(no longer deterministic)\n", t_s, seat_letter(k), kStepWaitS);
  }
}

const char* target_name(const gaze::GazeTarget& target) {
  switch (target.kind) {
    case gaze::TargetKind::Face: return "face";
    case gaze::TargetKind::UpperBody: return "upper_body";
    default: return "averted";
  }
}

void StudioShow::watch_mics(double t_s) {
  if (!mics) return;
  mics->update(t_s);
  for (int k = 0; k < seat_count(); ++k) {
    const int c = capture_seat[size_t(k)];
    if (c < 0) continue;
    const speech::SeatStatus& status = mics->status(c);
    if (mic_states[size_t(k)] == status.state) continue;
    mic_states[size_t(k)] = status.state;
    if (status.state == speech::SeatState::Running)
      fmt::print("t={:.2f} s: mic: seat {} from '{}' channel {} at {} Hz\n", t_s, seat_letter(k), status.device,
                 mics->config().seats[size_t(c)].channel, status.device_rate_hz);
    else
      fmt::print("t={:.2f} s: mic: seat {} silent ({}): {}\n", t_s, seat_letter(k), speech::to_string(status.state),
                 status.message);
    std::fflush(stdout);
  }
}

void StudioShow::tick(double t_s) {
  std::optional<net::Tracking> played;
  ++ticks;
  watch_mics(t_s);
  feed->advance_to(t_s);
  for (size_t k = 0; k < seen.size(); ++k) {
    const std::optional<uint32_t> peer = session.peer_in_seat(int(k));
    if (peer != seen[k]) {
      fmt::print("t={:.2f} s: seat {} {}\n", t_s, seat_letter(int(k)),
                 peer ? "joined by '" + session.performer_in_seat(int(k)) + "'" : std::string("left (kept for its performer)"));
      std::fflush(stdout);
      seen[k] = peer;
      joined_at_s[k] = peer ? std::optional<double>(t_s) : std::nullopt;
    }
    // A seat whose mic is its participant's, joined a while and no frame of it yet: say why it is silent.
    if (k < size_t(net::kMaxSeats) && feed->remote(int(k)) && joined_at_s[k] && t_s - *joined_at_s[k] > kMissingMicAfterS &&
        feed->remote_counts(int(k)).received == 0 && !std::exchange(said_missing_mic[k], true)) {
      fmt::print("t={:.2f} s: seat {}'s mic is its participant's, but it has sent none in {:g} s: start mesen participant with "
                 "--mic DEVICE (or --mic-file FILE); the seat is silent until then\n",
                 t_s, seat_letter(int(k)), kMissingMicAfterS);
      std::fflush(stdout);
    }
  }
  out.clear();
  // On the virtual clock every state arrives (reliable channel): the step needs each one.
  const net::Channel channel = options.virtual_clock ? net::Channel::reliable : net::Channel::unreliable;
  for (int k = 0; k < seat_count(); ++k) {
    // A seat whose participant has gone goes out without a body: each receiver's solver holds it,
    // then eases it to the seat, until its performer comes back.
    // On the real clock each seat's tracking is played through its jitter buffer (smooth, a few
    // intervals behind); on the virtual one the step has exactly the tracking for this tick.
    if (!seen[size_t(k)]) played = std::nullopt;
    else if (options.virtual_clock) played = session.tracking(k);
    else played = playouts[size_t(k)].at(t_s);
    states[size_t(k)] = seat_state_of(k, ticks_of(t_s), played, *feed);
    for (size_t to = 0; to < seen.size(); ++to)
      if (seen[to] && session.send(*seen[to], states[size_t(k)], channel, out)) ++states_sent;
  }
  for (const net::Outgoing& o : out) transport->send(o);
  transport->flush();

  if (feed->started()) {
    const show::ConversationDriver& driver = feed->driver();
    for (int k = 0; k < seat_count(); ++k) {
      const gaze::SpeechState state = driver.state(k);
      speaking[size_t(k)] = state == gaze::SpeechState::SpeechStart || state == gaze::SpeechState::SpeakingShort ||
                            state == gaze::SpeechState::SpeakingLong;
      const gaze::GazeOutput& g = driver.gaze()[size_t(k)];
      recorders[size_t(k)].add(driver.state(k), g);
      if (states_csv.is_open())
        states_csv << fmt::format("{:.4f},{},{},{},{},{:.2f},{:.2f}\n", t_s, seat_letter(k), gaze::speech_state_name(driver.state(k)),
                                  driver.voice()[size_t(k)].speaking ? 1 : 0, target_name(g.target), g.head_yaw_deg,
                                  g.left_eye.yaw_deg);
    }
  }
  if (program && program->console_frame_due(t_s)) {
    std::vector<ui::ConsoleSeat> panels;
    for (int k = 0; k < seat_count(); ++k) {
      ui::ConsoleSeat panel;
      panel.name = fmt::format("{} ({})", seat_letter(k), seat_name(k));
      if (feed->started()) {
        const show::ConversationDriver& driver = feed->driver();
        const speech::VoiceFrame& voice = driver.voice()[size_t(k)];
        panel.level_dbfs = float(voice.level_dbfs);
        panel.noise_floor_dbfs = float(voice.noise_floor_dbfs);
        panel.speaking = voice.speaking;
        panel.state = gaze::speech_state_name(driver.state(k));
        panel.target = target_name(driver.gaze()[size_t(k)].target);
        const gaze::Personality& who = driver.personality(k);
        panel.alpha = float(who.alpha);
        panel.beta = float(who.beta);
        panel.sigma = float(who.sigma_alpha);
      }
      if (feed->started()) panel.preset = feed->driver().preset(k).name;
      panel.head_mode = session.show_config().head_mode[size_t(k)];
      panel.blend = float(session.show_config().blend_weight[size_t(k)]);
      if (seen[size_t(k)]) {
        // Who, how far away (the network's round trip) and which of their devices are tracked.
        const std::optional<net::Tracking>& t = session.tracking(k);
        std::string devices;
        if (t) {
          // Short enough for three panels side by side: both hands are "hands".
          const bool hands = t->left_grip && t->right_grip;
          for (const auto& [has, name] : {std::pair{t->head.has_value(), "head"}, std::pair{t->chest.has_value(), "chest"},
                                          std::pair{hands, "hands"},
                                          std::pair{!hands && t->left_grip.has_value(), "left hand"},
                                          std::pair{!hands && t->right_grip.has_value(), "right hand"}})
            if (has) devices += (devices.empty() ? "" : ", ") + std::string(name);
        }
        panel.connection = fmt::format("'{}', RTT {} ms; tracked: {}", session.performer_in_seat(k),
                                       transport->round_trip_ms(*seen[size_t(k)]), devices.empty() ? "nothing yet" : devices);
      } else {
        panel.connection = "nobody joined: seated, from the audio";
      }
      panels.push_back(std::move(panel));
    }
    program->set_console_seats(std::move(panels));
  }
  if (program) {
    const uint64_t failures = program->failures();
    program->tick(t_s, states, std::span<const bool>(speaking).first(size_t(seat_count())));
    if (failures == 0 && program->failures() > 0) fmt::print("t={:.2f} s: program: {}\n", t_s, program->last_error());
    for (const auto& [seat, name] : program->take_preset_edits()) {
      const std::optional<gaze::GazePreset> preset = gaze::preset_by_name(name);
      if (seat < 0 || seat >= seat_count() || !preset || !feed->started()) continue;
      feed->set_preset(seat, *preset);
      presets[size_t(seat)] = *preset;
      recorders[size_t(seat)].set_preset(presets[size_t(seat)]);
      fmt::print("t={:.2f} s: console: seat {}: gaze preset {} from its next episode\n", t_s, seat_letter(seat), name);
    }
    for (const Program::HeadModeEdit& edit : program->take_head_mode_edits()) {
      if (edit.seat < 0 || edit.seat >= seat_count()) continue;
      net::ShowConfig config = session.show_config();
      config.head_mode[size_t(edit.seat)] = uint8_t(edit.mode);
      config.blend_weight[size_t(edit.seat)] = edit.blend_weight;
      out.clear();
      session.set_show_config(config, out);  // to every joined participant, on the reliable channel
      for (const net::Outgoing& o : out) transport->send(o);
      transport->flush();
      program->set_head_mode(edit.seat, edit.mode, edit.blend_weight);
      fmt::print("t={:.2f} s: console: seat {}'s head: {}{}\n", t_s, seat_letter(edit.seat), show::head_mode_name(edit.mode),
                 edit.mode == show::HeadMode::blend ? fmt::format(" ({:.2f} of the model's turn)", edit.blend_weight) : "");
    }
    for (const Program::PersonalityEdit& edit : program->take_personality_edits()) {
      if (edit.seat < 0 || edit.seat >= seat_count() || !feed->started()) continue;
      gaze::Personality who = feed->driver().personality(edit.seat);
      who.alpha = edit.alpha;
      who.beta = edit.beta;
      who.sigma_alpha = who.sigma_beta = edit.sigma;
      feed->set_personality(edit.seat, who);
      fmt::print("t={:.2f} s: console: seat {}: alpha {:.2f}, beta {:.2f}, sigma {:.2f} from its next gaze shift\n", t_s,
                 seat_letter(edit.seat), edit.alpha, edit.beta, edit.sigma);
    }
  }
  last_tick_s = t_s;
  if (options.progress_every_s > 0.0 && t_s + 1e-9 >= next_progress_s) {
    const double wall_s = std::chrono::duration<double>(Clock::now() - started_at).count();
    fmt::print(stderr, "show: {:.1f} s{} ({:.1f} ticks/s)\n", t_s,
               options.seconds ? fmt::format(" of {:.0f}", *options.seconds) : std::string(),
               wall_s > 0.0 ? double(ticks) / wall_s : 0.0);
    next_progress_s += options.progress_every_s;
  }
}

// Per seat: time in each speech state, and the share of time it looked at its partner against
// what the model gives for that mix of states (GAZE_MODEL.md's R, with 4 standard deviations).
void StudioShow::summary() {
  for (int k = 0; k < seat_count(); ++k) {
    if (!feed->remote(k)) continue;
    const ConversationFeed::RemoteCounts& mic = feed->remote_counts(k);
    fmt::print("studio: seat {}'s mic (its participant's): {} frames received, {} late, {} filled in; the speech "
               "pipeline waited {:.0f} ms for the mics at the end\n",
               seat_letter(k), mic.received, mic.late, mic.concealed, feed->wait_s() * 1e3);
  }
  for (int k = 0; k < seat_count(); ++k) {
    recorders[size_t(k)].finish();  // the look and the state going on at the end count too
    const auto& stats = recorders[size_t(k)].stats();
    double total_s = 0.0, at_s = 0.0, expected_s = 0.0, variance_s2 = 0.0;
    std::string states_text;
    for (int s = 0; s < gaze::kSpeechStateCount; ++s) {
      const StateStats& st = stats[size_t(s)];
      if (st.time_s <= 0.0) continue;
      total_s += st.time_s;
      at_s += st.at_partner_s;
      expected_s += st.expected_at_partner_s;  // by the preset of each moment (the operator may change it)
      variance_s2 += st.share_variance_s2;
      states_text += fmt::format("{}{} {:.1f} s", states_text.empty() ? "" : ", ", gaze::speech_state_name(gaze::SpeechState(s)),
                                 st.time_s);
    }
    if (total_s <= 0.0) continue;
    fmt::print("seat {} ({}): {}; looked at {} {:.0f}% of the time (the model: {:.0f}% ± {:.0f}% for these states)\n",
               seat_letter(k), seat_name(k), states_text, seat_count() == 2 ? "its partner" : "a partner", 100.0 * at_s / total_s, 100.0 * expected_s / total_s,
               400.0 * std::sqrt(variance_s2) / total_s);
  }
}

}  // namespace

void run_studio(const StudioOptions& options) {
  if (options.secret.empty() && !net::is_loopback(options.listen_host))
    throw cli::UsageError(fmt::format("--listen {}: a studio without a secret listens on this machine only (127.0.0.1); give "
                                      "--secret-file to take participants from the network",
                                      options.listen_host));
  net::StudioConfig config;
  config.show = options.show;
  config.secret = net::SharedSecret::from_passphrase(options.secret);
  ShowModels models = load_show_models(options.set_path, options.avatar_paths);
  if (models.avatars.size() != options.seats.size())
    throw cli::UsageError(fmt::format("{} avatars for {} seats", models.avatars.size(), options.seats.size()));
  config.seats = int(models.avatars.size());
  StudioShow show(options, config, std::move(models));
  const int seats = show.seat_count();
  // How each seat's head is posed, as the show file says: told to each participant as it joins.
  net::ShowConfig show_config = show.session.show_config();
  for (int k = 0; k < seats; ++k) {
    show_config.head_mode[size_t(k)] = uint8_t(options.seats[size_t(k)].head_mode);
    show_config.blend_weight[size_t(k)] = options.seats[size_t(k)].blend_weight;
  }
  show.session.set_show_config(show_config, show.out);  // nobody has joined: nothing to send yet
  // Which files the studio draws: each participant compares them with its own as it joins.
  show.session.set_models(show_model_infos(options.set_path, options.avatar_paths));
  const std::vector<avatar::AvatarPose> seated = seated_poses(show.models, {});
  // Each seat's mic: its own (the show file's), else channel k of the conversation or of --mics.
  std::vector<std::optional<SeatAudio>> own_audio;
  for (const ShowSeat& seat : options.seats) own_audio.push_back(seat.audio);
  std::vector<std::optional<SeatAudio>> from_files = own_audio;
  if (options.mics)  // every seat without its own hears the interface: none of the file
    for (std::optional<SeatAudio>& a : from_files)
      if (!a) a = SeatAudio{SeatAudio::Source::interface, {}, options.mics, 0};
  speech::AudioClip clip = seats_audio_from_files(options.conversation, from_files);
  const int rate_hz = clip.sample_rate_hz;
  show::ConversationSetup setup = conversation_setup(show.models.set, show.models.avatars, seated, rate_hz, options.seed);
  setup.preset = *gaze::preset_by_name(options.preset);  // checked where it was read
  for (const ShowSeat& seat : options.seats) {
    setup.personalities.push_back(seat.personality);
    setup.presets.push_back(seat.preset.empty() ? setup.preset : *gaze::preset_by_name(seat.preset));
  }
  show.presets = setup.presets;
  show.feed = std::make_unique<ConversationFeed>(std::move(clip), std::move(setup));
  // Seats whose mic is their performer's, measured at their PC: on the real clock a frame waits
  // for them as long as they lately take to come, within a cap.
  show.feed->set_wait_cap_s(options.virtual_clock ? 0.0 : kRemoteMicWaitCapS);
  for (int k = 0; k < seats; ++k)
    if (own_audio[size_t(k)] && own_audio[size_t(k)]->source == SeatAudio::Source::participant) {
      show.feed->set_remote_seat(k);
      fmt::print("studio: seat {}'s mic is its participant's (mesen participant --mic or --mic-file)\n", seat_letter(k));
    }
  const Clock::time_point start = Clock::now();
  const auto wall_s = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  LiveMics live = live_mics(options.mics, own_audio);
  if (!live.config.seats.empty()) {
    // The mics live: each seat's 10 ms hops as the show's time goes; a mic that is missing or
    // goes away leaves its seat silent, says why, and is tried again.
    if (options.virtual_clock)
      throw cli::UsageError("a seat's audio interface runs on the real clock, not with --virtual-clock");
    live.config.rate_hz = rate_hz;
    try {
      show.mics = std::make_unique<speech::AudioCapture>(live.config, wall_s());
    } catch (const speech::CaptureError& e) {
      throw cli::UsageError(fmt::format("{}: {}", options.mics ? "--mics " + options.mics->describe() : std::string("the seats' audio"),
                                        e.what()));
    }
    show.capture_seat = live.capture_seat;
    for (int k = 0; k < seats; ++k)
      if (const int c = live.capture_seat[size_t(k)]; c >= 0)
        show.feed->set_live_seat(k, [&show, c](std::span<float> hop) { return show.mics->read(c, hop); });
    show.mic_states.resize(size_t(seats));
  }
  show.seen.resize(size_t(seats));
  show.playouts.resize(size_t(seats));
  show.in_step.assign(size_t(seats), true);
  show.states.resize(size_t(seats));
  for (int k = 0; k < seats; ++k) show.recorders.emplace_back(show.presets[size_t(k)], 1.0 / options.rate_hz);
  if (options.program) {
    ProgramOptions program = *options.program;
    program.real_clock = !options.virtual_clock;
    if (program.record && program.record->fps > options.rate_hz + 1e-9)
      throw cli::UsageError(fmt::format("--record-fps {}: more frames a second than the show's --rate {:g}", program.record->fps,
                                        options.rate_hz));
    show.program = std::make_unique<Program>(show.models, program, rate_hz);
    for (int k = 0; k < seats; ++k)
      show.program->set_head_mode(k, options.seats[size_t(k)].head_mode, options.seats[size_t(k)].blend_weight);
    // The recording's sound: the seats' mics mixed, hop by hop as they go into the speech pipeline.
    show.feed->on_hop([&show](std::span<const std::span<const float>> mics) {
      if (mics.empty()) return;
      show.mix.assign(mics[0].size(), 0.0f);
      const float gain = 1.0f / std::sqrt(float(mics.size()));
      for (const std::span<const float> mic : mics)
        for (size_t i = 0; i < mic.size() && i < show.mix.size(); ++i) show.mix[i] += gain * mic[i];
      for (float& x : show.mix) x = std::clamp(x, -1.0f, 1.0f);
      show.program->add_audio(show.mix, show.feed->driver().now_s());
    });
  }
  if (!options.states_csv.empty()) {
    show.states_csv.open(options.states_csv);
    if (!show.states_csv) throw cli::UsageError(fmt::format("{}: cannot write the states file", options.states_csv.string()));
    show.states_csv << "t_s,seat,state,speaking,target,head_yaw_deg,eye_yaw_deg\n";
  }
  try {
    show.transport = net::Transport::listen(options.listen_host, options.port, size_t(net::kMaxSeats) * 2);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(fmt::format("--listen: {}", e.what()));
  }
  if (options.impairment) {
    show.transport->impair(*options.impairment, [&] { return int64_t(std::llround(wall_s() * 1e6)); });
    fmt::print("studio: what arrives unreliably is impaired on purpose: {}\n", net::describe(*options.impairment));
  }
  fmt::print("studio: show '{}' with {} seats on {}:{}{}{}\n", options.show, seats, options.listen_host, show.transport->port(),
             options.secret.empty() ? " (no secret: this machine only)" : "",
             options.virtual_clock ? fmt::format(", virtual clock at {:g} Hz", options.rate_hz) : std::string());
  if (show.program) fmt::print("studio: {}\n", show.program->describe());
  std::fflush(stdout);

  studio_stop = false;
  const auto previous_int = std::signal(SIGINT, on_studio_stop);
  const auto previous_term = std::signal(SIGTERM, on_studio_stop);
  const double period_s = 1.0 / options.rate_hz;
  net::Transport::Event event;
  if (options.virtual_clock) {
    // Tick k at k / rate of show time, once every seat in step has sent its frame for it.
    bool started = false;
    Clock::time_point waiting_since = Clock::now();
    for (uint64_t k = 0;;) {
      const double t_s = double(k) * period_s;
      if (studio_stop || (options.seconds && t_s >= *options.seconds - 1e-9)) break;
      if (!started) {
        int joined = 0;
        for (int s = 0; s < seats; ++s) joined += show.session.peer_in_seat(s) ? 1 : 0;
        if (joined == seats) {
          started = true;
          fmt::print("studio: all {} seats joined: the show starts\n", seats);
          std::fflush(stdout);
          show.started_at = Clock::now();
        } else if (wall_s() > options.join_limit_s) {
          std::signal(SIGINT, previous_int);
          std::signal(SIGTERM, previous_term);
          throw std::runtime_error(fmt::format("virtual clock: {} of {} seats joined in {:.0f} s; the show needs them all",
                                               joined, seats, options.join_limit_s));
        }
      }
      const double waited_s = std::chrono::duration<double>(Clock::now() - waiting_since).count();
      if (!started || !show.step_ready(ticks_of(t_s))) {
        if (started && waited_s > kStepWaitS) {
          show.leave_laggards_out(ticks_of(t_s), t_s);
        } else {
          if (show.transport->poll(event, 5)) show.handle(event, t_s);
          continue;
        }
      }
      show.tick(t_s);
      ++k;
      waiting_since = Clock::now();
    }
  } else {
    double next_tick_s = 0.0;
    for (;;) {
      const double now_s = wall_s();
      if (studio_stop || (options.seconds && now_s >= *options.seconds)) break;
      if (now_s < next_tick_s) {
        // Packets until the next tick, one poll at a time, never waiting past the tick.
        if (show.transport->poll(event, uint32_t(std::max(0.0, (next_tick_s - now_s) * 1000.0)))) show.handle(event, wall_s());
        continue;
      }
      // A tick is due: it comes before any more packets, so a busy network cannot hold the show up.
      next_tick_s = std::max(next_tick_s + period_s, now_s - period_s);  // after a stall, no burst of ticks
      show.tick(now_s);
    }
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  fmt::print("studio: {} ticks, {} seat states sent, {} tracking messages received, {} packets rejected, {} joins refused\n",
             show.ticks, show.states_sent, show.tracking_received, show.session.rejects().total(), show.session.refused_joins());
  if (show.program) {
    const std::string trouble = show.program->finish(show.last_tick_s + 1.0 / options.rate_hz);
    for (const std::string& line : show.program->summary()) fmt::print("studio: {}\n", line);
    if (!trouble.empty()) fmt::print("studio: program: {} ({} times)\n", trouble, show.program->failures());
  }
  if (const net::Impairment* bad = show.transport->impairment())
    fmt::print("studio: impaired on purpose: {} dropped, {} duplicated\n", bad->dropped(), bad->duplicated());
  show.summary();
}

}  // namespace mesen::app
