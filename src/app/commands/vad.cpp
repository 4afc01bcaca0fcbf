// `mesen vad` and `mesen vad-eval`: detected speech per seat as RTTM, and its score against
// labels beside WebRTC's VAD and "loudest channel wins".
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/examples.hpp"
#include "cli/outputs.hpp"
#include "cli/usage_error.hpp"
#include "commands/commands.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/baseline_vads.hpp"
#include "mesen/speech/rttm.hpp"
#include "mesen/speech/speaker_detector.hpp"
#include "mesen/speech/vad_evaluation.hpp"

namespace mesen::app {
namespace {

speech::AudioClip read_conversation(const std::string& path) {
  speech::AudioClip clip = cli::reading_input([&] { return speech::read_audio_file(path); });
  if (clip.channels < 2)
    throw cli::UsageError(fmt::format("audio file '{}': {} channel; vad needs one channel per seat (two or more)",
                                         path, clip.channels));
  if (clip.length_s() < 0.05)
    throw cli::UsageError(fmt::format("audio file '{}': {:.0f} ms is too short to detect speech in", path,
                                         clip.length_s() * 1000.0));
  return clip;
}

void run_vad(const std::string& audio, const std::string& out) {
  if (!out.empty()) cli::check_output_file("--out", out, {".rttm"});
  const speech::AudioClip clip = read_conversation(audio);
  const speech::Detection detection = speech::detect(clip);
  const std::string file_id = std::filesystem::path(audio).stem().string();
  if (out.empty()) {
    std::ostringstream text;
    speech::write_rttm(text, detection.activity, file_id);
    fmt::print("{}", text.str());
    return;
  }
  std::ofstream file(out);
  if (!file) throw std::runtime_error(fmt::format("--out '{}': cannot create it", out));
  speech::write_rttm(file, detection.activity, file_id);
  if (!file.flush()) throw std::runtime_error(fmt::format("--out '{}': write failed (disk full?)", out));
}

struct Method {
  std::string name;
  std::vector<speech::SeatScore> scores;
};

std::string json_of(const std::vector<Method>& methods) {
  std::string out = "{\n";
  const std::size_t seats = methods.front().scores.size();
  for (std::size_t k = 0; k < seats; ++k) {
    out += fmt::format("  \"seat{}\": {{\n", k);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const speech::SeatScore& s = methods[m].scores[k];
      out += fmt::format(
          "    \"{}\": {{\"precision\": {:.4f}, \"recall\": {:.4f}, \"f1\": {:.4f}, \"miss\": {:.4f}, "
          "\"false_alarm\": {:.4f}, \"crosstalk_false_alarm\": {:.4f}, \"onset_median_ms\": {:.1f}, "
          "\"onset_p95_ms\": {:.1f}, \"offset_median_ms\": {:.1f}, \"offset_p95_ms\": {:.1f}, "
          "\"flips_per_min\": {:.2f}, \"onsets_matched\": {}, \"onsets_labelled\": {}}}{}\n",
          methods[m].name, s.precision, s.recall, s.f1, s.miss, s.false_alarm, s.crosstalk_false_alarm,
          s.onset_median_ms, s.onset_p95_ms, s.offset_median_ms, s.offset_p95_ms, s.flips_per_min,
          s.onsets_matched, s.onsets_labelled, m + 1 < methods.size() ? "," : "");
    }
    out += fmt::format("  }}{}\n", k + 1 < seats ? "," : "");
  }
  return out + "}\n";
}

std::string table_of(const std::vector<Method>& methods) {
  std::string out = fmt::format("{:<6} {:<16} {:>6} {:>6} {:>6} {:>6} {:>7} {:>9} {:>14} {:>10} {:>9}\n", "seat",
                                "method", "prec", "recall", "F1", "miss", "FA", "xtalk FA", "onset med/p95",
                                "offset med", "flips/min");
  for (std::size_t k = 0; k < methods.front().scores.size(); ++k)
    for (const Method& m : methods) {
      const speech::SeatScore& s = m.scores[k];
      out += fmt::format("seat{:<2} {:<16} {:>6.3f} {:>6.3f} {:>6.3f} {:>5.1f}% {:>6.1f}% {:>8.2f}% {:>6.0f}/{:<4.0f}ms {:>8.0f}ms {:>9.1f}\n",
                         k, m.name, s.precision, s.recall, s.f1, 100 * s.miss, 100 * s.false_alarm,
                         100 * s.crosstalk_false_alarm, s.onset_median_ms, s.onset_p95_ms, s.offset_median_ms,
                         s.flips_per_min);
    }
  return out;
}

// Scoring labels of another recording gives numbers that mean nothing: say so on stderr (the
// scores still print: a renamed file may be the right one).
void warn_if_labels_are_of_another_recording(const std::string& audio, const std::string& labels_path,
                                             const speech::VoiceActivity& labels, double audio_length_s) {
  const std::string audio_id = std::filesystem::path(audio).stem().string();
  const std::vector<std::string> ids = speech::rttm_file_ids(labels_path);
  if (!ids.empty() && std::find(ids.begin(), ids.end(), audio_id) == ids.end())
    fmt::print(stderr, "warning: labels file '{}' is for '{}', not '{}' (the audio's name): labels of another recording?\n",
               labels_path, fmt::join(ids, "', '"), audio_id);
  constexpr double slack_s = 0.5;
  if (labels.length_s > audio_length_s + slack_s)
    fmt::print(stderr, "warning: the labels in '{}' run to {:.1f} s, past the end of '{}' ({:.1f} s)\n", labels_path,
               labels.length_s, audio, audio_length_s);
}

void run_vad_eval(const std::string& audio, const std::string& labels_path, bool json) {
  const speech::AudioClip clip = read_conversation(audio);
  const speech::VoiceActivity labels = cli::reading_input([&] { return speech::read_rttm(labels_path); });
  if (labels.seats() > clip.channels)
    throw cli::UsageError(fmt::format("labels file '{}' names {} seats but '{}' has {} channels", labels_path,
                                         labels.seats(), audio, clip.channels));
  const double length_s = clip.length_s();
  warn_if_labels_are_of_another_recording(audio, labels_path, labels, length_s);
  std::vector<Method> methods;
  methods.push_back({"mesen", speech::score(labels, speech::detect(clip).activity, length_s)});
  methods.push_back({"loudest-wins", speech::score(labels, speech::loudest_channel_wins(clip), length_s)});
  methods.push_back({"webrtc-vad", speech::score(labels, speech::webrtc_vad(clip), length_s)});
  if (json) {
    fmt::print("{}", json_of(methods));
    return;
  }
  fmt::print("vad-eval: '{}' ({:.1f} s, {} channels at {} Hz) against '{}'\n\n{}", audio, length_s, clip.channels,
             clip.sample_rate_hz, labels_path, table_of(methods));
  fmt::print("\nFA: detected outside labelled speech; xtalk FA: detected while only another seat speaks;\n"
             "onset/offset: latency of the detected edge after the labelled one.\n");
}

}  // namespace

void add_vad_commands(CLI::App& app) {
  auto audio = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* vad = app.add_subcommand("vad", "Detect who speaks in a multi-channel recording (one mic per seat); "
                                            "write RTTM");
  vad->add_option("--audio", *audio, "WAV or FLAC, channel k = seat k's mic")->required()->check(CLI::ExistingFile);
  vad->add_option("--out", *out, "RTTM file to write (default: standard output)");
  cli::examples(vad, {"mesen vad --audio assets/conversation/two_mics.flac --out labels.rttm"});
  vad->callback([audio, out] { run_vad(*audio, *out); });

  auto eval_audio = std::make_shared<std::string>();
  auto labels = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* eval = app.add_subcommand(
      "vad-eval", "Score mesen's speaker detection against RTTM labels, beside WebRTC's VAD and "
                  "'loudest channel wins'");
  eval->add_option("--audio", *eval_audio, "WAV or FLAC, channel k = seat k's mic")->required()->check(CLI::ExistingFile);
  eval->add_option("--labels", *labels, "RTTM labels (speakers seat0, seat1, …)")->required()->check(CLI::ExistingFile);
  eval->add_flag("--json", *json, "print the figures as JSON");
  cli::examples(eval, {"mesen vad-eval --audio assets/conversation/two_mics.flac --labels assets/conversation/two_mics.rttm"});
  eval->callback([eval_audio, labels, json] { run_vad_eval(*eval_audio, *labels, *json); });
}

}  // namespace mesen::app
