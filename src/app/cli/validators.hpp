// Validators for numeric options, shared by every command: a value must be a number (all of it:
// "20deg" is not), finite (no nan or inf), and in range, and each refusal names the value and
// what was wrong ("--yaw: '20deg' is not a number"; CLI11 puts the option's name first).
// CLI11's own Range lets nan through and calls a non-number "not in range".
#pragma once

#include <cstdint>

#include <CLI/CLI.hpp>

namespace mesen::app::cli {

// A finite real number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);
// A whole number in [lo, hi] (no fraction, no exponent).
CLI::Validator integer_in(int64_t lo, int64_t hi);
// A seed: a whole number 0 … 2⁶⁴ − 1 ("-1" is refused, not wrapped round).
CLI::Validator seed_value();

}  // namespace mesen::app::cli
