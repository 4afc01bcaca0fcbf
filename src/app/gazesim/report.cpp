// Tables for people and JSON for programs, from gaze-sim's statistics.
#include "gazesim/report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "mesen/gaze/motion.hpp"

namespace mesen::app {

using gaze::SpeechState;

namespace {

constexpr double kHoldShareTolerance = 0.02;  // GAZE_MODEL.md §6
constexpr double kHoldLookTolerance = 0.05;
constexpr double kMinJudgedTimeS = 30.0;

bool within_relative(double measured, double target, double tolerance) {
  return std::fabs(measured - target) <= tolerance * std::fabs(target);
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.6g}", v);
}

}  // namespace

std::vector<ReportRow> make_rows(const gaze::GazePreset& preset, RunMode mode,
                                 const std::vector<std::pair<SpeechState, StateStats>>& per_state) {
  std::vector<ReportRow> rows;
  for (const auto& [state, stats] : per_state) {
    if (stats.time_s <= 0.0) continue;
    ReportRow row;
    row.preset = preset.name;
    row.state = state;
    row.share_R = preset.gaze_for(state).share_R;
    row.mean_look_target_ms = preset.gaze_for(state).mean_look_ms;
    row.stats = stats;
    // The tolerance the time in the state implies, as conversations use; a hold of hours is also
    // held to GAZE_MODEL.md §6's ±0.02 and ±5%, never to less.
    row.judged = stats.time_s >= kMinJudgedTimeS;
    row.share_tolerance = stats.share_tolerance();
    if (mode == RunMode::Hold) row.share_tolerance = std::max(row.share_tolerance, kHoldShareTolerance);
    row.share_ok = row.judged && std::fabs(stats.share() - row.share_R) <= row.share_tolerance;
    if (mode == RunMode::Hold) {
      // A look's length spreads at most half its mean (a floor plus a gamma remainder of shape 4,
      // GAZE_MODEL.md §2), so the mean of n looks is good to 4σ = 2 / √n of L.
      row.look_tolerance =
          std::max(kHoldLookTolerance, stats.looks > 0 ? 2.0 / std::sqrt(static_cast<double>(stats.looks)) : 1.0);
      row.look_ok = row.judged && stats.looks > 0 &&
                    within_relative(stats.mean_look_ms(), row.mean_look_target_ms, row.look_tolerance);
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<HumanFigure> human_figures(const gaze::GazePreset& preset, const SimulationStats& stats) {
  std::vector<HumanFigure> figures;
  const StateStats listening = stats.state_total(SpeechState::Listening);
  StateStats speaking;
  for (SpeechState s : {SpeechState::SpeechStart, SpeechState::SpeakingShort, SpeechState::SpeakingLong})
    speaking.add(stats.state_total(s));
  StateStats conversing;  // every state but idle
  for (int s = 0; s < gaze::kSpeechStateCount; ++s)
    if (static_cast<SpeechState>(s) != SpeechState::Idle)
      conversing.add(stats.state_total(static_cast<SpeechState>(s)));

  auto share_figure = [](std::string name, std::string source, double target, const StateStats& s) {
    HumanFigure f{std::move(name), std::move(source), fmt::format("≈ {:.0f}%", 100 * target), s.share(),
                  fmt::format("{:.1f}%", 100 * s.share()), false};
    f.ok = s.time_s > 0.0 && within_relative(s.share(), target, 0.10);
    return f;
  };
  figures.push_back(share_figure("listener looks at speaker", "Argyle & Cook 1976", 0.75, listening));
  figures.push_back(share_figure("speaker looks at listener", "Argyle & Cook 1976", 0.41, speaking));

  const UtteranceStats& u = stats.utterances;
  const double began = u.long_utterances > 0 ? static_cast<double>(u.began_averted) / u.long_utterances : 0.0;
  const double ended = u.long_utterances > 0 ? static_cast<double>(u.ended_at_partner) / u.long_utterances : 0.0;
  figures.push_back({"long utterance begins looking away", "Kendon 1967", "> 70%", began,
                     fmt::format("{:.1f}% of {}", 100 * began, u.long_utterances),
                     u.long_utterances > 0 && began > 0.70});
  figures.push_back({"long utterance ends looking at listener", "Kendon 1967", "> 70%", ended,
                     fmt::format("{:.1f}% of {}", 100 * ended, u.long_utterances),
                     u.long_utterances > 0 && ended > 0.70});
  const double blink_rate = conversing.per_min(conversing.blinks);
  constexpr double kHumanBlinksPerMin = 26.0;
  figures.push_back({"blinks in conversation", "Bentivoglio et al. 1997",
                     fmt::format("≈ {:.0f}/min", kHumanBlinksPerMin), blink_rate,
                     fmt::format("{:.1f}/min", blink_rate),
                     within_relative(blink_rate, kHumanBlinksPerMin, 0.10)});
  const double evoked = conversing.large_shifts > 0
                            ? static_cast<double>(conversing.large_shifts_with_blink) / conversing.large_shifts
                            : 0.0;
  figures.push_back({"blink with gaze shifts over 33°", "Evinger et al. 1994", "≈ 97%", evoked,
                     fmt::format("{:.1f}% of {}", 100 * evoked, conversing.large_shifts),
                     conversing.large_shifts > 0 && within_relative(evoked, 0.97, 0.10)});
  // The saccade profile's peak velocity at the run's mean amplitude, against the main sequence.
  const double amplitude = conversing.mean_shift_deg();
  const double peak = gaze::half_cosine_peak_velocity_deg_s(amplitude, gaze::saccade_duration_ms(amplitude, preset.dyn));
  const double main_sequence = gaze::main_sequence_peak_velocity_deg_s(amplitude);
  if (preset.dynamics)
    figures.push_back({fmt::format("saccade peak velocity at {:.0f}° (model)", amplitude), "main sequence (REM)",
                       fmt::format("≈ {:.0f}°/s", main_sequence), peak, fmt::format("{:.0f}°/s", peak),
                       within_relative(peak, main_sequence, 0.10)});
  return figures;
}

std::string check_text(const ReportRow& r, RunMode mode) {
  if (!r.judged) return "too little time to judge";
  std::string check = r.share_ok ? "share ok" : "SHARE OFF";
  if (mode == RunMode::Hold) check += r.look_ok ? ", look ok" : ", LOOK OFF";
  return check;
}

std::string format_table(const std::vector<ReportRow>& rows, RunMode mode) {
  std::string out;
  out += fmt::format("{:<8} {:<13} {:>7} {:>5} {:>15} {:>7} {:>13} {:>6} {:>9} {:>9} {:>7} {:>8}  {}\n",
                     "preset", "state", "time", "R", "share at partner", "L ms", "mean look ms",
                     "looks", "censored", "averted", "sacc/min", "blink/min", "check");
  out += fmt::format("{:<8} {:<13} {:>7} {:>5} {:>15} {:>7} {:>13} {:>6} {:>9} {:>9} {:>7} {:>8}\n",
                     "", "", "min", "", "(± tolerance)", "", "", "", "", "ms", "(mean °)", "");
  for (const ReportRow& r : rows) {
    const StateStats& s = r.stats;
    // No looks, no mean: "–", as the JSON's null.
    const std::string mean_look = s.looks > 0 ? fmt::format("{:.0f}", s.mean_look_ms()) : "–";
    const std::string averted = s.averts > 0 ? fmt::format("{:.0f}", s.mean_averted_ms()) : "–";
    out += fmt::format("{:<8} {:<13} {:>7.1f} {:>5.2f} {:>7.3f} ± {:<5.3f} {:>7.0f} {:>13} {:>6} {:>9} {:>9} "
                       "{:>4.1f} ({:>4.1f}) {:>6.1f}  {}\n",
                       r.preset, gaze::speech_state_name(r.state), s.time_s / 60.0, r.share_R, s.share(),
                       r.share_tolerance, r.mean_look_target_ms, mean_look, s.looks, s.censored_looks, averted,
                       s.per_min(s.shifts), s.mean_shift_deg(), s.per_min(s.blinks), check_text(r, mode));
  }
  if (mode == RunMode::Timeline)
    out += "mean look: complete looks only; looks cut by a state change are counted as censored.\n";
  return out;
}

std::string format_human_figures(const std::string& preset, const std::vector<HumanFigure>& figures) {
  std::string out = fmt::format("preset {} against human figures (GAZE_MODEL.md §5, within 10%):\n", preset);
  for (const HumanFigure& f : figures)
    out += fmt::format("  {:<42} {:>10}  measured {:<14} {:<4} ({})\n", f.name, f.target_text,
                       f.measured_text, f.ok ? "ok" : "OFF", f.source);
  return out;
}

std::string format_json(const std::vector<ReportRow>& rows,
                        const std::vector<std::pair<std::string, std::vector<HumanFigure>>>& figures) {
  const RunMode mode = !rows.empty() && rows.front().look_tolerance > 0.0 ? RunMode::Hold : RunMode::Timeline;
  const auto verdict = [](bool judged, bool ok) { return judged ? (ok ? "true" : "false") : "null"; };
  std::string out = "{\n  \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& r = rows[i];
    const StateStats& s = r.stats;
    out += fmt::format(
        "    {{\"preset\": \"{}\", \"state\": \"{}\", \"R\": {}, \"L_ms\": {}, \"share_at_partner\": {}, "
        "\"share_tolerance\": {}, \"mean_look_ms\": {}, \"looks\": {}, \"censored_looks\": {}, "
        "\"mean_averted_ms\": {}, \"saccades_per_min\": {}, \"mean_saccade_deg\": {}, "
        "\"blinks_per_min\": {}, \"time_s\": {}, \"judged\": {}, \"share_ok\": {}, \"look_tolerance\": {}, "
        "\"look_ok\": {}, \"check\": \"{}\"}}{}\n",
        r.preset, gaze::speech_state_name(r.state), json_number(r.share_R), json_number(r.mean_look_target_ms),
        json_number(s.share()), json_number(r.share_tolerance),
        s.looks > 0 ? json_number(s.mean_look_ms()) : "null", s.looks, s.censored_looks,
        s.averts > 0 ? json_number(s.mean_averted_ms()) : "null", json_number(s.per_min(s.shifts)),
        json_number(s.mean_shift_deg()), json_number(s.per_min(s.blinks)), json_number(s.time_s), r.judged,
        verdict(r.judged, r.share_ok), mode == RunMode::Hold ? json_number(r.look_tolerance) : "null",
        mode == RunMode::Hold ? verdict(r.judged, r.look_ok) : "null", check_text(r, mode),
        i + 1 < rows.size() ? "," : "");
  }
  out += "  ],\n  \"human_figures\": [\n";
  std::vector<std::string> items;
  for (const auto& [preset, list] : figures)
    for (const HumanFigure& f : list)
      items.push_back(fmt::format("    {{\"preset\": \"{}\", \"figure\": \"{}\", \"source\": \"{}\", \"target\": \"{}\", "
                                  "\"measured\": {}, \"measured_text\": \"{}\", \"ok\": {}}}",
                                  preset, f.name, f.source, f.target_text, json_number(f.measured), f.measured_text,
                                  f.ok));
  for (std::size_t i = 0; i < items.size(); ++i) out += items[i] + (i + 1 < items.size() ? ",\n" : "\n");
  out += "  ]\n}\n";
  return out;
}

}  // namespace mesen::app
