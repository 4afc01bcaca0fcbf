// Conversation audio, a mic per seat (see the header): speech fitted into the generated turns, dry
// tracks, the mic mix and labels read off the dry tracks.
#include "mesen/speech/conversation_audio.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "conversation_lines.hpp"
#include "mesen/random/rng.hpp"
#include "mesen/speech/audio_file.hpp"

namespace mesen::speech {
namespace {

// Parts of the seed (random::derive_seed) for each random stream, so that adding a draw to one
// stream leaves the others alone.
constexpr std::uint64_t kLinesPart = 0x11e5;   // + seat
constexpr std::uint64_t kPausePart = 0x9a05e;  // + seat
constexpr std::uint64_t kMicPart = 0x3c;
constexpr std::uint64_t kNoisePart = 0x4015e;  // + mic

constexpr double kBackchannelMax_s = 1.0;  // the generator's turns are ≥ 1 s, its backchannels < 1 s
constexpr double kSilence = 1e-3;          // −60 dBFS: where an utterance starts and ends
constexpr double kFade_s = 0.02;           // fade-out where a sentence is cut at a word
constexpr int kFitTries = 8;               // sentences tried for the rest of a turn
constexpr int kMaxSeats = 4;               // a talk show's panel; the noise and crosstalk model holds for more

double db_to_gain(double db) { return std::pow(10.0, db / 20.0); }
double power_db(double power) { return power > 1e-20 ? 10.0 * std::log10(power) : -200.0; }

void check(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate(const ConversationAudioParams& p) {
  check(p.shape.seats >= 2 && p.shape.seats <= kMaxSeats,
        fmt::format("conversation audio: {} seats; it is made for 2 to {}", p.shape.seats, kMaxSeats));
  check(p.voices.size() >= static_cast<std::size_t>(p.shape.seats),
        fmt::format("conversation audio: {} voices for {} seats; each seat needs its own", p.voices.size(),
                    p.shape.seats));
  check(std::isfinite(p.shape.length_s) && p.shape.length_s > 0.0 && p.shape.length_s <= 4 * 3600.0,
        fmt::format("conversation audio: length {} s is outside (0 s, 4 h]", p.shape.length_s));
  check(p.sample_rate_hz >= 8000 && p.sample_rate_hz <= 192000,
        fmt::format("conversation audio: sample rate {} Hz is outside 8–192 kHz", p.sample_rate_hz));
  check(std::isfinite(p.crosstalk_db) && p.crosstalk_db <= 0.0,
        fmt::format("conversation audio: crosstalk {} dB must be ≤ 0 dB (the other voice is quieter)",
                    p.crosstalk_db));
  check(p.delay_min_ms >= 0.0 && p.delay_max_ms >= p.delay_min_ms && p.delay_max_ms <= 50.0,
        fmt::format("conversation audio: crosstalk delay {}–{} ms must be an increasing range within 0–50 ms",
                    p.delay_min_ms, p.delay_max_ms));
  check(p.mic_mismatch_db >= 0.0 && p.mic_mismatch_db <= 24.0,
        fmt::format("conversation audio: mic mismatch {} dB is outside 0–24 dB", p.mic_mismatch_db));
  check(std::isfinite(p.snr_db), "conversation audio: the SNR must be a number");
  check(std::isfinite(p.speech_level_dbfs) && p.speech_level_dbfs <= -6.0,
        fmt::format("conversation audio: speech level {} dBFS leaves no headroom (≤ −6 dBFS)", p.speech_level_dbfs));
  check(p.sentence_pause_min_s >= 0.0 && p.sentence_pause_max_s >= p.sentence_pause_min_s,
        "conversation audio: the pause between sentences must be an increasing range ≥ 0 s");
}

// An utterance cut to its sound (from the first to the last sample above −60 dBFS).
struct Line {
  std::vector<float> samples;
  std::vector<std::size_t> word_starts;  // sample indices, after the first
  std::string text;
};

Line trimmed(const Utterance& u, std::string text) {
  const std::vector<float>& s = u.audio.samples;
  auto loud = [](float x) { return std::abs(x) > kSilence; };
  const auto first = std::find_if(s.begin(), s.end(), loud);
  const auto last = std::find_if(s.rbegin(), s.rend(), loud).base();
  Line line;
  line.text = std::move(text);
  if (first >= last) return line;
  line.samples.assign(first, last);
  const std::size_t offset = static_cast<std::size_t>(first - s.begin());
  for (const double t : u.word_starts_s) {
    const auto at = static_cast<std::size_t>(std::lround(t * u.audio.sample_rate_hz));
    if (at > offset && at - offset < line.samples.size()) line.word_starts.push_back(at - offset);
  }
  return line;
}

// Synthesizes each (seat, line) once.
class Voices {
 public:
  explicit Voices(const ConversationAudioParams& p) : params_(p) {}

  const Line& get(int seat, std::size_t id) {
    const auto key = std::make_pair(seat, id);
    if (auto found = cache_.find(key); found != cache_.end()) return found->second;
    const auto sentences = lines::sentences(params_.lines);
    const std::string text(id < sentences.size() ? sentences[id] : lines::backchannels()[id - sentences.size()]);
    const Utterance u = synthesize(params_.voices[seat], text, params_.espeak_data_path);
    if (rate_hz_ == 0) rate_hz_ = u.audio.sample_rate_hz;
    if (u.audio.sample_rate_hz != rate_hz_)
      throw SynthError(fmt::format("espeak-ng voice '{}': it speaks at {} Hz, the other at {} Hz",
                                   params_.voices[seat].name, u.audio.sample_rate_hz, rate_hz_));
    return cache_.emplace(key, trimmed(u, text)).first->second;
  }
  int rate_hz() {
    if (rate_hz_ == 0) get(0, lines::sentences(params_.lines).size());  // a backchannel: quick to say
    return rate_hz_;
  }

 private:
  const ConversationAudioParams& params_;
  std::map<std::pair<int, std::size_t>, Line> cache_;
  int rate_hz_ = 0;
};

// About how long espeak-ng takes to say a sentence: its rate is in words per minute, and its
// words come out a little shorter than that on average; commas and full stops add pauses.
double guess_length_s(std::size_t id, const VoiceSpec& voice, LineSet set) {
  const std::string_view text = lines::sentences(set)[id];
  const auto words = 1 + std::count(text.begin(), text.end(), ' ');
  const auto pauses = std::count_if(text.begin(), text.end(), [](char c) { return c == ',' || c == '.'; });
  return 0.8 * 60.0 * static_cast<double>(words) / voice.rate_wpm + 0.15 * static_cast<double>(pauses);
}

// Sentences in a shuffled order, reshuffled when used up, so a seat rarely repeats itself.
class Deck {
 public:
  Deck(std::size_t size, std::uint64_t seed) : order_(size), rng_(seed) { shuffle(); }
  std::size_t next() {
    if (at_ == order_.size()) shuffle();
    return order_[at_++];
  }

 private:
  void shuffle() {
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    for (std::size_t i = order_.size(); i > 1; --i)  // Fisher–Yates with our own Rng
      std::swap(order_[i - 1], order_[static_cast<std::size_t>(rng_.uniform01() * static_cast<double>(i))]);
    at_ = 0;
  }
  std::vector<std::size_t> order_;
  random::Rng rng_;
  std::size_t at_ = 0;
};

// Adds samples into a track from `at`, fading out over the last fade samples.
void place(std::vector<float>& track, std::size_t at, const std::vector<float>& samples, std::size_t count,
           std::size_t fade) {
  count = std::min({count, samples.size(), track.size() > at ? track.size() - at : std::size_t{0}});
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t left = count - i;
    const float gain = left < fade ? static_cast<float>(left) / static_cast<float>(fade) : 1.0f;
    track[at + i] += samples[i] * gain;
  }
}

struct SeatRender {
  std::vector<float> track;  // at espeak's rate
  std::vector<RenderedTurn> turns;
};

// Fills one seat's planned intervals with speech: a backchannel at the start of a short
// interval; sentences one after another in a turn while one of the next few from the deck fits,
// then one cut at a word when more than 0.8 s is left (or when nothing fits at all), so turns
// end by their planned end; a turn the other seat breaks into talks on into the overlap.
SeatRender render_seat(int seat, const ConversationAudioParams& p, const VoiceActivity& plan, Voices& voices) {
  const int rate = voices.rate_hz();
  SeatRender out;
  out.track.assign(static_cast<std::size_t>(std::ceil(plan.length_s * rate)), 0.0f);
  const std::size_t n_sentences = lines::sentences(p.lines).size();
  Deck deck(n_sentences, random::derive_seed(p.shape.seed, kLinesPart + static_cast<std::uint64_t>(seat)));
  random::Rng rng(random::derive_seed(p.shape.seed, kPausePart + static_cast<std::uint64_t>(seat)));
  const auto fade = static_cast<std::size_t>(kFade_s * rate);
  auto sample_at = [rate](double t_s) { return static_cast<std::size_t>(std::lround(t_s * rate)); };

  const auto& planned_turns = plan.per_seat[seat];
  for (size_t i = 0; i < planned_turns.size(); ++i) {
    // Progress, in shares of the time the parts take: 0.6 for the seats (a third of a seat's
    // share speaking its turns, the rest resampling and levelling them); 0.05 mixing; 0.35
    // labelling them all.
    const double share = 0.6 / p.shape.seats;
    if (p.on_progress)
      p.on_progress(share * (seat + static_cast<double>(i) / (3.0 * static_cast<double>(planned_turns.size()))));
    const Interval& planned = planned_turns[i];
    RenderedTurn turn{seat, planned.start_s, planned.start_s, planned.length_s() < kBackchannelMax_s, {}};
    if (turn.backchannel) {
      const auto pick = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(lines::backchannels().size()));
      const Line& line = voices.get(seat, n_sentences + pick);
      place(out.track, sample_at(planned.start_s), line.samples, line.samples.size(), 0);
      turn.end_s = planned.start_s + static_cast<double>(line.samples.size()) / rate;
      turn.text = line.text;
      out.turns.push_back(turn);
      continue;
    }
    // A turn another seat breaks into keeps talking until the overlap has lasted the
    // generator's shortest overlap, so the planned overlap is heard.
    double reach_s = 0.0;
    for (int other = 0; other < plan.seats(); ++other) {
      if (other == seat) continue;
      for (const Interval& o : plan.per_seat[other])
        if (o.length_s() >= kBackchannelMax_s && o.start_s > planned.start_s && o.start_s < planned.end_s)
          reach_s = std::min(o.start_s + p.shape.overlap_min_s, planned.end_s);
    }
    double cursor_s = planned.start_s;
    bool placed_any = false;
    for (;;) {
      const double room_s = planned.end_s - cursor_s;
      const bool reached = turn.end_s >= reach_s;
      if (placed_any && room_s < (reached ? 0.3 : 0.05)) break;
      // The first of a few sentences from the deck that should fit, else the first of them
      // (guessed from the text, so that only the sentence used is synthesized).
      std::size_t id = deck.next();
      for (int tries = 1; tries < kFitTries && guess_length_s(id, p.voices[seat], p.lines) > room_s; ++tries) {
        const std::size_t other = deck.next();
        if (guess_length_s(other, p.voices[seat], p.lines) <= room_s) id = other;
      }
      const Line* line = &voices.get(seat, id);
      const double length_s = static_cast<double>(line->samples.size()) / rate;
      const std::string sep = placed_any ? " " : "";
      if (length_s <= room_s) {
        place(out.track, sample_at(cursor_s), line->samples, line->samples.size(), 0);
        turn.end_s = cursor_s + length_s;
        turn.text += sep + line->text;
        placed_any = true;
        cursor_s = turn.end_s + rng.uniform(p.sentence_pause_min_s, p.sentence_pause_max_s);
        if (turn.end_s < reach_s) cursor_s = std::min(cursor_s, std::max(turn.end_s, reach_s - 0.1));
        continue;
      }
      if (reached && placed_any && room_s < 0.8) break;
      // Cut at the last word that starts in the room (at least 0.25 s in), else at the room; an
      // interrupted turn at the first word after the overlap has lasted long enough, else at the room.
      std::size_t cut = sample_at(std::max(room_s, 0.0));
      if (reached) {
        const auto before = std::upper_bound(line->word_starts.begin(), line->word_starts.end(), cut);
        if (before != line->word_starts.begin() && *(before - 1) >= sample_at(0.25)) cut = *(before - 1);
      } else {
        const auto after = std::lower_bound(line->word_starts.begin(), line->word_starts.end(),
                                            sample_at(reach_s - cursor_s));
        if (after != line->word_starts.end() && *after < cut) cut = *after;
      }
      place(out.track, sample_at(cursor_s), line->samples, cut, fade);
      turn.end_s = cursor_s + static_cast<double>(cut) / rate;
      turn.text += sep + line->text + " [cut]";
      break;
    }
    out.turns.push_back(turn);
  }
  return out;
}

// Noise in the voices' band: drawn at espeak's rate and resampled like the dry tracks, so the
// SNR is the SNR where the speech is (white noise up to 24 kHz would put half its power where
// espeak-ng has none, above 11 kHz). Pink-ish: white noise through Paul Kellet's "economy"
// three-pole filter (music-dsp mailing list, 1999; about −3 dB/octave over the speech band).
// Brown: white noise through a leaky integrator, −6 dB/octave above its corner; the pole (0.96 at
// espeak-ng's 22 050 Hz) puts the corner near 140 Hz, so the power is a room's rumble in the
// 100–500 Hz band a detector's 100 Hz high-pass keeps, not below it.
std::vector<float> make_noise(std::size_t frames, int band_rate_hz, int rate_hz, NoiseColour colour, double rms,
                              std::uint64_t seed) {
  random::Rng rng(seed);
  AudioClip band{band_rate_hz, 1, {}};
  band.samples.resize(static_cast<std::size_t>(
      std::ceil(static_cast<double>(frames) * band_rate_hz / rate_hz)) + 64);
  double b0 = 0.0, b1 = 0.0, b2 = 0.0;
  for (float& x : band.samples) {
    const double white = rng.normal(0.0, 1.0);
    if (colour == NoiseColour::White) {
      x = static_cast<float>(white);
      continue;
    }
    if (colour == NoiseColour::Brown) {
      b0 = 0.96 * b0 + white;
      x = static_cast<float>(b0);
      continue;
    }
    b0 = 0.99765 * b0 + white * 0.0990460;
    b1 = 0.96300 * b1 + white * 0.2965164;
    b2 = 0.57000 * b2 + white * 1.0526913;
    x = static_cast<float>(b0 + b1 + b2 + white * 0.1848);
  }
  std::vector<float> noise = resample(band, rate_hz).samples;
  noise.resize(frames, 0.0f);
  double power = 0.0;
  for (const float x : noise) power += static_cast<double>(x) * x;
  const double scale = frames > 0 && power > 0.0 ? rms / std::sqrt(power / static_cast<double>(frames)) : 0.0;
  for (float& x : noise) x = static_cast<float>(x * scale);
  return noise;
}

double labelled_time_s(const std::vector<Interval>& intervals) {
  double total = 0.0;
  for (const Interval& i : intervals) total += i.length_s();
  return total;
}

}  // namespace

double active_speech_level_dbfs(std::span<const float> mono, int sample_rate_hz) {
  const auto frame = static_cast<std::size_t>(std::max(1, sample_rate_hz / 100));
  std::vector<double> powers;
  for (std::size_t at = 0; at + frame <= mono.size(); at += frame) {
    double sum = 0.0;
    for (std::size_t i = at; i < at + frame; ++i) sum += static_cast<double>(mono[i]) * mono[i];
    if (sum > 0.0) powers.push_back(sum / static_cast<double>(frame));
  }
  if (powers.empty()) return -200.0;
  // Fixed point of "level = mean power of the frames above level − 15.9 dB", from above: start
  // at the loudest frame and lower the level until it holds.
  double level = *std::max_element(powers.begin(), powers.end());
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double threshold = level * std::pow(10.0, -15.9 / 10.0);
    double sum = 0.0;
    std::size_t n = 0;
    for (const double q : powers) {
      if (q < threshold) continue;
      sum += q;
      ++n;
    }
    const double next = sum / static_cast<double>(n);
    if (std::abs(next - level) <= 1e-9 * level) break;
    level = next;
  }
  return power_db(level);
}

std::vector<Interval> label_speech(const AudioClip& dry, const SpeechLabelling& labelling) {
  const auto frame = static_cast<std::size_t>(std::max(1.0, std::round(labelling.frame_s * dry.sample_rate_hz)));
  const double frame_s = static_cast<double>(frame) / dry.sample_rate_hz;
  const double threshold_db = std::max(active_speech_level_dbfs(dry.samples, dry.sample_rate_hz) -
                                           labelling.below_active_db, labelling.floor_dbfs);
  std::vector<Interval> intervals;
  const std::size_t frames = dry.frames() / frame;
  for (std::size_t f = 0; f < frames; ++f) {
    double sum = 0.0;
    for (std::size_t i = f * frame; i < (f + 1) * frame; ++i) sum += static_cast<double>(dry.samples[i]) * dry.samples[i];
    if (power_db(sum / static_cast<double>(frame)) <= threshold_db) continue;
    const double start = static_cast<double>(f) * frame_s;
    if (!intervals.empty() && intervals.back().end_s >= start - 1e-9)
      intervals.back().end_s = start + frame_s;
    else
      intervals.push_back({start, start + frame_s});
  }
  std::vector<Interval> filled;
  for (const Interval& i : intervals) {
    if (!filled.empty() && i.start_s - filled.back().end_s < labelling.fill_gap_s - 1e-9)
      filled.back().end_s = i.end_s;
    else
      filled.push_back(i);
  }
  std::erase_if(filled, [&](const Interval& i) { return i.length_s() < labelling.min_island_s - 1e-9; });
  return filled;
}

ConversationAudio make_conversation_audio(const ConversationAudioParams& p) {
  validate(p);
  const int seats = p.shape.seats;
  const auto n = static_cast<std::size_t>(seats);
  const double seat_share = 0.6 / seats;  // of the progress, as in render_seat
  ConversationAudio out;
  out.plan = generate_conversation(p.shape);
  out.crosstalk_db = p.crosstalk_db;
  out.snr_db = p.snr_db;

  Voices voices(p);
  const auto frames = static_cast<std::size_t>(std::lround(p.shape.length_s * p.sample_rate_hz));
  for (int k = 0; k < seats; ++k) {
    SeatRender seat = render_seat(k, p, out.plan, voices);
    out.turns.insert(out.turns.end(), seat.turns.begin(), seat.turns.end());
    if (p.on_progress) p.on_progress(seat_share * (k + 1.0 / 3.0));
    AudioClip at_espeak_rate{voices.rate_hz(), 1, std::move(seat.track)};
    AudioClip dry = resample(at_espeak_rate, p.sample_rate_hz);
    dry.samples.resize(frames, 0.0f);
    const double level = active_speech_level_dbfs(dry.samples, dry.sample_rate_hz);
    if (level > -200.0) {
      const auto gain = static_cast<float>(db_to_gain(p.speech_level_dbfs - level));
      for (float& x : dry.samples) x *= gain;
    }
    out.dry.push_back(std::move(dry));
  }
  std::sort(out.turns.begin(), out.turns.end(),
            [](const RenderedTurn& a, const RenderedTurn& b) { return a.start_s < b.start_s; });

  // Per mic: its gain, then the delay from each other seat in seat order (with two seats, one
  // delay per mic, drawn as the two-mic generator always drew it, so its files stay the same).
  random::Rng mic_rng(random::derive_seed(p.shape.seed, kMicPart));
  std::vector<std::vector<std::size_t>> delay(n, std::vector<std::size_t>(n, 0));
  out.mic_gain_db.assign(n, 0.0);
  out.noise_dbfs.assign(n, 0.0);
  out.crosstalk_delay_ms.assign(n, std::vector<double>(n, 0.0));
  for (std::size_t k = 0; k < n; ++k) {
    out.mic_gain_db[k] = mic_rng.uniform(-0.5, 0.5) * p.mic_mismatch_db;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k) continue;
      const double delay_ms = p.delay_max_ms > p.delay_min_ms ? mic_rng.uniform(p.delay_min_ms, p.delay_max_ms)
                                                              : p.delay_min_ms;
      delay[k][j] = static_cast<std::size_t>(std::lround(delay_ms * 1e-3 * p.sample_rate_hz));
      out.crosstalk_delay_ms[k][j] = 1e3 * static_cast<double>(delay[k][j]) / p.sample_rate_hz;
    }
    out.noise_dbfs[k] = p.speech_level_dbfs + out.mic_gain_db[k] - p.snr_db;
  }

  if (p.on_progress) p.on_progress(0.6);
  out.mix.sample_rate_hz = p.sample_rate_hz;
  out.mix.channels = seats;
  out.mix.samples.assign(frames * n, 0.0f);
  const double g = db_to_gain(p.crosstalk_db);
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<float>& own = out.dry[k].samples;
    const double gain = db_to_gain(out.mic_gain_db[k]);
    const std::vector<float> noise =
        make_noise(frames, voices.rate_hz(), p.sample_rate_hz, p.noise, db_to_gain(out.noise_dbfs[k]),
                   random::derive_seed(p.shape.seed, kNoisePart + static_cast<std::uint64_t>(k)));
    for (std::size_t f = 0; f < frames; ++f) {
      double leak = 0.0;
      for (std::size_t j = 0; j < n; ++j)
        if (j != k && f >= delay[k][j]) leak += g * out.dry[j].samples[f - delay[k][j]];
      out.mix.at(f, static_cast<int>(k)) = static_cast<float>(gain * (own[f] + leak) + noise[f]);
    }
  }

  out.labels.length_s = p.shape.length_s;
  for (int k = 0; k < seats; ++k) {
    if (p.on_progress) p.on_progress(0.65 + 0.35 * k / seats);
    out.labels.seat_names.push_back(fmt::format("seat{}", k));
    out.labels.per_seat.push_back(label_speech(out.dry[static_cast<std::size_t>(k)], p.labelling));
  }
  if (p.on_progress) p.on_progress(1.0);
  return out;
}

ConversationSummary summarise(const ConversationAudio& audio) {
  ConversationSummary s;
  s.length_s = audio.labels.length_s;
  for (const auto& intervals : audio.labels.per_seat)
    s.speech_share.push_back(s.length_s > 0.0 ? labelled_time_s(intervals) / s.length_s : 0.0);
  // Time any seat is labelled and time two or more are: a sweep over every interval's ends.
  std::vector<std::pair<double, int>> edges;
  for (const auto& intervals : audio.labels.per_seat)
    for (const Interval& i : intervals) {
      edges.emplace_back(i.start_s, +1);
      edges.emplace_back(i.end_s, -1);
    }
  std::sort(edges.begin(), edges.end());
  double either_s = 0.0, both_s = 0.0;
  int speaking = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    speaking += edges[e].second;
    if (e + 1 == edges.size()) break;
    const double span_s = edges[e + 1].first - edges[e].first;
    if (speaking >= 1) either_s += span_s;
    if (speaking >= 2) both_s += span_s;
  }
  s.overlap_share = either_s > 0.0 ? both_s / either_s : 0.0;
  const RenderedTurn* previous = nullptr;
  for (const RenderedTurn& t : audio.turns) {
    if (t.backchannel) {
      ++s.backchannels;
      continue;
    }
    ++s.turns;
    if (t.end_s - t.start_s >= 5.0) ++s.turns_over_5s;
    if (previous != nullptr && previous->seat != t.seat && t.start_s < previous->end_s) ++s.overlapping_turn_changes;
    previous = &t;
  }
  return s;
}

}  // namespace mesen::speech
