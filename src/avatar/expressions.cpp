// Expression names and small lookups shared by the loader and the pose code.
#include <algorithm>

#include "mesen/avatar/expressions.hpp"
#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

const std::vector<std::string_view>& preset_expression_names() {
  static const std::vector<std::string_view> names = {
      "happy", "angry", "sad", "relaxed", "surprised", "aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft",
      "blinkRight", "lookUp", "lookDown", "lookLeft", "lookRight", "neutral"};
  return names;
}

bool is_preset_expression(std::string_view name) {
  const auto& names = preset_expression_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}
bool is_blink_expression(std::string_view n) { return n == "blink" || n == "blinkLeft" || n == "blinkRight"; }
bool is_look_at_expression(std::string_view n) {
  return n == "lookUp" || n == "lookDown" || n == "lookLeft" || n == "lookRight";
}
bool is_mouth_expression(std::string_view n) { return n == "aa" || n == "ih" || n == "ou" || n == "ee" || n == "oh"; }

const char* format_name(AvatarFormat format) {
  switch (format) {
    case AvatarFormat::vrm0: return "VRM 0.x";
    case AvatarFormat::vrm1: return "VRM 1.0";
    case AvatarFormat::gltf: break;
  }
  return "glTF 2.0";
}

float RangeMap::map(float abs_angle_deg) const {
  if (!(input_max_deg > 0.0f)) return 0.0f;
  return std::min(abs_angle_deg, input_max_deg) / input_max_deg * output_scale;
}

int AvatarModel::find_expression(std::string_view name) const {
  for (std::size_t i = 0; i < expressions.size(); ++i)
    if (expressions[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace mesen::avatar
