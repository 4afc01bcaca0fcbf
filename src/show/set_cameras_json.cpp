// src/avatar's model has no glTF cameras (an avatar needs none), so the set's camera fields of
// view are read here from the file's JSON: nodes[i].camera → cameras[c].perspective.yfov.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "mesen/show/studio_set.hpp"

namespace mesen::show {
namespace {

std::uint32_t read_u32(const std::string& bytes, size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);  // GLB is little-endian, as is every platform we build for
  return v;
}

// The JSON text of a .gltf, or of a .glb's first chunk (glTF 2.0 §4.4: 12-byte header, then
// chunk length, chunk type 'JSON', data).
std::string json_text(const std::string& file, const std::string& bytes) {
  if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return bytes;
  constexpr std::uint32_t json_chunk = 0x4E4F534A;
  if (bytes.size() < 20 || read_u32(bytes, 16) != json_chunk)
    throw std::runtime_error(file + ": a GLB without a JSON chunk first (truncated file?)");
  const std::uint32_t length = read_u32(bytes, 12);
  if (length > bytes.size() - 20) throw std::runtime_error(file + ": its JSON chunk runs past the end (truncated file?)");
  return bytes.substr(20, length);
}

}  // namespace

std::vector<std::pair<std::string, float>> set_camera_fovs(const std::string& path) {
  const std::string file = "set file '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot open it");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const nlohmann::json doc = nlohmann::json::parse(json_text(file, bytes), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) throw std::runtime_error(file + ": its glTF JSON does not parse");

  std::vector<std::pair<std::string, float>> fovs;
  const auto nodes = doc.find("nodes");
  const auto cameras = doc.find("cameras");
  if (nodes == doc.end() || cameras == doc.end() || !nodes->is_array() || !cameras->is_array()) return fovs;
  for (size_t n = 0; n < nodes->size(); ++n) {
    const nlohmann::json& node = (*nodes)[n];
    if (!node.is_object() || !node.contains("camera") || !node["camera"].is_number_unsigned()) continue;
    const size_t c = node["camera"].get<size_t>();
    const std::string name = node.value("name", "node " + std::to_string(n));
    if (c >= cameras->size()) throw std::runtime_error(file + ": node '" + name + "' names camera " + std::to_string(c) + ", past the last");
    const nlohmann::json& camera = (*cameras)[c];
    const nlohmann::json* perspective = camera.is_object() && camera.contains("perspective") ? &camera["perspective"] : nullptr;
    if (perspective == nullptr || !perspective->is_object() || !perspective->contains("yfov") || !(*perspective)["yfov"].is_number())
      throw std::runtime_error(file + ": camera " + std::to_string(c) + " of node '" + name +
                               "' is not a perspective camera with a yfov (orthographic cameras are not broadcast shots)");
    const float yfov_rad = (*perspective)["yfov"].get<float>();
    if (!(yfov_rad > 0.0f && yfov_rad < 3.1f))
      throw std::runtime_error(file + ": camera of node '" + name + "' has yfov " + std::to_string(yfov_rad) + " rad, expected 0…π");
    fovs.emplace_back(name, yfov_rad);
  }
  return fovs;
}

}  // namespace mesen::show
