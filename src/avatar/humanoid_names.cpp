// A plain glTF file's humanoid, from its bone names: Mixamo ("mixamorig:LeftForeArm"), VRoid
// ("J_Bip_L_LowerArm", "J_Adj_L_FaceEye"), Blender rigify deform bones ("DEF-forearm.L",
// "DEF-spine.003") and plain names ("LeftLowerArm", "lowerarm_l", "Head"); or from a mapping file.
#include <cctype>
#include <map>

#include "mesen/avatar/pose.hpp"
#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

enum class Side { none, left, right };

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) { return s.size() >= p.size() && s.substr(s.size() - p.size()) == p; }

// Side-less bones by their name's core (lower case, no separators).
const std::map<std::string, std::string, std::less<>>& central_cores() {
  static const std::map<std::string, std::string, std::less<>> m = {
      {"hips", "hips"},        {"hip", "hips"},          {"pelvis", "hips"},         {"spine", "spine"},
      {"spine1", "chest"},     {"spine01", "chest"},     {"chest", "chest"},         {"spine2", "upperChest"},
      {"spine02", "upperChest"}, {"upperchest", "upperChest"}, {"neck", "neck"},     {"head", "head"},
      {"jaw", "jaw"}};
  return m;
}
// Sided bones: the VRM name without "left"/"right".
const std::map<std::string, std::string, std::less<>>& sided_cores() {
  static const std::map<std::string, std::string, std::less<>> m = {
      {"shoulder", "Shoulder"}, {"clavicle", "Shoulder"}, {"arm", "UpperArm"},    {"upperarm", "UpperArm"},
      {"uparm", "UpperArm"},    {"forearm", "LowerArm"},  {"lowerarm", "LowerArm"}, {"hand", "Hand"},
      {"upleg", "UpperLeg"},    {"upperleg", "UpperLeg"}, {"thigh", "UpperLeg"},  {"leg", "LowerLeg"},
      {"lowerleg", "LowerLeg"}, {"shin", "LowerLeg"},     {"calf", "LowerLeg"},   {"foot", "Foot"},
      {"toebase", "Toes"},      {"toes", "Toes"},         {"toe", "Toes"},        {"eye", "Eye"},
      {"faceeye", "Eye"}};
  return m;
}

// "handthumb1", "thumb01", "findex2", "little3" → "ThumbMetacarpal", "IndexIntermediate", …
std::optional<std::string> finger(std::string_view core) {
  if (starts_with(core, "hand")) core.remove_prefix(4);
  static const std::pair<const char*, const char*> kFingers[] = {
      {"thumb", "Thumb"}, {"index", "Index"}, {"middle", "Middle"}, {"ring", "Ring"}, {"pinky", "Little"}, {"little", "Little"}};
  for (const auto& [key, name] : kFingers) {
    std::string_view rest = core;
    if (starts_with(rest, "f") && starts_with(rest.substr(1), key)) rest.remove_prefix(1);  // rigify f_index
    if (!starts_with(rest, key)) continue;
    rest.remove_prefix(std::string_view(key).size());
    if (starts_with(rest, "0")) rest.remove_prefix(1);
    if (rest.size() != 1 || rest[0] < '1' || rest[0] > '3') return std::nullopt;
    const int k = rest[0] - '1';
    static const char* kThumb[] = {"Metacarpal", "Proximal", "Distal"};
    static const char* kOther[] = {"Proximal", "Intermediate", "Distal"};
    return std::string(name) + (std::string_view(key) == "thumb" ? kThumb[k] : kOther[k]);
  }
  return std::nullopt;
}

}  // namespace

}  // namespace mesen::avatar::detail

namespace mesen::avatar {

std::optional<HumanoidBone> bone_from_rig_name(std::string_view node_name) {
  std::string s;
  for (const char c : node_name) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string_view v = s;
  if (const auto colon = v.rfind(':'); colon != std::string_view::npos) v.remove_prefix(colon + 1);  // mixamorig:
  if (detail::starts_with(v, "mixamorig")) {  // mixamorig_Hips, mixamorig1_Hips (':' replaced by exporters)
    v.remove_prefix(9);
    while (!v.empty() && (std::isdigit(static_cast<unsigned char>(v[0])) || v[0] == '_')) v.remove_prefix(1);
  }
  bool rigify = false;
  if (detail::starts_with(v, "def-") || detail::starts_with(v, "def_")) {
    v.remove_prefix(4);
    rigify = true;
  } else if (detail::starts_with(v, "org-") && v.find("eye") != std::string_view::npos) {
    v.remove_prefix(4);  // rigify's eyes are ORG- bones
    rigify = true;
  }
  if (detail::starts_with(v, "j_bip_") || detail::starts_with(v, "j_adj_")) v.remove_prefix(6);  // VRoid

  detail::Side side = detail::Side::none;
  if (detail::starts_with(v, "left")) side = detail::Side::left, v.remove_prefix(4);
  else if (detail::starts_with(v, "right")) side = detail::Side::right, v.remove_prefix(5);
  else if (detail::starts_with(v, "l_")) side = detail::Side::left, v.remove_prefix(2);
  else if (detail::starts_with(v, "r_")) side = detail::Side::right, v.remove_prefix(2);
  else if (detail::starts_with(v, "c_")) v.remove_prefix(2);
  for (const char* suffix : {".l", "_l", " l", "-l"})
    if (side == detail::Side::none && v.size() > 2 && detail::ends_with(v, suffix)) side = detail::Side::left, v.remove_suffix(2);
  for (const char* suffix : {".r", "_r", " r", "-r"})
    if (side == detail::Side::none && v.size() > 2 && detail::ends_with(v, suffix)) side = detail::Side::right, v.remove_suffix(2);

  std::string core;
  for (const char c : v)
    if (c != '_' && c != '.' && c != ' ' && c != '-') core += c;

  std::string vrm_name;
  if (side == detail::Side::none) {
    if (rigify && detail::starts_with(core, "spine")) {  // rigify: spine = hips, .001 spine, … .006 head
      static const std::map<std::string, std::string, std::less<>> kRigify = {
          {"spine", "hips"}, {"spine001", "spine"}, {"spine002", "chest"}, {"spine003", "upperChest"},
          {"spine004", "neck"}, {"spine006", "head"}};
      const auto it = kRigify.find(core);
      if (it == kRigify.end()) return std::nullopt;
      vrm_name = it->second;
    } else {
      const auto it = detail::central_cores().find(core);
      if (it == detail::central_cores().end()) return std::nullopt;
      vrm_name = it->second;
    }
  } else {
    std::string part;
    if (const auto it = detail::sided_cores().find(core); it != detail::sided_cores().end()) part = it->second;
    else if (const auto f = detail::finger(core)) part = *f;
    else return std::nullopt;
    vrm_name = (side == detail::Side::left ? "left" : "right") + part;
  }
  return bone_from_name(vrm_name);
}

namespace detail {

void map_humanoid_by_names(LoadContext& ctx, AvatarModel& out) {
  Humanoid& h = out.humanoid;
  if (ctx.options.humanoid_mapping) {
    const HumanoidMapping& map = *ctx.options.humanoid_mapping;
    h.source = HumanoidSource::mapping_file;
    for (const auto& [bone, name] : map.node_name_of_bone) {
      int found = -1;
      for (const int n : out.node_order)
        if (out.nodes[static_cast<std::size_t>(n)].name == name) {
          found = n;
          break;
        }
      if (found < 0)
        ctx.fail("bone map '" + map.source + "' maps " + bone_name(bone) + " to node '" + name + "', which it does not have");
      h.node_of_bone[static_cast<std::size_t>(bone)] = found;
    }
  } else {
    // Nearest the root first, so a rig's deform bone wins over a helper of the same meaning deeper down.
    for (const int n : out.node_order) {
      const auto bone = bone_from_rig_name(out.nodes[static_cast<std::size_t>(n)].name);
      if (bone && h.node_of_bone[static_cast<std::size_t>(*bone)] < 0) h.node_of_bone[static_cast<std::size_t>(*bone)] = n;
    }
    if (h.bone_count() == 0) return;
    h.source = HumanoidSource::bone_names;
  }
  if (const auto missing = h.missing_required(); !missing.empty()) {
    std::string list;
    for (const HumanoidBone b : missing) list += std::string(list.empty() ? "" : ", ") + bone_name(b);
    ctx.warn("humanoid from " + std::string(source_name(h.source)) + " lacks required bones: " + list);
  }
  // Eyes found: bone-type lookAt that turns them by the look angle itself (no range maps to
  // go by), origin between the eyes. No eyes: no lookAt, the gaze turns the head only.
  if (h.has_eyes() && h.has(HumanoidBone::head)) {
    const std::vector<glm::mat4> rest = rest_model_from_node(out);
    const glm::vec3 mid = 0.5f * (glm::vec3(rest[static_cast<std::size_t>(h.node(HumanoidBone::leftEye))][3]) +
                                  glm::vec3(rest[static_cast<std::size_t>(h.node(HumanoidBone::rightEye))][3]));
    LookAt look;
    look.type = LookAtType::bone;
    look.offset_from_head_bone_m =
        glm::vec3(glm::inverse(rest[static_cast<std::size_t>(h.node(HumanoidBone::head))]) * glm::vec4(mid, 1.0f));
    look.horizontal_inner = look.horizontal_outer = look.vertical_down = look.vertical_up = RangeMap{90.0f, 90.0f};
    out.look_at = look;
  }
}

}  // namespace detail
}  // namespace mesen::avatar
