// GLB writing through tinygltf (Debian's libtinygltf-dev).
#include "gltf_writer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mesen::assets {

float round_to(float value, float step) { return std::round(value / step) * step; }

double json_number(double value) { return std::round(value * 1e4) / 1e4; }

std::vector<double> json_numbers(std::initializer_list<float> values) {
  std::vector<double> out;
  for (const float v : values) out.push_back(json_number(v));
  return out;
}

glm::vec3 linear_from_srgb(glm::vec3 srgb) {
  // IEC 61966-2-1.
  auto f = [](float c) { return c <= 0.04045F ? c / 12.92F : std::pow((c + 0.055F) / 1.055F, 2.4F); };
  return {f(srgb.r), f(srgb.g), f(srgb.b)};
}

GltfWriter::GltfWriter() {
  model_.asset.version = "2.0";
  model_.asset.generator = "mesen_make_assets (tools/asset_generator)";
  model_.buffers.emplace_back();
  model_.scenes.emplace_back();
  model_.defaultScene = 0;
}

int GltfWriter::add_accessor(const void* data, std::size_t bytes, std::size_t count, int component_type, int type,
                             int target, bool normalized) {
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);  // glTF 3.6.2.4: accessors 4-byte aligned
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model_.bufferViews.push_back(view);
  tinygltf::Accessor acc;
  acc.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
  acc.byteOffset = 0;
  acc.componentType = component_type;
  acc.type = type;
  acc.count = count;
  acc.normalized = normalized;
  model_.accessors.push_back(acc);
  return static_cast<int>(model_.accessors.size() - 1);
}

int GltfWriter::add_vec3_accessor(const std::vector<glm::vec3>& values, int target, bool with_bounds) {
  const int index = add_accessor(values.data(), values.size() * sizeof(glm::vec3), values.size(),
                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, target, false);
  if (with_bounds) {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{std::numeric_limits<float>::lowest()};
    for (const glm::vec3& v : values) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    model_.accessors[static_cast<std::size_t>(index)].minValues = {lo.x, lo.y, lo.z};
    model_.accessors[static_cast<std::size_t>(index)].maxValues = {hi.x, hi.y, hi.z};
  }
  return index;
}

int GltfWriter::add_matrices(const std::vector<glm::mat4>& matrices) {
  return add_accessor(matrices.data(), matrices.size() * sizeof(glm::mat4), matrices.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                      TINYGLTF_TYPE_MAT4, 0, false);
}

int GltfWriter::add_material(const MaterialSpec& spec, bool mtoon) {
  tinygltf::Material m;
  m.name = spec.name;
  const glm::vec3 color = linear_from_srgb(spec.color_srgb);
  m.pbrMetallicRoughness.baseColorFactor = {json_number(color.r), json_number(color.g), json_number(color.b), 1.0};
  m.pbrMetallicRoughness.metallicFactor = json_number(spec.metallic);
  m.pbrMetallicRoughness.roughnessFactor = json_number(spec.roughness);
  if (spec.emissive > 0.0F) m.emissiveFactor = json_numbers({color.r * spec.emissive, color.g * spec.emissive, color.b * spec.emissive});
  if (mtoon) {
    // VRMC_materials_mtoon 1.0: a two-tone ramp (lit colour, shade colour), a soft rim and a thin
    // world-space outline; approximate values in the range VRoid exports use.
    const glm::vec3 shade = linear_from_srgb(spec.shade_srgb);
    const glm::vec3 outline = linear_from_srgb(spec.shade_srgb * 0.45F);
    tinygltf::Value::Object o;
    o["specVersion"] = tinygltf::Value(std::string("1.0"));
    o["transparentWithZWrite"] = tinygltf::Value(false);
    o["renderQueueOffsetNumber"] = tinygltf::Value(0);
    auto vec3 = [](glm::vec3 v) {
      return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(json_number(v.r)), tinygltf::Value(json_number(v.g)),
                                                    tinygltf::Value(json_number(v.b))});
    };
    o["shadeColorFactor"] = vec3(shade);
    o["shadingShiftFactor"] = tinygltf::Value(json_number(-0.05));
    o["shadingToonyFactor"] = tinygltf::Value(json_number(0.92));
    o["giEqualizationFactor"] = tinygltf::Value(json_number(0.9));
    o["parametricRimColorFactor"] = vec3(glm::vec3(0.12F));
    o["parametricRimFresnelPowerFactor"] = tinygltf::Value(json_number(4.0));
    o["parametricRimLiftFactor"] = tinygltf::Value(json_number(0.05));
    o["rimLightingMixFactor"] = tinygltf::Value(json_number(1.0));
    const bool outlined = spec.emissive == 0.0F && spec.name != "mouth" && spec.name != "teeth" && spec.name != "lash";
    o["outlineWidthMode"] = tinygltf::Value(std::string(outlined ? "worldCoordinates" : "none"));
    o["outlineWidthFactor"] = tinygltf::Value(json_number(outlined ? 0.0015 : 0.0));
    o["outlineColorFactor"] = vec3(outline);
    o["outlineLightingMixFactor"] = tinygltf::Value(json_number(1.0));
    m.extensions["VRMC_materials_mtoon"] = tinygltf::Value(o);
  }
  model_.materials.push_back(m);
  return static_cast<int>(model_.materials.size() - 1);
}

int GltfWriter::add_mesh(const Mesh& mesh) {
  tinygltf::Mesh out;
  out.name = mesh.name;
  for (const Primitive& prim : mesh.primitives) {
    if (prim.positions_m.empty() || prim.indices.empty()) throw std::logic_error("mesh '" + mesh.name + "': empty primitive");
    tinygltf::Primitive p;
    p.material = prim.material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    std::vector<glm::vec3> positions, normals;
    for (const glm::vec3& v : prim.positions_m) positions.push_back({round_to(v.x, 1e-5F), round_to(v.y, 1e-5F), round_to(v.z, 1e-5F)});
    for (const glm::vec3& n : prim.normals) {
      const glm::vec3 q = glm::normalize(n);
      normals.push_back({round_to(q.x, 1e-4F), round_to(q.y, 1e-4F), round_to(q.z, 1e-4F)});
    }
    p.attributes["POSITION"] = add_vec3_accessor(positions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.attributes["NORMAL"] = add_vec3_accessor(normals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    if (!prim.influences.empty()) {
      std::vector<std::uint8_t> joints;
      std::vector<std::uint16_t> weights;
      for (const Influences& in : prim.influences) {
        // Normalized 16-bit weights that sum to exactly 65535: the rounding rest goes to the
        // strongest influence.
        std::array<int, 4> w{};
        int sum = 0;
        for (int k = 0; k < 4; ++k) {
          w[k] = static_cast<int>(std::lround(in.weights[k] * 65535.0F));
          sum += w[k];
        }
        w[0] += 65535 - sum;
        for (int k = 0; k < 4; ++k) {
          joints.push_back(w[k] > 0 ? in.joints[k] : 0);
          weights.push_back(static_cast<std::uint16_t>(w[k]));
        }
      }
      p.attributes["JOINTS_0"] = add_accessor(joints.data(), joints.size(), prim.influences.size(),
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                                              TINYGLTF_TARGET_ARRAY_BUFFER, false);
      p.attributes["WEIGHTS_0"] = add_accessor(weights.data(), weights.size() * 2, prim.influences.size(),
                                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                                               TINYGLTF_TARGET_ARRAY_BUFFER, true);
    }
    for (const std::vector<glm::vec3>& deltas : prim.target_deltas_m) {
      std::vector<glm::vec3> d;
      for (const glm::vec3& v : deltas) d.push_back({round_to(v.x, 1e-5F), round_to(v.y, 1e-5F), round_to(v.z, 1e-5F)});
      p.targets.push_back({{"POSITION", add_vec3_accessor(d, TINYGLTF_TARGET_ARRAY_BUFFER, true)}});
    }
    if (prim.positions_m.size() <= 65535) {
      std::vector<std::uint16_t> idx(prim.indices.begin(), prim.indices.end());
      p.indices = add_accessor(idx.data(), idx.size() * 2, idx.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                               TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
    } else {
      p.indices = add_accessor(prim.indices.data(), prim.indices.size() * 4, prim.indices.size(),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
    }
    out.primitives.push_back(p);
  }
  if (!mesh.target_names.empty()) {
    tinygltf::Value::Array names;
    for (const std::string& n : mesh.target_names) names.emplace_back(n);
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    out.extras = tinygltf::Value(extras);
    out.weights.assign(mesh.target_names.size(), 0.0);
  }
  model_.meshes.push_back(out);
  return static_cast<int>(model_.meshes.size() - 1);
}

int GltfWriter::add_node(tinygltf::Node node) {
  model_.nodes.push_back(std::move(node));
  return static_cast<int>(model_.nodes.size() - 1);
}

std::vector<std::uint8_t> GltfWriter::glb_bytes() const {
  tinygltf::TinyGLTF gltf;
  std::ostringstream out(std::ios::binary);
  if (!gltf.WriteGltfSceneToStream(&model_, out, false, true)) throw std::runtime_error("tinygltf could not write the GLB");
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

}  // namespace mesen::assets
