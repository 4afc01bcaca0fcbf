#include "cli/validators.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace mesen::app::cli {
namespace {

// "1e6" for 1000000, "0.05" for 0.05: the shortest text that reads back as the value.
std::string shortest(double v) { return fmt::format("{}", v); }

}  // namespace

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double value = 0.0;
        const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);  // from_chars takes no '+'
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(begin, end, value);
        // from_chars reads "nan" and "inf" as such; 1e400 and 1e-400 are out of range.
        if (ec == std::errc::result_out_of_range) return fmt::format("'{}' is beyond what a number can hold", text);
        if (ec != std::errc{} || ptr != end) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(value)) return fmt::format("'{}' is not a finite number", text);
        if (value < lo || value > hi) return fmt::format("{} is not in {} … {}", text, shortest(lo), shortest(hi));
        return {};
      },
      fmt::format("NUMBER in {} … {}", shortest(lo), shortest(hi)));
}

CLI::Validator integer_in(int64_t lo, int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        int64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec == std::errc::result_out_of_range) return fmt::format("{} is not in {} … {}", text, lo, hi);
        if (ec != std::errc{} || ptr != end) return fmt::format("'{}' is not a whole number", text);
        if (value < lo || value > hi) return fmt::format("{} is not in {} … {}", text, lo, hi);
        return {};
      },
      fmt::format("INTEGER in {} … {}", lo, hi));
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);  // no sign accepted
        if (ec != std::errc{} || ptr != end || text.empty())
          return fmt::format("'{}' is not a seed (a whole number 0 … 18446744073709551615)", text);
        return {};
      },
      "SEED 0 … 2^64-1");
}

}  // namespace mesen::app::cli
