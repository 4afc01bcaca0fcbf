// Formants by LPC (autocorrelation method, Levinson–Durbin; Markel & Gray) and a vowel match
// in log-formant space. The LPC spectrum's peaks are good enough for five visemes and far
// cheaper than root finding.
#include "mesen/speech/lip_sync.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesen::speech {
namespace {

constexpr int kLpcOrder = 12;
constexpr int kAnalysisRateHz = 16000;
// Milder than the usual 0.97: a strong tilt pushes the envelope's low peaks (F1 of i, u) up.
constexpr double kPreEmphasis = 0.5;

struct VowelTemplate {
  double f1_hz, f2_hz;
};
// Peterson & Barney (1952), men's and women's means averaged: ɑ, i, u, ɛ, ɔ.
constexpr std::array<VowelTemplate, kVisemeCount> kTemplates = {{
    {790, 1160},  // aa
    {290, 2540},  // ih
    {335, 910},   // ou
    {570, 2085},  // ee
    {580, 880},   // oh
}};

// Levinson–Durbin: autocorrelation r[0..p] → a[1..p] with A(z) = 1 + Σ a_i z^-i.
bool levinson(const std::array<double, kLpcOrder + 1>& r, std::array<double, kLpcOrder + 1>& a) {
  a.fill(0.0);
  a[0] = 1.0;
  double error = r[0];
  if (error <= 0.0) return false;
  for (int i = 1; i <= kLpcOrder; ++i) {
    double acc = r[i];
    for (int j = 1; j < i; ++j) acc += a[j] * r[i - j];
    const double k = -acc / error;
    std::array<double, kLpcOrder + 1> previous = a;
    for (int j = 1; j < i; ++j) a[j] = previous[j] + k * previous[i - j];
    a[i] = k;
    error *= 1.0 - k * k;
    if (error <= 0.0) return false;
  }
  return true;
}

}  // namespace

Formants estimate_formants(std::span<const float> frame, int sample_rate_hz) {
  const std::size_t n = frame.size();
  if (n < 64) return {};
  // Pre-emphasis and a Hamming window.
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double emphasised = frame[i] - (i > 0 ? kPreEmphasis * frame[i - 1] : 0.0);
    x[i] = emphasised * (0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1)));
  }
  std::array<double, kLpcOrder + 1> r{};
  for (int lag = 0; lag <= kLpcOrder; ++lag)
    for (std::size_t i = lag; i < n; ++i) r[lag] += x[i] * x[i - lag];
  r[0] *= 1.0 + 1e-9;  // a little white noise keeps the recursion stable on pure tones
  std::array<double, kLpcOrder + 1> a{};
  if (!levinson(r, a)) return {};

  // |1 / A(e^jw)|² on a 10 Hz grid up to 3.6 kHz; formants are its first peaks.
  constexpr double kStepHz = 10.0;
  const int bins = static_cast<int>(3600.0 / kStepHz);
  std::vector<double> spectrum(bins);
  for (int b = 0; b < bins; ++b) {
    const double w = 2.0 * std::numbers::pi * (b * kStepHz) / sample_rate_hz;
    double re = 0.0, im = 0.0;
    for (int i = 0; i <= kLpcOrder; ++i) {
      re += a[i] * std::cos(w * i);
      im -= a[i] * std::sin(w * i);
    }
    spectrum[b] = 1.0 / (re * re + im * im + 1e-18);
  }
  std::vector<double> peaks_hz;
  for (int b = 1; b + 1 < bins; ++b)
    if (spectrum[b] > spectrum[b - 1] && spectrum[b] >= spectrum[b + 1] && b * kStepHz >= 200.0)
      peaks_hz.push_back(b * kStepHz);
  Formants f;
  for (double p : peaks_hz) {
    if (f.f1_hz == 0.0 && p <= 1100.0) {
      f.f1_hz = p;
    } else if (f.f1_hz > 0.0 && p >= f.f1_hz + 150.0) {
      f.f2_hz = p;
      break;
    }
  }
  f.found = f.f1_hz > 0.0 && f.f2_hz > 0.0;
  return f;
}

std::array<float, kVisemeCount> vowel_weights(const Formants& formants) {
  std::array<float, kVisemeCount> w{};
  if (!formants.found) return w;
  constexpr double kSigma = 0.22;  // in natural-log units of frequency (≈ ±25%)
  double total = 0.0;
  std::array<double, kVisemeCount> raw{};
  for (int v = 0; v < kVisemeCount; ++v) {
    const double d1 = std::log(formants.f1_hz / kTemplates[v].f1_hz) / kSigma;
    const double d2 = std::log(formants.f2_hz / kTemplates[v].f2_hz) / kSigma;
    raw[v] = std::exp(-0.5 * (d1 * d1 + d2 * d2));
    total += raw[v];
  }
  if (total <= 1e-12) return w;
  for (int v = 0; v < kVisemeCount; ++v) w[v] = static_cast<float>(raw[v] / total);
  return w;
}

VowelListener::VowelListener(int sample_rate_hz)
    : decimation_(std::max(1, sample_rate_hz / kAnalysisRateHz)),
      analysis_rate_hz_(sample_rate_hz / std::max(1, sample_rate_hz / kAnalysisRateHz)),
      history_(static_cast<std::size_t>(analysis_rate_hz_ * 3 / 100), 0.0f) {}

void VowelListener::push(std::span<const float> hop) {
  // Decimate by averaging (a boxcar low-pass: crude, but formants sit below 3.6 kHz). A hop of
  // any length is taken: one longer than the history keeps only its newest part.
  const std::size_t decimated = hop.size() / static_cast<std::size_t>(decimation_);
  const std::size_t fresh = std::min(decimated, history_.size());
  const std::size_t skipped = decimated - fresh;  // the oldest decimated samples that do not fit
  std::rotate(history_.begin(), history_.begin() + static_cast<long>(fresh), history_.end());
  for (std::size_t i = 0; i < fresh; ++i) {
    float sum = 0.0f;
    for (int d = 0; d < decimation_; ++d) sum += hop[(skipped + i) * static_cast<std::size_t>(decimation_) + static_cast<std::size_t>(d)];
    history_[history_.size() - fresh + i] = sum / static_cast<float>(decimation_);
  }
}

VowelShares VowelListener::vowel() const { return vowel_weights(estimate_formants(history_, analysis_rate_hz_)); }

LipSync::LipSync(int sample_rate_hz) : listener_(sample_rate_hz) {}

std::array<float, kVisemeCount> LipSync::push(std::span<const float> hop, bool speaking, double own_snr_db) {
  listener_.push(hop);
  // The vowel only while the seat speaks: the formants cost more than the rest of the frame.
  return push_vowel(speaking ? listener_.vowel() : VowelShares{}, speaking, own_snr_db);
}

std::array<float, kVisemeCount> LipSync::push_vowel(const VowelShares& vowel, bool speaking, double own_snr_db) {
  const double openness = speaking ? std::clamp((own_snr_db - 5.0) / 25.0, 0.0, 1.0) : 0.0;
  if (speaking && vowel[0] + vowel[1] + vowel[2] + vowel[3] + vowel[4] > 0.5f) last_vowel_ = vowel;
  // Fast attack (15 ms), slower release (50 ms): mouths open quickly and close softly.
  constexpr double kAttack = 0.487;   // 1 − e^(−10/15)
  constexpr double kRelease = 0.181;  // 1 − e^(−10/50)
  for (int v = 0; v < kVisemeCount; ++v) {
    const double target = openness * last_vowel_[v];
    const double rate = target > smoothed_[v] ? kAttack : kRelease;
    smoothed_[v] = static_cast<float>(smoothed_[v] + rate * (target - smoothed_[v]));
  }
  return smoothed_;
}

}  // namespace mesen::speech
