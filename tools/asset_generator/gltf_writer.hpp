// Packing the generator's meshes into a tinygltf model and writing it as GLB bytes. One buffer,
// one buffer view per accessor; numbers rounded so the files are byte-identical on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "mesh.hpp"

namespace mesen::assets {

class GltfWriter {
 public:
  GltfWriter();

  // Adds a material; with mtoon, also the VRMC_materials_mtoon extension (VRM 1.0 avatars).
  int add_material(const MaterialSpec& spec, bool mtoon);
  // Adds a mesh; skinned meshes write JOINTS_0/WEIGHTS_0 from each primitive's influences.
  int add_mesh(const Mesh& mesh);
  int add_node(tinygltf::Node node);
  // Float MAT4 accessor, column-major, as skins' inverseBindMatrices want.
  int add_matrices(const std::vector<glm::mat4>& matrices);

  tinygltf::Model& model() { return model_; }
  std::vector<std::uint8_t> glb_bytes() const;

 private:
  int add_accessor(const void* data, std::size_t bytes, std::size_t count, int component_type, int type, int target,
                   bool normalized);
  int add_vec3_accessor(const std::vector<glm::vec3>& values, int target, bool with_bounds);

  tinygltf::Model model_;
};

// Rounds for output: positions to 10 µm, directions to 1e-4, JSON factors to 1e-4 (libm's
// sin/cos/pow may differ in the last bit between CPUs; rounding hides that).
float round_to(float value, float step);
double json_number(double value);
std::vector<double> json_numbers(std::initializer_list<float> values);
glm::vec3 linear_from_srgb(glm::vec3 srgb);

}  // namespace mesen::assets
