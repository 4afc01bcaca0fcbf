// `mesen gaze-split`: the paper's head-eye split for one target direction, nothing else.
#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/gaze/head_eye_split.hpp"

namespace mesen::app {

void add_gaze_split_command(CLI::App& app) {
  struct Args {
    double alpha = 1.0, beta = 1.0, yaw_deg = 0.0, pitch_deg = 0.0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "gaze-split", "Print the paper's head-eye split (GAZE_MODEL.md §1, σ = 0) for one target direction");
  cmd->add_option("--alpha", args->alpha, "eye share α")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cmd->add_option("--beta", args->beta, "head gain β")->check(cli::finite_in(0.0, 1.0))->capture_default_str();
  cmd->add_option("--yaw", args->yaw_deg, "V_x: target yaw in the torso frame [deg]")
      ->check(cli::finite_in(-180.0, 180.0))->required();
  cmd->add_option("--pitch", args->pitch_deg, "V_y: target pitch in the torso frame [deg]")
      ->check(cli::finite_in(-90.0, 90.0))->capture_default_str();
  cli::examples(cmd, {"mesen gaze-split --yaw 20", "mesen gaze-split --yaw -90 --pitch 15 --alpha 0.5"});
  cmd->callback([args] {
    const gaze::HeadEyeSplit s = gaze::split_gaze(args->yaw_deg, args->pitch_deg, args->alpha, args->beta);
    // + 0.0 turns −0 (0 · a negative angle) into 0 for printing.
    fmt::print("Ex={:.6g} Hx={:.6g} Ey={:.6g} Hy={:.6g}\n", s.eye_yaw_deg + 0.0, s.head_yaw_deg + 0.0,
               s.eye_pitch_deg + 0.0, s.head_pitch_deg + 0.0);
  });
}

}  // namespace mesen::app
