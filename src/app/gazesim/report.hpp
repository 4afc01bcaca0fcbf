// gaze-sim's output: the per-state table (terminal or JSON) and the comparison with the human
// figures of GAZE_MODEL.md §5.
#pragma once

#include <string>
#include <vector>

#include "gazesim/statistics.hpp"
#include "mesen/gaze/preset.hpp"

namespace mesen::app {

enum class RunMode { Timeline, Hold };

struct ReportRow {
  std::string preset;
  gaze::SpeechState state = gaze::SpeechState::Idle;
  double share_R = 0.0;
  double mean_look_target_ms = 0.0;
  StateStats stats;
  bool judged = false;    // enough time in the state to judge it (30 s)
  bool share_ok = false;  // judged, and within share_tolerance of R
  bool look_ok = false;   // hold mode: judged, and the mean look within look_tolerance of L
  double share_tolerance = 0.0;  // absolute: what the time in the state implies (4σ), in hold at least ±0.02
  double look_tolerance = 0.0;   // relative, hold mode: 4σ of the mean look = 2 / √looks, at least ±5%
};

// The row's verdict as the table and the JSON both give it: "share ok", "SHARE OFF, look ok", "too
// little time to judge", …
std::string check_text(const ReportRow& row, RunMode mode);

// Rows for every state that received time, in SpeechState order.
std::vector<ReportRow> make_rows(const gaze::GazePreset& preset, RunMode mode,
                                 const std::vector<std::pair<gaze::SpeechState, StateStats>>& per_state);

struct HumanFigure {
  std::string name;
  std::string source;
  std::string target_text;  // "≈ 75%", "> 70%", "≈ 26/min"
  double measured = 0.0;
  std::string measured_text;
  bool ok = false;
};

// The §5 comparison from a timeline run.
std::vector<HumanFigure> human_figures(const gaze::GazePreset& preset, const SimulationStats& stats);

std::string format_table(const std::vector<ReportRow>& rows, RunMode mode);
std::string format_human_figures(const std::string& preset, const std::vector<HumanFigure>& figures);
// {"rows": [...], "human_figures": [...]}: every row with its verdict, and for a timeline run the
// §5 comparison of each preset (figures: the presets' names and their figures, in run order).
std::string format_json(const std::vector<ReportRow>& rows,
                        const std::vector<std::pair<std::string, std::vector<HumanFigure>>>& figures = {});

}  // namespace mesen::app
