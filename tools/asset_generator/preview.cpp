// Avatars drawn in the rest pose with morph weights applied on the CPU, the eyes turned about
// their bones and, for the hands, the fingers posed by skinning; the studio drawn in an
// orthographic three-quarter view.
#include "preview.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "raster.hpp"

namespace mesen::assets {
namespace {

struct FacePose {
  std::map<std::string, float> weights;  // "mesh/target" → weight
  float eye_yaw_deg = 0.0F;              // + turns the eyes toward the avatar's left (+x)
  std::map<std::string, glm::quat> bone_rotations;  // by bone name, about the model's axes
};

// Linear blend skinning (glTF 2.0 §3.7.3) with the rest pose's identity rotations replaced by
// the pose's: one model_from_bind matrix per bone.
std::vector<glm::mat4> model_from_bind(const Skeleton& sk, const std::map<std::string, glm::quat>& rotations) {
  std::vector<glm::mat4> model_from_bone(sk.bones.size()), out(sk.bones.size());
  for (std::size_t k = 0; k < sk.bones.size(); ++k) {
    const Bone& b = sk.bones[k];
    const auto r = rotations.find(b.name);
    const glm::mat4 turn = r == rotations.end() ? glm::mat4(1.0F) : glm::mat4_cast(r->second);
    const glm::vec3 from_parent = b.parent < 0 ? b.joint_m : b.joint_m - sk.bones[static_cast<std::size_t>(b.parent)].joint_m;
    const glm::mat4 parent = b.parent < 0 ? glm::mat4(1.0F) : model_from_bone[static_cast<std::size_t>(b.parent)];
    model_from_bone[k] = parent * glm::translate(glm::mat4(1.0F), from_parent) * turn;
    out[k] = model_from_bone[k] * glm::translate(glm::mat4(1.0F), -b.joint_m);
  }
  return out;
}

std::vector<ShadedTriangle> avatar_triangles(const BuiltAvatar& a, const FacePose& pose) {
  std::vector<ShadedTriangle> out;
  const float yaw = pose.eye_yaw_deg * std::numbers::pi_v<float> / 180.0F;
  const glm::mat4 eye_turn = glm::rotate(glm::mat4(1.0F), yaw, glm::vec3(0.0F, 1.0F, 0.0F));
  const int left_eye = a.skeleton.index("leftEye"), right_eye = a.skeleton.index("rightEye");
  for (const Mesh& mesh : a.meshes)
    for (const Primitive& prim : mesh.primitives) {
      const MaterialSpec& m = a.spec.materials[static_cast<std::size_t>(prim.material)];
      std::vector<glm::vec3> p = prim.positions_m, n = prim.normals;
      for (std::size_t t = 0; t < prim.target_deltas_m.size(); ++t) {
        const auto w = pose.weights.find(mesh.name + "/" + mesh.target_names[t]);
        if (w == pose.weights.end()) continue;
        for (std::size_t v = 0; v < p.size(); ++v) p[v] += w->second * prim.target_deltas_m[t][v];
      }
      if (!pose.bone_rotations.empty()) {
        const std::vector<glm::mat4> skin = model_from_bind(a.skeleton, pose.bone_rotations);
        for (std::size_t v = 0; v < p.size(); ++v) {
          glm::mat4 blend(0.0F);
          for (int k = 0; k < 4; ++k) blend += prim.influences[v].weights[k] * skin[prim.influences[v].joints[k]];
          p[v] = glm::vec3(blend * glm::vec4(p[v], 1.0F));
          n[v] = glm::vec3(blend * glm::vec4(n[v], 0.0F));
        }
      }
      if (mesh.name == "eyes")
        for (std::size_t v = 0; v < p.size(); ++v) {
          const int joint = prim.influences[v].joints[0];
          if (joint != left_eye && joint != right_eye) continue;
          const glm::vec3 c = a.skeleton.bones[static_cast<std::size_t>(joint)].joint_m;
          p[v] = c + glm::vec3(eye_turn * glm::vec4(p[v] - c, 0.0F));
          n[v] = glm::vec3(eye_turn * glm::vec4(n[v], 0.0F));
        }
      for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
        ShadedTriangle t;
        for (int k = 0; k < 3; ++k) {
          t.p_m[k] = p[prim.indices[i + k]];
          t.n[k] = n[prim.indices[i + k]];
        }
        t.lit_srgb = m.color_srgb;
        t.shade_srgb = m.shade_srgb;
        t.emissive = m.emissive;
        out.push_back(t);
      }
    }
  return out;
}

glm::mat4 front_view() { return glm::lookAtRH(glm::vec3(0.0F, 0.0F, 10.0F), glm::vec3(0.0F), glm::vec3(0.0F, 1.0F, 0.0F)); }
glm::mat4 side_view() { return glm::lookAtRH(glm::vec3(10.0F, 0.0F, 0.0F), glm::vec3(0.0F), glm::vec3(0.0F, 1.0F, 0.0F)); }

}  // namespace

void write_avatars_preview(const std::vector<BuiltAvatar>& avatars, const std::string& png_path) {
  const int width = 1000 * static_cast<int>(avatars.size()), height = 1800;
  Canvas canvas(width, height, {0.93F, 0.93F, 0.95F}, {0.78F, 0.79F, 0.84F});
  const glm::vec3 light{-0.4F, 0.6F, 0.7F};  // from the upper left front, toward the light
  const float body_ppm = 455.0F;
  int x = 0;
  for (const BuiltAvatar& a : avatars) {
    const std::vector<ShadedTriangle> rest = avatar_triangles(a, {});
    Viewport front{x, 40, 720, 860, front_view(), body_ppm, {0.0F, 0.82F}};
    canvas.draw(rest, front, light);
    Viewport side{x + 720, 40, 280, 860, side_view(), body_ppm, {0.0F, 0.82F}};
    canvas.draw(rest, side, light);
    canvas.label(x + 20, 34, a.spec.title + ": front and side (rest pose)", 24);
    x += 1000;
  }
  // Faces: neutral, then talking and blinking with the eyes turned, then smiling.
  const FacePose poses[] = {
      {{}, 0.0F, {}},
      {{{"mouth/aa", 1.0F}, {"eyelids/blinkRight", 1.0F}}, 25.0F, {}},
      {{{"mouth/smile", 1.0F}, {"eyelids/blink", 0.35F}, {"mouth/ee", 0.4F}}, -20.0F, {}},
      {{{"eyelids/blink", 1.0F}, {"mouth/ou", 1.0F}, {"eyelids/browsUp", 1.0F}}, 0.0F, {}},
  };
  const char* captions[] = {"neutral", "aa, blinkRight, look left 25°", "happy-ish, look right 20°", "blink, ou, brows up"};
  x = 0;
  for (const BuiltAvatar& a : avatars) {
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 c = a.landmarks.head_center_m;
      Viewport face{x + k * 250, 940, 250, 400, front_view(), 860.0F, {c.x, c.y - 0.04F}};
      canvas.draw(avatar_triangles(a, poses[k]), face, light);
      canvas.label(x + k * 250 + 8, 1352, captions[k], 15);
    }
    canvas.label(x + 20, 935, a.spec.title + ": face", 24);
    x += 1000;
  }
  // Anger and sadness, and the left hand's finger bones: the mitten at rest and curled.
  const glm::quat index_curl = glm::angleAxis(glm::radians(-60.0F), glm::vec3(0.0F, 0.0F, 1.0F));
  const glm::quat finger_curl = glm::angleAxis(glm::radians(-45.0F), glm::vec3(0.0F, 0.0F, 1.0F));
  const glm::quat thumb_in = glm::angleAxis(glm::radians(-40.0F), glm::vec3(0.0F, 1.0F, 0.0F));
  FacePose curled{{}, 0.0F, {{"leftIndexProximal", index_curl}, {"leftIndexIntermediate", index_curl}}};
  for (const char* finger : {"Middle", "Ring", "Little"})
    for (const char* phalanx : {"Proximal", "Intermediate", "Distal"}) curled.bone_rotations[std::string("left") + finger + phalanx] = finger_curl;
  curled.bone_rotations["leftThumbProximal"] = thumb_in;
  x = 0;
  for (const BuiltAvatar& a : avatars) {
    const glm::vec3 c = a.landmarks.head_center_m;
    const FacePose faces[] = {{{{"eyelids/browsAngry", 1.0F}, {"eyelids/blink", 0.2F}, {"mouth/grimace", 1.0F}}, 0.0F, {}},
                              {{{"eyelids/browsSad", 1.0F}, {"eyelids/blink", 0.25F}, {"mouth/frown", 1.0F}}, 0.0F, {}}};
    for (int k = 0; k < 2; ++k) {
      Viewport face{x + k * 250, 1380, 250, 400, front_view(), 860.0F, {c.x, c.y - 0.04F}};
      canvas.draw(avatar_triangles(a, faces[k]), face, light);
      canvas.label(x + k * 250 + 8, 1792, k == 0 ? "angry" : "sad", 15);
    }
    const glm::vec2 hand{a.landmarks.wrist_x_m + 0.07F * a.landmarks.s, a.landmarks.shoulder_y_m};
    for (int k = 0; k < 2; ++k) {
      Viewport view{x + 500 + k * 250, 1380, 250, 400, front_view(), 1500.0F, hand};
      canvas.draw(avatar_triangles(a, k == 0 ? FacePose{} : curled), view, light);
      canvas.label(x + 500 + k * 250 + 8, 1792, k == 0 ? "left hand, rest" : "index 60°+60°, fingers 45°×3", 15);
    }
    canvas.label(x + 20, 1375, a.spec.title + ": angry, sad; finger bones", 24);
    x += 1000;
  }
  canvas.write_png(png_path);
}

void write_studio_preview(const StudioSet& set, const std::string& png_path) {
  const int width = 1600, height = 900;
  Canvas canvas(width, height, {0.2F, 0.2F, 0.23F}, {0.1F, 0.1F, 0.12F});
  // World transforms of the anchors (one level of parenting is all the set uses).
  auto world_from_anchor = [&](int k) {
    glm::mat4 m(1.0F);
    std::vector<int> chain;
    for (int i = k; i >= 0; i = set.anchors[static_cast<std::size_t>(i)].parent) chain.insert(chain.begin(), i);
    for (const int i : chain) {
      const Anchor& a = set.anchors[static_cast<std::size_t>(i)];
      m = m * glm::translate(glm::mat4(1.0F), a.position_m) * glm::mat4_cast(a.rotation);
    }
    return m;
  };
  std::vector<ShadedTriangle> tris;
  for (const SetPiece& piece : set.pieces) {
    const glm::mat4 world = piece.parent >= 0 ? world_from_anchor(piece.parent) : glm::mat4(1.0F);
    for (const Primitive& prim : piece.mesh.primitives) {
      const MaterialSpec& m = set.materials[static_cast<std::size_t>(prim.material)];
      for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
        ShadedTriangle t;
        for (int k = 0; k < 3; ++k) {
          t.p_m[k] = glm::vec3(world * glm::vec4(prim.positions_m[prim.indices[i + k]], 1.0F));
          t.n[k] = glm::vec3(world * glm::vec4(prim.normals[prim.indices[i + k]], 0.0F));
        }
        t.lit_srgb = m.color_srgb;
        t.shade_srgb = m.color_srgb * 0.45F;
        t.emissive = m.emissive;
        tris.push_back(t);
      }
    }
  }
  // Seat markers: a small upright arrow per seat anchor, showing where it faces.
  for (std::size_t k = 0; k < set.anchors.size(); ++k) {
    if (set.anchors[k].kind != Anchor::Kind::seat_hips) continue;
    const glm::mat4 world = world_from_anchor(static_cast<int>(k));
    const glm::vec3 o = glm::vec3(world * glm::vec4(0.0F, 0.0F, 0.0F, 1.0F));
    const glm::vec3 f = glm::vec3(world * glm::vec4(0.0F, 0.0F, 0.35F, 1.0F));
    const glm::vec3 up{0.0F, 0.5F, 0.0F};
    ShadedTriangle t;
    t.p_m[0] = o;
    t.p_m[1] = f;
    t.p_m[2] = o + up;
    const glm::vec3 n = glm::normalize(glm::cross(f - o, up));
    for (glm::vec3& nn : t.n) nn = n;
    t.lit_srgb = t.shade_srgb = {0.2F, 0.9F, 0.4F};
    t.emissive = 1.0F;
    tris.push_back(t);
    std::swap(t.p_m[1], t.p_m[2]);
    for (glm::vec3& nn : t.n) nn = -n;
    tris.push_back(t);
  }
  const glm::mat4 view = glm::lookAtRH(glm::vec3(5.0F, 6.0F, 10.0F), glm::vec3(0.0F, 0.8F, 0.5F), glm::vec3(0.0F, 1.0F, 0.0F));
  Viewport vp{0, 0, width, height, view, 92.0F, {0.0F, -0.9F}};
  canvas.draw(tris, vp, glm::vec3(0.3F, 0.8F, 0.6F));
  canvas.label(20, 36, "studio.glb: orthographic three-quarter view (green: seat_a_hips / seat_b_hips, facing)", 22);
  canvas.write_png(png_path);
}

}  // namespace mesen::assets
