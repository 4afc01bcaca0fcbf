#include "mesen/net/impairment.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace mesen::net {
namespace {

bool parse_number(std::string_view text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

std::optional<ImpairmentSpec> parse_impairment(std::string_view text, std::string& error) {
  ImpairmentSpec spec;
  std::vector<std::string> seen;
  while (!text.empty()) {
    const size_t comma = text.find(',');
    const std::string_view part = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    const size_t eq = part.find('=');
    const std::string key(part.substr(0, eq));
    if (eq == std::string_view::npos) {
      error = fmt::format("'{}': expected key=value (loss, duplicate, delay_ms, jitter_ms, seed)", part);
      return std::nullopt;
    }
    for (const std::string& k : seen)
      if (k == key) {
        error = fmt::format("'{}' is given twice", key);
        return std::nullopt;
      }
    seen.push_back(key);
    double value = 0.0;
    if (!parse_number(part.substr(eq + 1), value)) {
      error = fmt::format("{}: '{}' is not a number", key, part.substr(eq + 1));
      return std::nullopt;
    }
    const auto in = [&](double low, double high) {
      if (value >= low && value <= high) return true;
      error = fmt::format("{}: {} is outside {}…{}", key, value, low, high);
      return false;
    };
    if (key == "loss") {
      if (!in(0.0, 1.0)) return std::nullopt;
      spec.loss = value;
    } else if (key == "duplicate") {
      if (!in(0.0, 1.0)) return std::nullopt;
      spec.duplicate = value;
    } else if (key == "delay_ms") {
      if (!in(0.0, 10'000.0)) return std::nullopt;
      spec.delay_ms = value;
    } else if (key == "jitter_ms") {
      if (!in(0.0, 10'000.0)) return std::nullopt;
      spec.jitter_ms = value;
    } else if (key == "seed") {
      if (!in(0.0, 9e15) || value != std::floor(value)) {
        if (error.empty()) error = fmt::format("seed: {} is not a whole number", value);
        return std::nullopt;
      }
      spec.seed = std::uint64_t(value);
    } else {
      error = fmt::format("'{}' is not a key (loss, duplicate, delay_ms, jitter_ms, seed)", key);
      return std::nullopt;
    }
  }
  return spec;
}

std::string describe(const ImpairmentSpec& spec) {
  return fmt::format("{:g}% loss, {:g}% duplicated, {:g} ms delay + 0–{:g} ms jitter (seed {})", 100.0 * spec.loss,
                     100.0 * spec.duplicate, spec.delay_ms, spec.jitter_ms, spec.seed);
}

Impairment::Impairment(ImpairmentSpec spec) : spec_(spec), rng_(spec.seed) {}

void Impairment::hold(uint32_t peer, std::span<const uint8_t> packet, int64_t now_us) {
  const double delay_us = 1e3 * (spec_.delay_ms + rng_.uniform(0.0, 1.0) * spec_.jitter_ms);
  held_.push({now_us + int64_t(std::llround(delay_us)), arrivals_++, peer, std::vector<uint8_t>(packet.begin(), packet.end())});
}

void Impairment::arrive(uint32_t peer, std::span<const uint8_t> packet, int64_t now_us) {
  // Each chance drawn for every packet, so one spec's stream does not shift with another's.
  const bool drop = rng_.chance(spec_.loss);
  const bool twice = rng_.chance(spec_.duplicate);
  if (drop) {
    ++dropped_;
    return;
  }
  hold(peer, packet, now_us);
  if (twice) {
    ++duplicated_;
    hold(peer, packet, now_us);
  }
}

bool Impairment::take_due(int64_t now_us, uint32_t& peer, std::vector<uint8_t>& packet) {
  if (held_.empty() || held_.top().due_us > now_us) return false;
  peer = held_.top().peer;
  packet = held_.top().packet;
  held_.pop();
  ++delivered_;
  return true;
}

std::optional<int64_t> Impairment::next_due_us() const {
  if (held_.empty()) return std::nullopt;
  return held_.top().due_us;
}

}  // namespace mesen::net
