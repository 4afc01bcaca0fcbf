// Test avatars: a VRM 1.0 one with lookAt range maps, presets with overrides and a binary
// custom expression; the same body as VRM 0.x (facing −Z, one mesh on two nodes); and plain glTF.
#include "test_files.hpp"

#include <fmt/format.h>

namespace mesen::avatar::test {

std::string vrm1_extension(const std::string& human_bones) {
  return fmt::format(R"("VRMC_vrm": {{"specVersion": "1.0",
  "meta": {{"name": "Test", "authors": ["mesen"], "licenseUrl": "https://vrm.dev/licenses/1.0/"}},
  "humanoid": {{"humanBones": {{{}}}}},
  "lookAt": {{"type": "bone", "offsetFromHeadBone": [0, 0.06, 0.05],
    "rangeMapHorizontalInner": {{"inputMaxValue": 90, "outputScale": 8}},
    "rangeMapHorizontalOuter": {{"inputMaxValue": 90, "outputScale": 12}},
    "rangeMapVerticalDown": {{"inputMaxValue": 90, "outputScale": 10}},
    "rangeMapVerticalUp": {{"inputMaxValue": 60, "outputScale": 15}}}},
  "expressions": {{
    "preset": {{
      "aa": {{"morphTargetBinds": [{{"node": 0, "index": 0, "weight": 1.0}}]}},
      "blink": {{"morphTargetBinds": [{{"node": 0, "index": 1, "weight": 1.0}}]}},
      "happy": {{"overrideBlink": "block", "overrideMouth": "blend",
                "materialColorBinds": [{{"material": 0, "type": "color", "targetValue": [1, 0, 0, 1]}}]}}}},
    "custom": {{"wink": {{"isBinary": true, "morphTargetBinds": [{{"node": 0, "index": 1, "weight": 0.5}}]}}}}}}}})",
                     human_bones);
}

std::vector<std::uint8_t> vrm1_glb(const std::string& extension) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  const std::string ext = extension.empty() ? vrm1_extension(vrm1_human_bones()) : extension;
  return b.glb(a.members + ",\n\"extensionsUsed\": [\"VRMC_vrm\"],\n\"extensions\": {" + ext + "}");
}

std::vector<std::uint8_t> vrm0_glb() {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b, /*facing_minus_z=*/true, /*second_instance=*/true);
  const std::string ext = fmt::format(R"("VRM": {{"specVersion": "0.0", "exporterVersion": "UniVRM-0.99",
  "meta": {{"title": "Test0", "author": "mesen", "licenseName": "CC0"}},
  "humanoid": {{"humanBones": [{}]}},
  "firstPerson": {{"firstPersonBone": {}, "firstPersonBoneOffset": {{"x": 0, "y": 0.06, "z": 0.04}},
    "lookAtTypeName": "BlendShape",
    "lookAtHorizontalInner": {{"curve": [0, 0, 0, 1, 1, 1, 1, 0], "xRange": 90, "yRange": 1}},
    "lookAtHorizontalOuter": {{"curve": [0, 0, 0, 1, 1, 1, 1, 0], "xRange": 60, "yRange": 0.8}},
    "lookAtVerticalDown": {{"curve": [0, 0, 0, 1, 1, 1, 1, 0], "xRange": 90, "yRange": 1}},
    "lookAtVerticalUp": {{"curve": [0, 0, 0, 1, 1, 1, 1, 0], "xRange": 90, "yRange": 1}}}},
  "blendShapeMaster": {{"blendShapeGroups": [
    {{"name": "A", "presetName": "a", "binds": [{{"mesh": 0, "index": 0, "weight": 100}}], "materialValues": []}},
    {{"name": "Blink", "presetName": "blink", "binds": [{{"mesh": 0, "index": 1, "weight": 50}}], "isBinary": false}},
    {{"name": "Joy", "presetName": "joy", "binds": [],
      "materialValues": [{{"materialName": "Skin", "propertyName": "_Color", "targetValue": [1, 0, 0, 1]}}]}},
    {{"name": "LookLeft", "presetName": "lookleft", "binds": [{{"mesh": 0, "index": 1, "weight": 100}}]}},
    {{"name": "Smile2", "presetName": "unknown", "isBinary": true, "binds": [{{"mesh": 0, "index": 0, "weight": 30}}]}}]}},
  "materialProperties": [{{"name": "Skin", "shader": "VRM/MToon", "renderQueue": 2000,
    "floatProperties": {{"_ShadeToony": 0.5, "_ShadeShift": 0, "_OutlineWidthMode": 1, "_OutlineWidth": 0.2}},
    "vectorProperties": {{"_ShadeColor": [1, 1, 1, 1], "_RimColor": [0, 0, 0, 1]}},
    "textureProperties": {{}}}}]}})",
                                      vrm0_human_bones(), kHead);
  return b.glb(a.members + ",\n\"extensionsUsed\": [\"VRM\"],\n\"extensions\": {" + ext + "}");
}

std::vector<std::uint8_t> plain_glb(bool eyes) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b, false, false, eyes);
  return b.glb(a.members);
}

}  // namespace mesen::avatar::test
