// `mesen gaze-sim`: N seats over a conversation (RTTM or generated), or each state held in
// turn; prints the per-state table (or JSON) and the §5 comparison; with --out writes the
// per-frame trace and the figures.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/interrupt_cleanup.hpp"
#include "cli/outputs.hpp"
#include "cli/progress.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "gazesim/figures.hpp"
#include "gazesim/report.hpp"
#include "gazesim/simulation.hpp"
#include "gazesim/trace_csv.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/conversation_generator.hpp"
#include "mesen/speech/speaker_detector.hpp"
#include "mesen/speech/rttm.hpp"

namespace mesen::app {
namespace {

struct GazeSimArgs {
  std::string preset = "both";
  int seats = 2;
  double minutes = 20.0;
  std::uint64_t seed = 1;
  std::string rttm;
  std::string audio;
  bool hold = false;
  std::string out_dir;
  bool json = false;
  bool quiet = false;
  double alpha = 1.0, beta = 1.0, sigma = 0.0;
  double fps = 90.0;
  double plot_seconds = 40.0;
  int trace_every = 1;  // frames: a trace row every Nth frame
};

std::vector<gaze::GazePreset> presets_from(const std::string& name) {
  if (name == "both") return {gaze::preset_paper(), gaze::preset_natural()};
  if (auto p = gaze::preset_by_name(name)) return {*p};
  throw cli::UsageError(fmt::format("--preset '{}': unknown (use paper, natural or both)", name));
}

std::vector<gaze::SpeechState> held_states(const gaze::GazePreset& preset) {
  using gaze::SpeechState;
  std::vector<SpeechState> states = {SpeechState::SpeechStart, SpeechState::SpeakingShort,
                                     SpeechState::SpeakingLong, SpeechState::Listening, SpeechState::Idle};
  if (preset.turn_yielding) states.push_back(SpeechState::Yielding);
  return states;
}

// Options that a given combination would silently ignore are refused, naming what decides instead.
void refuse_options_without_effect(const CLI::App& cmd) {
  const char* source = cmd.count("--rttm") ? "--rttm" : cmd.count("--audio") ? "--audio" : nullptr;
  if (source != nullptr) {
    const char* what = source == std::string("--rttm") ? "labels" : "recording";
    if (cmd.count("--seats"))
      throw cli::UsageError(fmt::format("--seats cannot take effect with {}: the {} decide the seats", source, what));
    if (cmd.count("--minutes"))
      throw cli::UsageError(fmt::format("--minutes cannot take effect with {}: the {} decide the length", source, what));
    if (cmd.count("--hold"))
      throw cli::UsageError(fmt::format("--hold holds each state by itself and reads no conversation: drop {} or --hold",
                                        source));
  }
  if (cmd.count("--plot-seconds") && !cmd.count("--out"))
    throw cli::UsageError("--plot-seconds cannot take effect without --out (the plot is written there)");
  if (cmd.count("--trace-every") && !cmd.count("--out"))
    throw cli::UsageError("--trace-every cannot take effect without --out (the trace is written there)");
}

void run(const GazeSimArgs& a) {
  const std::vector<gaze::GazePreset> presets = presets_from(a.preset);
  if (!a.out_dir.empty()) cli::prepare_output_dir("--out", a.out_dir);  // before the conversation is read
  std::optional<speech::VoiceActivity> activity;
  if (!a.hold) {
    if (!a.audio.empty()) {
      const speech::AudioClip clip = cli::reading_input([&] { return speech::read_audio_file(a.audio); });
      if (clip.channels < 2)
        throw cli::UsageError(fmt::format("audio file '{}': {} channel; gaze-sim needs one mic per seat (two or more)",
                                             a.audio, clip.channels));
      activity = speech::detect(clip).activity;  // who speaks, as mesen hears it
    } else if (!a.rttm.empty()) {
      activity = cli::reading_input([&] { return speech::read_rttm(a.rttm); });
      if (activity->seats() < 2)
        throw cli::UsageError(fmt::format("labels file '{}': only one speaker; a conversation needs two or more", a.rttm));
    } else {
      speech::ConversationShape shape;
      shape.seats = a.seats;
      shape.length_s = a.minutes * 60.0;
      shape.seed = a.seed;
      activity = speech::generate_conversation(shape);
    }
  }

  gaze::Personality who{a.alpha, a.beta, a.sigma, a.sigma, false};
  gaze::Personality host = who;
  host.is_host = true;  // seat 0 hosts: camera awareness applies to it
  FigureRecorder figures(a.plot_seconds, who);
  std::vector<ReportRow> all_rows;
  std::string text;

  if (!a.json) {
    if (a.hold)
      text += fmt::format("gaze-sim: each state held {:.1f} min in turn, seed {}, {:.0f} Hz\n\n", a.minutes, a.seed, a.fps);
    else
      text += fmt::format("gaze-sim: {} seats, {:.1f} min of {}, seed {}, {:.0f} Hz\n\n", activity->seats(),
                          activity->length_s / 60.0,
                          !a.audio.empty() ? "speech detected in '" + a.audio + "'"
                          : a.rttm.empty() ? std::string("generated conversation") : "'" + a.rttm + "'", a.seed, a.fps);
  }
  if (!a.out_dir.empty()) {
    // The size up front: hours of trace are gigabytes.
    const double length_s = a.hold ? a.minutes * 60.0 * static_cast<double>(held_states(presets.back()).size())
                                   : activity->length_s;
    const int seats = a.hold ? a.seats : activity->seats();
    const double rows = length_s * a.fps / a.trace_every * seats;
    const std::string note = fmt::format(
        "trace: about {:.3g} MB a preset ({} seats, {:.0f} frames{}){}\n", rows * trace_row_bytes / 1e6, seats,
        length_s * a.fps / a.trace_every, a.trace_every > 1 ? fmt::format(", every {}th", a.trace_every) : "",
        rows * trace_row_bytes > 100e6 && a.trace_every == 1 ? "; --trace-every N keeps every Nth frame" : "");
    // Said now, before the work, with the header (the table follows when the run is done).
    fmt::print(a.json ? stderr : stdout, "{}{}", text, note);
    std::fflush(a.json ? stderr : stdout);
    text.clear();
  }
  std::string figures_text;
  std::vector<std::pair<std::string, std::vector<HumanFigure>>> figures_by_preset;
  // The run's length in simulated seconds, for the progress line (one preset after the other).
  const double preset_length_s = a.hold ? a.minutes * 60.0 * static_cast<double>(held_states(presets.back()).size())
                                        : activity->length_s;
  cli::Progress progress = cli::Progress::on_stderr("gaze-sim", a.quiet);
  double presets_done = 0.0;
  for (const gaze::GazePreset& preset : presets) {
    SimulationSetup setup;
    setup.preset = preset;
    setup.personalities = {host, who};
    setup.layout = circle_layout(a.hold ? a.seats : activity->seats());
    setup.fps = a.fps;
    setup.seed = a.seed;
    std::unique_ptr<TraceCsv> trace;
    std::unique_ptr<cli::RemovedOnInterrupt> partial_trace;  // Ctrl-C leaves no half trace behind
    if (!a.out_dir.empty()) {
      const std::string path = fmt::format("{}/trace_{}.csv", a.out_dir, preset.name);
      partial_trace = std::make_unique<cli::RemovedOnInterrupt>(path + ".partial");
      trace = std::make_unique<TraceCsv>(path, preset.name);
    }
    figures.begin_preset(preset.name);
    double time_offset_s = 0.0;
    const FrameSink sink = [&](const FrameRecord& frame) {
      FrameRecord shifted = frame;
      shifted.t_s += time_offset_s;
      figures.add(shifted);
      progress.update((presets_done + shifted.t_s / preset_length_s) / static_cast<double>(presets.size()));
      if (trace && std::llround(shifted.t_s * a.fps) % a.trace_every == 0) trace->add(shifted);
    };

    std::vector<std::pair<gaze::SpeechState, StateStats>> per_state;
    if (a.hold) {
      for (gaze::SpeechState state : held_states(preset)) {
        const SimulationStats stats = simulate_hold(setup, state, a.minutes * 60.0, sink);
        per_state.emplace_back(state, stats.per_seat[0][static_cast<int>(state)]);
        time_offset_s += stats.length_s;
      }
    } else {
      const SimulationStats stats = simulate_timeline(setup, *activity, sink);
      for (int s = 0; s < gaze::kSpeechStateCount; ++s)
        per_state.emplace_back(static_cast<gaze::SpeechState>(s), stats.state_total(static_cast<gaze::SpeechState>(s)));
      figures_by_preset.emplace_back(preset.name, human_figures(preset, stats));
      figures_text += format_human_figures(preset.name, figures_by_preset.back().second) + "\n";
    }
    if (trace) trace->close();
    presets_done += 1.0;
    const auto rows = make_rows(preset, a.hold ? RunMode::Hold : RunMode::Timeline, per_state);
    all_rows.insert(all_rows.end(), rows.begin(), rows.end());
  }

  progress.finish();
  if (a.json) {
    fmt::print("{}", format_json(all_rows, figures_by_preset));
  } else {
    text += format_table(all_rows, a.hold ? RunMode::Hold : RunMode::Timeline) + "\n" + figures_text;
    fmt::print("{}", text);
  }
  if (!a.out_dir.empty()) {
    const std::string plot = a.out_dir + "/gaze_sim.png";
    write_plot_png(plot, figures.panels());
    if (!a.json)
      fmt::print("wrote {} and {}/trace_<preset>.csv\n", plot, a.out_dir);
  }
}

}  // namespace

void add_gaze_sim_command(CLI::App& app) {
  auto a = std::make_shared<GazeSimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "gaze-sim",
      "Simulate the gaze model over a conversation and measure it against the paper's Table 1\n"
      "and the human figures of GAZE_MODEL.md §5");
  cmd->add_option("--preset", a->preset, "paper, natural or both")->capture_default_str();
  cmd->add_option("--seats", a->seats, "number of seats for a generated conversation or --hold")
      ->check(cli::integer_in(2, 16))->capture_default_str();
  cmd->add_option("--minutes", a->minutes, "length of the generated conversation (default 20), or of each held state (default 120)")
      ->check(cli::finite_in(0.05, 10000.0));
  cmd->add_option("--seed", a->seed, "random seed (same seed, same run)")->check(cli::seed_value())->capture_default_str();
  cmd->add_option("--rttm", a->rttm, "per-seat voice activity (RTTM; speakers seat0, seat1, … or any names)")
      ->check(CLI::ExistingFile);
  auto* audio = cmd->add_option("--audio", a->audio, "a recording with one mic per seat: who speaks is detected from it")
                    ->check(CLI::ExistingFile);
  audio->excludes(cmd->get_option("--rttm"));
  cmd->add_flag("--hold", a->hold, "hold each speech state for --minutes in turn (share → R, mean look → L)");
  cmd->add_option("--out", a->out_dir, "write trace_<preset>.csv and gaze_sim.png into this directory");
  cmd->add_option("--trace-every", a->trace_every, "with --out: a trace row every Nth frame (the trace's size is said first)")
      ->check(cli::integer_in(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print the table and the human figures as JSON");
  cmd->add_flag("--quiet", a->quiet, "no progress line on stderr");
  cmd->add_option("--alpha", a->alpha, "eye share α of every seat")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cmd->add_option("--beta", a->beta, "head gain β of every seat")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cmd->add_option("--sigma", a->sigma, "σ of α and β per shift")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cmd->add_option("--fps", a->fps, "simulation rate [Hz]")->check(cli::finite_in(10.0, 1000.0))->capture_default_str();
  cmd->add_option("--plot-seconds", a->plot_seconds, "seconds of yaw drawn in the plot")
      ->check(cli::finite_in(1.0, 600.0))->capture_default_str();
  cli::examples(cmd, {"mesen gaze-sim --minutes 5 --seed 7", "mesen gaze-sim --hold --preset paper --json",
                      "mesen gaze-sim --rttm labels.rttm --out out/gaze-sim"});
  cmd->callback([a, cmd] {
    refuse_options_without_effect(*cmd);
    // §6: each state is held for hours; 20 minutes would leave ±5% on L only ~2.7σ wide.
    if (a->hold && cmd->count("--minutes") == 0) a->minutes = 120.0;
    run(*a);
  });
}

}  // namespace mesen::app
