// `mesen make-conversation`: a labelled test conversation, a mic per seat (espeak-ng voices,
// crosstalk, noise), as an audio file of a channel per seat and RTTM labels read off the dry tracks.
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
  std::string out_audio, out_labels, voices, dry_dir, noise = "pink", lines = "small-talk";
  double minutes = 2.0, crosstalk_db = -12.0, snr_db = 20.0, delay_ms = 0.0;
  std::uint64_t seed = 1;
  int seats = 2;
  bool quiet = false;
};

speech::AudioFormat format_of(const std::string& path, const std::string& option) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".flac") return speech::AudioFormat::Flac16;
  if (ext == ".wav") return speech::AudioFormat::Wav16;
  throw cli::UsageError(fmt::format("{} '{}': write .flac or .wav", option, path));
}

// "a,b" → a voice per seat; pitch and rate keep the seat's defaults, so "en-gb,en-gb+f4" still
// sounds like two people.
void set_voices(speech::ConversationAudioParams& params, const std::string& list, int seats) {
  if (list.empty()) return;
  std::vector<std::string> names;
  for (std::size_t at = 0;;) {
    const std::size_t comma = list.find(',', at);
    names.push_back(list.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  const bool empty_name = std::any_of(names.begin(), names.end(), [](const std::string& n) { return n.empty(); });
  if (names.size() != static_cast<std::size_t>(seats) || empty_name)
    throw cli::UsageError(fmt::format("--voices '{}': give {} espeak-ng voices, one per seat, as in {}", list, seats,
                                      seats == 2 ? "en-us,en-us+f3" : "en-us,en-us+f3,en-us+m3"));
  for (std::size_t k = 0; k < names.size(); ++k) params.voices[k].name = names[k];
}

// "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k)
    out += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return out;
}

// "4.52 / 4.38" with one delay per mic (two seats); "2.10–5.84" over every pair with more.
std::string delays_of(const speech::ConversationAudio& audio) {
  const std::size_t n = audio.crosstalk_delay_ms.size();
  if (n == 2) return fmt::format("{:.2f} / {:.2f}", audio.crosstalk_delay_ms[0][1], audio.crosstalk_delay_ms[1][0]);
  double lo = 1e9, hi = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      if (j != k) lo = std::min(lo, audio.crosstalk_delay_ms[k][j]), hi = std::max(hi, audio.crosstalk_delay_ms[k][j]);
  return fmt::format("{:.2f}–{:.2f}", lo, hi);
}

std::string slashed(const std::vector<double>& values, const char* form) {
  std::string out;
  for (std::size_t k = 0; k < values.size(); ++k) out += (k == 0 ? "" : " / ") + fmt::format(fmt::runtime(form), values[k]);
  return out;
}

void write_labels(const std::string& path, const speech::VoiceActivity& labels, const std::string& file_id) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error(fmt::format("--out-labels '{}': cannot create it", path));
  speech::write_rttm(file, labels, file_id);
  if (!file.flush()) throw std::runtime_error(fmt::format("--out-labels '{}': write failed (disk full?)", path));
}

void write_dry(const std::string& dir, const speech::ConversationAudio& audio) {  // dir made by run()
  for (std::size_t k = 0; k < audio.dry.size(); ++k)
    speech::write_audio_file((std::filesystem::path(dir) / fmt::format("seat{}.flac", k)).string(), audio.dry[k],
                             speech::AudioFormat::Flac16);
}

const char* noise_name(speech::NoiseColour c) {
  return c == speech::NoiseColour::Pink ? "pink" : c == speech::NoiseColour::Brown ? "brown" : "white";
}

std::string summary_of(const speech::ConversationAudio& audio, const speech::ConversationAudioParams& params) {
  const speech::ConversationSummary s = speech::summarise(audio);
  std::vector<std::string> voices, shares;
  for (std::size_t k = 0; k < s.speech_share.size(); ++k) {
    voices.push_back(params.voices[k].name);
    shares.push_back(k == 0 ? fmt::format("seat{} speaks {:.0f}% of the time", k, 100.0 * s.speech_share[k])
                            : fmt::format("seat{} {:.0f}%", k, 100.0 * s.speech_share[k]));
  }
  std::string shares_text;
  for (std::size_t k = 0; k < shares.size(); ++k) shares_text += (k == 0 ? "" : ", ") + shares[k];
  return fmt::format(
      "{:.1f} s of conversation ({}): {}; {} at once "
      "{:.1f}% of the speech time ({} of {} turn changes overlap); {} turns, {} of them ≥ 5 s; {} backchannels. "
      "Mic gains {} dB, crosstalk {:.1f} dB delayed {} ms, SNR {:.1f} dB "
      "({} noise at {} dBFS), speech at {:.1f} dBFS.\n",
      s.length_s, listed(voices), shares_text, shares.size() == 2 ? "both" : "two or more", 100.0 * s.overlap_share,
      s.overlapping_turn_changes, std::max(s.turns - 1, 0), s.turns, s.turns_over_5s, s.backchannels,
      slashed(audio.mic_gain_db, "{:+.1f}"), audio.crosstalk_db, delays_of(audio), audio.snr_db,
      noise_name(params.noise), slashed(audio.noise_dbfs, "{:.1f}"),
      params.speech_level_dbfs);
}

void run(const Args& args) {
  cli::check_output_file("--out-audio", args.out_audio, {".flac", ".wav"});
  cli::check_output_file("--out-labels", args.out_labels, {".rttm"});
  if (!args.dry_dir.empty()) cli::prepare_output_dir("--dry-dir", args.dry_dir);
  const speech::AudioFormat format = format_of(args.out_audio, "--out-audio");
  speech::ConversationAudioParams params;
  params.shape.seats = args.seats;
  params.shape.length_s = args.minutes * 60.0;
  params.shape.seed = args.seed;
  params.crosstalk_db = args.crosstalk_db;
  params.snr_db = args.snr_db;
  if (args.delay_ms > 0.0) params.delay_min_ms = params.delay_max_ms = args.delay_ms;
  params.noise = args.noise == "white"   ? speech::NoiseColour::White
                 : args.noise == "brown" ? speech::NoiseColour::Brown
                                         : speech::NoiseColour::Pink;
  set_voices(params, args.voices, args.seats);
  params.lines = args.lines == "fricative-starts" ? speech::LineSet::fricative_starts : speech::LineSet::small_talk;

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
      "Make a labelled test conversation, a mic per seat: espeak-ng voices, crosstalk, noise; RTTM labels from the "
      "dry tracks");
  cmd->add_option("--out-audio", args->out_audio, "audio file to write, a channel per seat (.flac or .wav, 16-bit)")
      ->required();
  cmd->add_option("--out-labels", args->out_labels, "RTTM labels to write (seat0, seat1, …)")->required();
  cmd->add_option("--seats", args->seats, "seats, each with its own voice and mic")
      ->check(cli::integer_in(2, 4))
      ->capture_default_str();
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
  cmd->add_option("--noise", args->noise, "noise colour (brown: a room's low rumble)")
      ->check(CLI::IsMember({"pink", "white", "brown"}))
      ->capture_default_str();
  cmd->add_option("--voices", args->voices,
                  "an espeak-ng voice per seat, seat0,seat1,… (default en-us,en-us+f3,en-us+m3,en-us+f2)");
  cmd->add_option("--lines", args->lines,
                  "what they say: small-talk, or fricative-starts (every sentence begins with /s/, /h/, /f/: late "
                  "onsets for a broadband detector)")
      ->check(CLI::IsMember({"small-talk", "fricative-starts"}))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress line on stderr");
  cmd->add_option("--dry-dir", args->dry_dir, "also write each seat's dry voice there (seat0.flac, seat1.flac, …)");
  cli::examples(cmd, {"mesen make-conversation --out-audio talk.flac --out-labels talk.rttm --minutes 2", "mesen make-conversation --out-audio talk.wav --out-labels talk.rttm --snr-db 20 --seed 3",
                      "mesen make-conversation --seats 3 --out-audio three.flac --out-labels three.rttm --minutes 1"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
