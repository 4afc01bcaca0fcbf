// The console's layout and its ImGui panels (console.cpp draws the pictures under them).
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "mesen/ui/console.hpp"

namespace mesen::ui {

constexpr float kGap = 8.0f;

// The layout of a console of w × h: the program top left at 16:9, a panel beside it, a row of
// previews under them, the seats' panels at the bottom.
struct Layout {
  float w, h;
  float program_w() const { return std::floor((w - 3 * kGap) * 0.66f); }
  float program_h() const { return std::floor(program_w() * 9.0f / 16.0f); }
  float side_x() const { return 2 * kGap + program_w(); }
  float previews_y() const { return 2 * kGap + program_h(); }
  float preview_w(int count) const { return std::floor((w - kGap * float(count + 1)) / float(std::max(count, 1))); }
  float preview_h(int count) const { return std::floor(preview_w(count) * 9.0f / 16.0f); }
};

// The panels over the pictures: labels, tallies, the show's and the seats' state; the operator's
// keys (in the order pressed) and clicks as actions. Between ImGui::NewFrame and ImGui::Render.
void draw_panels(const Layout& layout, std::span<const ConsolePreview> previews, int selected, const ConsoleStatus& status,
                 std::span<const int> keys, std::vector<ConsoleAction>& actions);
// The free camera's flying from what is held now: keys, the mouse's right button, a gamepad.
ConsoleFly read_fly();

}  // namespace mesen::ui
