// Writing the studio set as GLB: plain PBR materials, one node per set piece, anchor nodes for
// seats, cameras (with glTF cameras) and lights (KHR_lights_punctual).
#include <cmath>

#include "gltf_writer.hpp"
#include "studio.hpp"

namespace mesen::assets {

std::vector<std::uint8_t> studio_glb_bytes(const StudioSet& set) {
  GltfWriter w;
  tinygltf::Model& model = w.model();
  for (const MaterialSpec& m : set.materials) w.add_material(m, false);
  model.scenes[0].name = "studio";

  for (const StudioLight& l : set.lights) {
    tinygltf::Light light;
    light.name = l.name;
    light.color = json_numbers({l.color.r, l.color.g, l.color.b});
    light.intensity = json_number(l.intensity);
    light.range = json_number(l.range_m);
    if (l.type == StudioLight::Type::spot) {
      light.type = "spot";
      light.spot.innerConeAngle = json_number(l.inner_cone_rad);
      light.spot.outerConeAngle = json_number(l.outer_cone_rad);
    } else {
      light.type = l.type == StudioLight::Type::point ? "point" : "directional";
    }
    model.lights.push_back(light);
  }

  auto round6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  std::vector<int> anchor_node;
  for (const Anchor& a : set.anchors) {
    tinygltf::Node node;
    node.name = a.name;
    node.translation = {round6(a.position_m.x), round6(a.position_m.y), round6(a.position_m.z)};
    const glm::quat q = glm::normalize(a.rotation);
    if (q != glm::quat(1.0F, 0.0F, 0.0F, 0.0F)) node.rotation = {round6(q.x), round6(q.y), round6(q.z), round6(q.w)};
    if (a.kind == Anchor::Kind::light) {
      tinygltf::Value::Object ext;
      ext["light"] = tinygltf::Value(a.light);
      node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
    }
    if (a.kind == Anchor::Kind::camera) {
      tinygltf::Camera cam;
      cam.name = a.name;
      cam.type = "perspective";
      cam.perspective.aspectRatio = json_number(16.0 / 9.0);
      cam.perspective.yfov = json_number(a.yfov_rad);
      cam.perspective.znear = 0.05;
      cam.perspective.zfar = 100.0;
      model.cameras.push_back(cam);
      node.camera = static_cast<int>(model.cameras.size() - 1);
    }
    if (a.kind == Anchor::Kind::seat || a.kind == Anchor::Kind::seat_hips) {
      tinygltf::Value::Object extras;
      extras["mesen_anchor"] = tinygltf::Value(std::string(a.kind == Anchor::Kind::seat ? "seat" : "seat_hips"));
      if (a.kind == Anchor::Kind::seat) extras["seat_height_m"] = tinygltf::Value(json_number(kSeatHeightM));
      node.extras = tinygltf::Value(extras);
    }
    anchor_node.push_back(w.add_node(node));
  }
  for (std::size_t k = 0; k < set.anchors.size(); ++k) {
    const int parent = set.anchors[k].parent;
    if (parent >= 0)
      model.nodes[static_cast<std::size_t>(anchor_node[static_cast<std::size_t>(parent)])].children.push_back(anchor_node[k]);
    else
      model.scenes[0].nodes.push_back(anchor_node[k]);
  }
  for (const SetPiece& piece : set.pieces) {
    tinygltf::Node node;
    node.name = piece.node_name;
    node.mesh = w.add_mesh(piece.mesh);
    const int index = w.add_node(node);
    if (piece.parent >= 0)
      model.nodes[static_cast<std::size_t>(anchor_node[static_cast<std::size_t>(piece.parent)])].children.push_back(index);
    else
      model.scenes[0].nodes.push_back(index);
  }
  return w.glb_bytes();
}

}  // namespace mesen::assets
