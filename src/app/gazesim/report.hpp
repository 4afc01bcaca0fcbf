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
  bool share_ok = false;  // within tolerance of R
  bool look_ok = false;   // hold mode: mean look within ±5% of L (timeline: always false, not judged)
  double share_tolerance = 0.0;
};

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
std::string format_json(const std::vector<ReportRow>& rows);

}  // namespace mesen::app
