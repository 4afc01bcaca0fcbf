// `mesen make-conversation`: a labelled two-mic test conversation (espeak-ng voices, crosstalk,
// noise) as a 2-channel audio file and RTTM labels read off the dry tracks.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/outputs.hpp"
#include "cli/progress.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/conversation_audio.hpp"
#include "mesen/speech/rttm.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::string out_audio, out_labels, voices, dry_dir, noise = "pink";
  double minutes = 2.0, crosstalk_db = -12.0, snr_db = 20.0, delay_ms = 0.0;
  std::uint64_t seed = 1;
  bool quiet = false;
};

speech::AudioFormat format_of(const std::string& path, const std::string& option) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".flac") return speech::AudioFormat::Flac16;
  if (ext == ".wav") return speech::AudioFormat::Wav16;
  throw cli::UsageError(fmt::format("{} '{}': write .flac or .wav", option, path));
}

// "a,b" → two voices; pitch and rate keep the seat's defaults, so "en-gb,en-gb+f4" still sounds
// like two people.
void set_voices(speech::ConversationAudioParams& params, const std::string& list) {
  if (list.empty()) return;
  const std::size_t comma = list.find(',');
  if (comma == std::string::npos || list.find(',', comma + 1) != std::string::npos || comma == 0 ||
      comma + 1 == list.size())
    throw cli::UsageError(fmt::format("--voices '{}': give two espeak-ng voices, as in en-us,en-us+f3", list));
  params.voices[0].name = list.substr(0, comma);
  params.voices[1].name = list.substr(comma + 1);
}

void write_labels(const std::string& path, const speech::VoiceActivity& labels, const std::string& file_id) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error(fmt::format("--out-labels '{}': cannot create it", path));
  speech::write_rttm(file, labels, file_id);
  if (!file.flush()) throw std::runtime_error(fmt::format("--out-labels '{}': write failed (disk full?)", path));
}

void write_dry(const std::string& dir, const speech::ConversationAudio& audio) {  // dir made by run()
  for (int k = 0; k < 2; ++k)
    speech::write_audio_file((std::filesystem::path(dir) / fmt::format("seat{}.flac", k)).string(), audio.dry[k],
                             speech::AudioFormat::Flac16);
}

std::string summary_of(const speech::ConversationAudio& audio, const speech::ConversationAudioParams& params) {
  const speech::ConversationSummary s = speech::summarise(audio);
  return fmt::format(
      "{:.1f} s of conversation ({} and {}): seat0 speaks {:.0f}% of the time, seat1 {:.0f}%; both at once "
      "{:.1f}% of the speech time ({} of {} turn changes overlap); {} turns, {} of them ≥ 5 s; {} backchannels. "
      "Mic gains {:+.1f} / {:+.1f} dB, crosstalk {:.1f} dB delayed {:.2f} / {:.2f} ms, SNR {:.1f} dB "
      "({} noise at {:.1f} / {:.1f} dBFS), speech at {:.1f} dBFS.\n",
      s.length_s, params.voices[0].name, params.voices[1].name, 100.0 * s.speech_share[0],
      100.0 * s.speech_share[1], 100.0 * s.overlap_share, s.overlapping_turn_changes, std::max(s.turns - 1, 0),
      s.turns, s.turns_over_5s, s.backchannels, audio.mic_gain_db[0], audio.mic_gain_db[1], audio.crosstalk_db,
      audio.crosstalk_delay_ms[0], audio.crosstalk_delay_ms[1], audio.snr_db,
      params.noise == speech::NoiseColour::Pink ? "pink" : "white", audio.noise_dbfs[0], audio.noise_dbfs[1],
      params.speech_level_dbfs);
}

void run(const Args& args) {
  cli::check_output_file("--out-audio", args.out_audio, {".flac", ".wav"});
  cli::check_output_file("--out-labels", args.out_labels, {".rttm"});
  if (!args.dry_dir.empty()) cli::prepare_output_dir("--dry-dir", args.dry_dir);
  const speech::AudioFormat format = format_of(args.out_audio, "--out-audio");
  speech::ConversationAudioParams params;
  params.shape.length_s = args.minutes * 60.0;
  params.shape.seed = args.seed;
  params.crosstalk_db = args.crosstalk_db;
  params.snr_db = args.snr_db;
  if (args.delay_ms > 0.0) params.delay_min_ms = params.delay_max_ms = args.delay_ms;
  params.noise = args.noise == "white" ? speech::NoiseColour::White : speech::NoiseColour::Pink;
  set_voices(params, args.voices);

  cli::Progress progress = cli::Progress::on_stderr("make-conversation", args.quiet);
  params.on_progress = [&](double fraction) { progress.update(fraction); };
  const speech::ConversationAudio audio = speech::make_conversation_audio(params);
  progress.finish();
  speech::write_audio_file(args.out_audio, audio.mix, format);
  write_labels(args.out_labels, audio.labels, std::filesystem::path(args.out_audio).stem().string());
  if (!args.dry_dir.empty()) write_dry(args.dry_dir, audio);
  fmt::print("{}", summary_of(audio, params));
}

}  // namespace

void add_make_conversation_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "make-conversation",
      "Make a labelled two-mic test conversation: espeak-ng voices, crosstalk, noise; RTTM labels from the dry tracks");
  cmd->add_option("--out-audio", args->out_audio, "2-channel audio file to write (.flac or .wav, 16-bit)")
      ->required();
  cmd->add_option("--out-labels", args->out_labels, "RTTM labels to write (seat0, seat1)")->required();
  cmd->add_option("--minutes", args->minutes, "length [min]")->check(cli::finite_in(0.05, 240.0))->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the timeline, the sentences, the gains and the noise")
      ->check(cli::seed_value())
      ->capture_default_str();
  cmd->add_option("--crosstalk-db", args->crosstalk_db, "gain g of the other voice in each mic [dB]")
      ->check(cli::finite_in(-30.0, -6.0))->capture_default_str();
  cmd->add_option("--snr-db", args->snr_db, "own voice's active level over the noise in each mic [dB]")
      ->check(cli::finite_in(0.0, 60.0))->capture_default_str();
  cmd->add_option("--delay-ms", args->delay_ms, "crosstalk delay [ms] (default: drawn per mic in 2–6 ms)")
      ->check(cli::finite_in(2.0, 6.0));
  cmd->add_option("--noise", args->noise, "noise colour")->check(CLI::IsMember({"pink", "white"}))
      ->capture_default_str();
  cmd->add_option("--voices", args->voices, "two espeak-ng voices, seat0,seat1 (default en-us,en-us+f3)");
  cmd->add_flag("--quiet", args->quiet, "no progress line on stderr");
  cmd->add_option("--dry-dir", args->dry_dir, "also write each seat's dry voice there (seat0.flac, seat1.flac)");
  cli::examples(cmd, {"mesen make-conversation --out-audio talk.flac --out-labels talk.rttm --minutes 2", "mesen make-conversation --out-audio talk.wav --out-labels talk.rttm --snr-db 20 --seed 3"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
