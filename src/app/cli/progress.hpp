// One progress line for work that takes more than a couple of seconds: on a terminal, one line
// redrawn in place ("gaze-sim: 42% · 0:12 elapsed · 0:16 left"); elsewhere (a log, a pipe) plain
// lines at each tenth, and only once the work has run two seconds, so that short runs print
// nothing. --quiet silences it. It goes to stderr: stdout stays the work's own output.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace mesen::app::cli {

class Progress {
 public:
  // now_s: the wall clock (the app's edge may read it; tests pass their own).
  Progress(std::string what, std::FILE* out, bool terminal, std::function<double()> now_s);
  // stderr, drawn in place if it is a terminal, the steady clock; quiet: nothing is drawn.
  static Progress on_stderr(std::string what, bool quiet);

  // fraction of the work done, 0…1 (out-of-range values are clamped; a step back is ignored).
  void update(double fraction);
  // The work is done: a terminal's line ends with 100%; plain output says so if it said anything.
  void finish();
  // Before the work prints a line of its own to the same terminal: the progress line is erased
  // (the next update draws it again).
  void clear();

 private:
  void draw(double fraction, double elapsed_s, bool last);

  std::string what_;
  std::FILE* out_ = nullptr;  // null: quiet
  bool terminal_ = false;
  std::function<double()> now_s_;
  double start_s_ = 0.0;
  double fraction_ = 0.0;
  double last_draw_s_ = -1.0;
  int tenths_said_ = 0;
  bool said_anything_ = false;
};

}  // namespace mesen::app::cli
