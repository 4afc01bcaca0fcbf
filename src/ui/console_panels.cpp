#include "console_panels.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace mesen::ui {
namespace {

ConsoleAction action_of(ConsoleAction::Kind kind, int preview = -1) {
  ConsoleAction action;
  action.kind = kind;
  action.preview = preview;
  return action;
}

}  // namespace

void draw_panels(const Layout& layout, std::span<const ConsolePreview> previews, int selected, const ConsoleStatus& status,
                 std::span<const int> keys, std::vector<ConsoleAction>& actions) {
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  ImDrawList* over = ImGui::GetForegroundDrawList();
  const ImU32 red = IM_COL32(230, 40, 40, 255), green = IM_COL32(40, 200, 60, 255), white = IM_COL32(255, 255, 255, 255);
  // The program, framed red as a switcher's tally.
  over->AddRect(ImVec2(kGap - 2, kGap - 2), ImVec2(kGap + layout.program_w() + 2, kGap + layout.program_h() + 2), red, 0.0f, 0, 3.0f);
  const auto label = [&](ImVec2 at, const std::string& text) {  // light text on a dark band, over any picture
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    over->AddRectFilled(ImVec2(at.x - 3, at.y - 1), ImVec2(at.x + size.x + 3, at.y + size.y + 1), IM_COL32(0, 0, 0, 170));
    over->AddText(at, white, text.c_str());
  };
  label(ImVec2(kGap + 6, kGap + 4), "PROGRAM  " + status.program);
  const int count = int(previews.size());
  const float pw = layout.preview_w(count), ph = layout.preview_h(count), py = layout.previews_y();
  for (int i = 0; i < count; ++i) {
    const float px = kGap + float(i) * (pw + kGap);
    const bool on_program = previews[size_t(i)].name == status.program;
    over->AddRect(ImVec2(px - 2, py - 2), ImVec2(px + pw + 2, py + ph + 2), on_program ? red : i == selected ? green : IM_COL32(90, 90, 90, 255),
                  0.0f, 0, i == selected || on_program ? 3.0f : 1.0f);
    label(ImVec2(px + 4, py + 2), std::to_string(i + 1) + " " + previews[size_t(i)].name);
  }
  // Clicks on previews select them.
  ImGui::SetNextWindowPos(ImVec2(0, py));
  ImGui::SetNextWindowSize(ImVec2(layout.w, ph));
  ImGui::SetNextWindowBgAlpha(0.0f);
  ImGui::Begin("previews", nullptr, fixed | ImGuiWindowFlags_NoBackground);
  for (int i = 0; i < count; ++i) {
    ImGui::SetCursorScreenPos(ImVec2(kGap + float(i) * (pw + kGap), py));
    ImGui::PushID(i);
    if (ImGui::InvisibleButton("preview", ImVec2(pw, ph))) actions.push_back(action_of(ConsoleAction::Kind::select, i));
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) actions.push_back(action_of(ConsoleAction::Kind::take, i));
    ImGui::PopID();
  }
  ImGui::End();

  // Beside the program: the director, the recording, the keys.
  ImGui::SetNextWindowPos(ImVec2(layout.side_x(), kGap));
  ImGui::SetNextWindowSize(ImVec2(layout.w - layout.side_x() - kGap, layout.program_h()));
  ImGui::Begin("show", nullptr, fixed);
  ImGui::Text("show time %02d:%05.2f", int(status.time_s) / 60, std::fmod(status.time_s, 60.0));
  ImGui::Separator();
  ImGui::Text("program: %s", status.program.c_str());
  ImGui::Text("director: %s", status.director_on ? "on" : "paused (the operator's cut)");
  ImGui::Text("it would take: %s", status.director_next.empty() ? "(stays)" : status.director_next.c_str());
  ImGui::Text("preview: %s", selected >= 0 && selected < count ? previews[size_t(selected)].name.c_str() : "-");
  ImGui::Separator();
  ImGui::Text("recording: %s", status.recording.empty() ? "off" : status.recording.c_str());
  ImGui::Separator();
  ImGui::TextUnformatted("keys: 1-9, 0 (or a click) preview a camera");
  ImGui::TextUnformatted("      Space cut the preview to program");
  ImGui::TextUnformatted("      Enter dissolve to the preview");
  ImGui::TextUnformatted("      A the director on or off");
  ImGui::TextUnformatted("      R stop the recording, or start a new one");
  ImGui::TextUnformatted("      a double click cuts that camera at once");
  ImGui::TextUnformatted("free camera: arrows, Page Up/Down, right-drag,");
  ImGui::TextUnformatted("      or a gamepad's sticks");
  ImGui::End();

  // The seats, side by side under the previews.
  const float seats_y = py + ph + kGap;
  const int seats = int(status.seats.size());
  const float sw = (layout.w - kGap * float(seats + 1)) / float(std::max(seats, 1));
  for (int k = 0; k < seats; ++k) {
    const ConsoleSeat& seat = status.seats[size_t(k)];
    ImGui::SetNextWindowPos(ImVec2(kGap + float(k) * (sw + kGap), seats_y));
    ImGui::SetNextWindowSize(ImVec2(sw, layout.h - seats_y - kGap));
    ImGui::Begin(("seat " + std::to_string(k)).c_str(), nullptr, fixed);
    ImGui::Text("seat %s", seat.name.c_str());
    // The level from -80 to 0 dBFS, the noise floor marked.
    const float fill = std::clamp((seat.level_dbfs + 80.0f) / 80.0f, 0.0f, 1.0f);
    ImGui::ProgressBar(fill, ImVec2(-1, 0), (std::to_string(int(std::lround(seat.level_dbfs))) + " dBFS").c_str());
    const ImVec2 bar_min = ImGui::GetItemRectMin(), bar_max = ImGui::GetItemRectMax();
    const float floor_x = bar_min.x + (bar_max.x - bar_min.x) * std::clamp((seat.noise_floor_dbfs + 80.0f) / 80.0f, 0.0f, 1.0f);
    ImGui::GetWindowDrawList()->AddLine(ImVec2(floor_x, bar_min.y), ImVec2(floor_x, bar_max.y), IM_COL32(255, 200, 0, 255), 2.0f);
    ImGui::TextColored(seat.speaking ? ImVec4(0.1f, 0.8f, 0.1f, 1) : ImVec4(0.4f, 0.4f, 0.4f, 1), seat.speaking ? "SPEAKING" : "silent");
    ImGui::Text("state: %s, looks at: %s", seat.state.c_str(), seat.target.c_str());
    ImGui::Text("%s", seat.connection.c_str());
    // The personality, live: from the seat's next gaze shift on.
    float alpha = seat.alpha, beta = seat.beta, sigma = seat.sigma;
    bool edited = ImGui::SliderFloat("alpha (eye share)", &alpha, 0.0f, 1.5f, "%.2f");
    edited = ImGui::SliderFloat("beta (head gain)", &beta, 0.0f, 1.5f, "%.2f") || edited;
    edited = ImGui::SliderFloat("sigma (spread)", &sigma, 0.0f, 0.5f, "%.2f") || edited;
    if (edited) {
      ConsoleAction action = action_of(ConsoleAction::Kind::personality);
      action.seat = k;
      action.alpha = alpha;
      action.beta = beta;
      action.sigma = sigma;
      actions.push_back(action);
    }
    // The gaze preset, live: the paper's table, or the natural one (GAZE_MODEL.md).
    // Both on one line, half the panel each.
    const float half_w = 0.5f * ImGui::GetContentRegionAvail().x - 70.0f;
    int preset = seat.preset == "paper" ? 0 : 1;
    ImGui::SetNextItemWidth(half_w);
    if (ImGui::Combo("preset", &preset, "paper\0natural\0")) {
      ConsoleAction action = action_of(ConsoleAction::Kind::preset);
      action.seat = k;
      action.preset = preset == 0 ? "paper" : "natural";
      actions.push_back(action);
    }
    // The head mode, live, for everyone who draws the seat: the model's head, the headset's, or both.
    int head_mode = seat.head_mode;
    float blend = seat.blend;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(half_w);
    bool head_edited = ImGui::Combo("head", &head_mode, "model\0hmd\0blend\0");
    if (head_mode == 2) head_edited = ImGui::SliderFloat("blend (model's share)", &blend, 0.0f, 1.0f, "%.2f") || head_edited;
    if (head_edited) {
      ConsoleAction action = action_of(ConsoleAction::Kind::head_mode);
      action.seat = k;
      action.head_mode = head_mode;
      action.blend = blend;
      actions.push_back(action);
    }
    ImGui::End();
  }

  // The keys in the order pressed: "4, Space" previews the fourth camera, then cuts to it.
  for (const int key : keys) {
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && key - GLFW_KEY_1 < count) {
      selected = key - GLFW_KEY_1;
      actions.push_back(action_of(ConsoleAction::Kind::select, selected));
    } else if (key == GLFW_KEY_0 && count >= 10) {  // the tenth (three seats have ten cameras)
      selected = 9;
      actions.push_back(action_of(ConsoleAction::Kind::select, selected));
    } else if (key == GLFW_KEY_SPACE && selected >= 0) {
      actions.push_back(action_of(ConsoleAction::Kind::take, selected));
    } else if ((key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) && selected >= 0) {
      actions.push_back(action_of(ConsoleAction::Kind::dissolve, selected));
    } else if (key == GLFW_KEY_A) {
      actions.push_back(action_of(ConsoleAction::Kind::director_on));
    } else if (key == GLFW_KEY_R) {
      actions.push_back(action_of(ConsoleAction::Kind::record));
    }
  }
}

ConsoleFly read_fly() {
  ConsoleFly f;
  const auto held = [](int key) { return ImGui::IsKeyDown(key) ? 1.0f : 0.0f; };
  f.forward = held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN);
  f.yaw = held(GLFW_KEY_LEFT) - held(GLFW_KEY_RIGHT);
  f.up = held(GLFW_KEY_PAGE_UP) - held(GLFW_KEY_PAGE_DOWN);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f)) {
    const ImVec2 moved = ImGui::GetIO().MouseDelta;  // pixels this frame: 40 px turn at full rate
    f.yaw -= std::clamp(moved.x / 40.0f, -1.0f, 1.0f);
    f.pitch -= std::clamp(moved.y / 40.0f, -1.0f, 1.0f);
  }
  GLFWgamepadstate pad;
  if (glfwJoystickIsGamepad(GLFW_JOYSTICK_1) && glfwGetGamepadState(GLFW_JOYSTICK_1, &pad)) {
    const auto stick = [&](int axis) {  // a dead zone, so a resting stick does not drift the camera
      const float v = pad.axes[axis];
      return std::abs(v) < 0.15f ? 0.0f : v;
    };
    f.forward -= stick(GLFW_GAMEPAD_AXIS_LEFT_Y);
    f.right += stick(GLFW_GAMEPAD_AXIS_LEFT_X);
    f.yaw -= stick(GLFW_GAMEPAD_AXIS_RIGHT_X);
    f.pitch -= stick(GLFW_GAMEPAD_AXIS_RIGHT_Y);
  }
  const auto unit = [](float& v) { v = std::clamp(v, -1.0f, 1.0f); };
  unit(f.forward);
  unit(f.right);
  unit(f.up);
  unit(f.yaw);
  unit(f.pitch);
  return f;
}

}  // namespace mesen::ui
