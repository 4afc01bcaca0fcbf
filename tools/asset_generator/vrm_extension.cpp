// VRMC_vrm for the default avatars. The expressions bind the face meshes' morph targets
// (face.hpp); lookAt is bone-driven, with range maps that pass the gaze model's eye angles
// through unchanged up to each direction's limit.
#include "vrm_extension.hpp"

#include "face.hpp"
#include "gltf_writer.hpp"

namespace mesen::assets {
namespace {

using Value = tinygltf::Value;
using Object = tinygltf::Value::Object;
using Array = tinygltf::Value::Array;

Value str(const char* s) { return Value(std::string(s)); }
Value num(double v) { return Value(json_number(v)); }

Value bind(int node, int index, double weight) {
  Object b;
  b["node"] = Value(node);
  b["index"] = Value(index);
  b["weight"] = num(weight);
  return Value(b);
}

Value expression(Array binds, bool binary, const char* blink, const char* look_at, const char* mouth) {
  Object e;
  // tinygltf writes an empty array as null, which readers reject; an empty list is left out.
  if (!binds.empty()) e["morphTargetBinds"] = Value(std::move(binds));
  e["isBinary"] = Value(binary);
  e["overrideBlink"] = str(blink);
  e["overrideLookAt"] = str(look_at);
  e["overrideMouth"] = str(mouth);
  return Value(e);
}

Value range_map(double input_max_deg, double output_scale_deg) {
  Object m;
  m["inputMaxValue"] = num(input_max_deg);
  m["outputScale"] = num(output_scale_deg);
  return Value(m);
}

}  // namespace

Value vrm_extension(const BuiltAvatar& avatar, const AvatarNodes& nodes) {
  Object vrm;
  vrm["specVersion"] = str("1.0");

  Object meta;
  meta["name"] = Value(avatar.spec.title);
  meta["version"] = str("1");
  meta["authors"] = Value(Array{str("the mesen project")});
  meta["copyrightInformation"] = str("Made by the mesen project's asset generator (tools/asset_generator); the project's own work.");
  meta["licenseUrl"] = str("https://vrm.dev/licenses/1.0/");
  meta["avatarPermission"] = str("everyone");
  meta["allowExcessivelyViolentUsage"] = Value(false);
  meta["allowExcessivelySexualUsage"] = Value(false);
  meta["commercialUsage"] = str("corporation");
  meta["allowPoliticalOrReligiousUsage"] = Value(false);
  meta["allowAntisocialOrHateUsage"] = Value(false);
  meta["creditNotation"] = str("unnecessary");
  meta["allowRedistribution"] = Value(true);
  meta["modification"] = str("allowModificationRedistribution");
  vrm["meta"] = Value(meta);

  Object bones;
  for (std::size_t k = 0; k < avatar.skeleton.bones.size(); ++k) {
    Object b;
    b["node"] = Value(static_cast<int>(k));
    bones[avatar.skeleton.bones[k].name] = Value(b);
  }
  Object humanoid;
  humanoid["humanBones"] = Value(bones);
  vrm["humanoid"] = Value(humanoid);

  // The head and face are hidden from their wearer's own eyes; the body below the neck is not.
  Array annotations;
  auto annotate = [&](int node, const char* type) {
    Object a;
    a["node"] = Value(node);
    a["type"] = str(type);
    annotations.emplace_back(a);
  };
  annotate(nodes.body, "both");
  for (const int node : {nodes.head, nodes.eyes, nodes.eyelids, nodes.mouth}) annotate(node, "thirdPersonOnly");
  Object first_person;
  first_person["meshAnnotations"] = Value(annotations);
  vrm["firstPerson"] = Value(first_person);

  const Landmarks& lm = avatar.landmarks;
  const glm::vec3 offset = glm::vec3(0.0F, lm.left_eye_m.y, lm.left_eye_m.z) - lm.head_m;
  Object look_at;
  look_at["type"] = str("bone");
  look_at["offsetFromHeadBone"] = Value(Array{num(offset.x), num(offset.y), num(offset.z)});
  // Degrees in, degrees out: identity up to the limit of each direction (eyes turn further out
  // than in, and further down than up).
  look_at["rangeMapHorizontalInner"] = range_map(28.0, 28.0);
  look_at["rangeMapHorizontalOuter"] = range_map(35.0, 35.0);
  look_at["rangeMapVerticalDown"] = range_map(25.0, 25.0);
  look_at["rangeMapVerticalUp"] = range_map(20.0, 20.0);
  vrm["lookAt"] = Value(look_at);

  const int lids = nodes.eyelids, mouth = nodes.mouth;
  auto lid = [](LidTarget t) { return static_cast<int>(t); };
  auto mt = [](MouthTarget t) { return static_cast<int>(t); };
  Object preset;
  preset["aa"] = expression({bind(mouth, mt(MouthTarget::aa), 1.0)}, false, "none", "none", "none");
  preset["ih"] = expression({bind(mouth, mt(MouthTarget::ih), 1.0)}, false, "none", "none", "none");
  preset["ou"] = expression({bind(mouth, mt(MouthTarget::ou), 1.0)}, false, "none", "none", "none");
  preset["ee"] = expression({bind(mouth, mt(MouthTarget::ee), 1.0)}, false, "none", "none", "none");
  preset["oh"] = expression({bind(mouth, mt(MouthTarget::oh), 1.0)}, false, "none", "none", "none");
  preset["blink"] = expression({bind(lids, lid(LidTarget::blink), 1.0)}, false, "none", "none", "none");
  preset["blinkLeft"] = expression({bind(lids, lid(LidTarget::blink_left), 1.0)}, false, "none", "none", "none");
  preset["blinkRight"] = expression({bind(lids, lid(LidTarget::blink_right), 1.0)}, false, "none", "none", "none");
  // Emotions, for the operator: a smile with a contented squint (it owns the lids, so blinking
  // yields to it), and surprise: brows up, mouth round.
  preset["happy"] = expression({bind(mouth, mt(MouthTarget::smile), 1.0), bind(lids, lid(LidTarget::blink), 0.35)}, false,
                               "blend", "none", "blend");
  preset["relaxed"] = expression({bind(mouth, mt(MouthTarget::smile), 0.5), bind(lids, lid(LidTarget::blink), 0.2)}, false,
                                 "blend", "none", "none");
  preset["surprised"] = expression({bind(lids, lid(LidTarget::brows_up), 1.0), bind(mouth, mt(MouthTarget::oh), 0.6)}, false,
                                   "none", "none", "blend");
  // Anger: knit brows, narrowed lids, a grimace; sadness: brows raised at the middle, heavy
  // lids, corners down. Both own the lids and the mouth as happy does.
  preset["angry"] = expression({bind(lids, lid(LidTarget::brows_angry), 1.0), bind(lids, lid(LidTarget::blink), 0.2),
                                bind(mouth, mt(MouthTarget::grimace), 1.0)},
                               false, "blend", "none", "blend");
  preset["sad"] = expression({bind(lids, lid(LidTarget::brows_sad), 1.0), bind(lids, lid(LidTarget::blink), 0.25),
                              bind(mouth, mt(MouthTarget::frown), 1.0)},
                             false, "blend", "none", "blend");
  preset["neutral"] = expression({}, false, "none", "none", "none");
  Object expressions;
  expressions["preset"] = Value(preset);
  vrm["expressions"] = Value(expressions);
  return Value(vrm);
}

}  // namespace mesen::assets
