#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

namespace mesen::app::cli {
namespace {

constexpr double redraw_every_s = 0.25;   // a terminal's line
constexpr double plain_after_s = 2.0;     // plain lines only for work that takes a while

std::string clock_text(double s) {
  const auto total = static_cast<long>(std::lround(std::max(0.0, s)));
  return total >= 3600 ? fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60)
                       : fmt::format("{}:{:02}", total / 60, total % 60);
}

}  // namespace

Progress::Progress(std::string what, std::FILE* out, bool terminal, std::function<double()> now_s)
    : what_(std::move(what)), out_(out), terminal_(terminal), now_s_(std::move(now_s)) {
  if (now_s_) start_s_ = now_s_();
}

Progress Progress::on_stderr(std::string what, bool quiet) {
  const auto steady_s = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  return Progress(std::move(what), quiet ? nullptr : stderr, isatty(STDERR_FILENO) == 1, steady_s);
}

void Progress::update(double fraction) {
  if (out_ == nullptr) return;
  fraction_ = std::max(fraction_, std::clamp(fraction, 0.0, 1.0));
  const double now = now_s_();
  const double elapsed = now - start_s_;
  if (terminal_) {
    if (last_draw_s_ >= 0.0 && now - last_draw_s_ < redraw_every_s) return;
    last_draw_s_ = now;
    draw(fraction_, elapsed, false);
    return;
  }
  const int tenths = static_cast<int>(std::floor(fraction_ * 10.0 + 1e-9));
  if (elapsed < plain_after_s || tenths <= tenths_said_ || tenths >= 10) return;
  tenths_said_ = tenths;
  draw(fraction_, elapsed, false);
}

void Progress::finish() {
  if (out_ == nullptr) return;
  const double elapsed = now_s_() - start_s_;
  if (terminal_ || said_anything_) draw(1.0, elapsed, true);
}

void Progress::clear() {
  if (out_ == nullptr || !terminal_ || !said_anything_) return;
  fmt::print(out_, "\r\x1b[K");
  std::fflush(out_);
  last_draw_s_ = -1.0;  // drawn again at the next update
}

void Progress::draw(double fraction, double elapsed_s, bool last) {
  std::string line = fmt::format("{}: {:.0f}% · {} elapsed", what_, 100.0 * fraction, clock_text(elapsed_s));
  if (!last && fraction > 0.01) line += fmt::format(" · {} left", clock_text(elapsed_s * (1.0 - fraction) / fraction));
  if (terminal_)
    fmt::print(out_, "\r{}\x1b[K{}", line, last ? "\n" : "");
  else
    fmt::print(out_, "{}\n", line);
  std::fflush(out_);
  said_anything_ = true;
}

}  // namespace mesen::app::cli
