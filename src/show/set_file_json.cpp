// src/avatar's model has no glTF cameras or lights (an avatar needs neither), so the set's
// camera fields of view and its KHR_lights_punctual lights are read here from the file's JSON:
// nodes[i].camera → cameras[c].perspective.yfov, nodes[i].extensions.KHR_lights_punctual.light →
// extensions.KHR_lights_punctual.lights[l].
#include <cmath>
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

nlohmann::json read_json(const std::string& file, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot open it");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  nlohmann::json doc = nlohmann::json::parse(json_text(file, bytes), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) throw std::runtime_error(file + ": its glTF JSON does not parse");
  return doc;
}

std::string node_name(const nlohmann::json& node, size_t n) {
  const auto name = node.find("name");
  return name != node.end() && name->is_string() ? name->get<std::string>() : "node " + std::to_string(n);
}

std::vector<std::pair<std::string, float>> camera_fovs(const std::string& file, const nlohmann::json& doc) {
  std::vector<std::pair<std::string, float>> fovs;
  const auto nodes = doc.find("nodes");
  const auto cameras = doc.find("cameras");
  if (nodes == doc.end() || cameras == doc.end() || !nodes->is_array() || !cameras->is_array()) return fovs;
  for (size_t n = 0; n < nodes->size(); ++n) {
    const nlohmann::json& node = (*nodes)[n];
    if (!node.is_object() || !node.contains("camera") || !node["camera"].is_number_unsigned()) continue;
    const size_t c = node["camera"].get<size_t>();
    const std::string name = node_name(node, n);
    if (c >= cameras->size()) throw std::runtime_error(file + ": node '" + name + "' names camera " + std::to_string(c) + ", past the last");
    const nlohmann::json& camera = (*cameras)[c];
    const nlohmann::json* perspective = camera.is_object() && camera.contains("perspective") ? &camera["perspective"] : nullptr;
    if (perspective == nullptr || !perspective->is_object() || !perspective->contains("yfov") || !(*perspective)["yfov"].is_number())
      throw std::runtime_error(file + ": camera " + std::to_string(c) + " of node '" + name +
                               "' is not a perspective camera with a yfov (orthographic cameras are not broadcast shots)");
    const double yfov_rad = (*perspective)["yfov"].get<double>();  // double: narrowing a huge one is undefined
    if (!(yfov_rad > 0.0 && yfov_rad < 3.1))
      throw std::runtime_error(file + ": camera of node '" + name + "' has yfov " + std::to_string(yfov_rad) + " rad, expected 0…π");
    fovs.emplace_back(name, static_cast<float>(yfov_rad));
  }
  return fovs;
}

float number_or(const nlohmann::json& object, const char* key, float fallback, const std::string& what) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number()) throw std::runtime_error(what + ": '" + key + "' is not a number");
  // As a double first: a double past float's range would make the narrowing undefined.
  const double v = it->get<double>();
  if (!std::isfinite(v) || std::abs(v) > 1e30) throw std::runtime_error(what + ": '" + key + "' is not finite");
  return static_cast<float>(v);
}

// One KHR_lights_punctual light, checked: its type, colour, intensity, range and cones.
SetLightSource light_source(const nlohmann::json& light, const std::string& what) {
  if (!light.is_object()) throw std::runtime_error(what + " is not a JSON object");
  SetLightSource s;
  const std::string type = light.contains("type") && light["type"].is_string() ? light["type"].get<std::string>() : "";
  if (type == "directional")
    s.type = SetLightSource::Type::directional;
  else if (type == "point")
    s.type = SetLightSource::Type::point;
  else if (type == "spot")
    s.type = SetLightSource::Type::spot;
  else
    throw std::runtime_error(what + ": type '" + type + "', expected directional, point or spot");
  if (const auto color = light.find("color"); color != light.end()) {
    if (!color->is_array() || color->size() != 3 || !(*color)[0].is_number() || !(*color)[1].is_number() || !(*color)[2].is_number())
      throw std::runtime_error(what + ": 'color' is not three numbers");
    for (int c = 0; c < 3; ++c) {
      const double v = (*color)[size_t(c)].get<double>();
      if (!(v >= 0.0 && v <= 1e6)) throw std::runtime_error(what + ": 'color' must be finite and not negative");
      s.color[c] = static_cast<float>(v);
    }
  }
  s.intensity = number_or(light, "intensity", 1.0f, what);
  s.range_m = number_or(light, "range", 0.0f, what);
  if (s.intensity < 0.0f) throw std::runtime_error(what + ": a negative intensity");
  if (s.range_m < 0.0f) throw std::runtime_error(what + ": a negative range");
  if (s.type == SetLightSource::Type::spot) {
    const auto spot = light.find("spot");
    const nlohmann::json none = nlohmann::json::object();
    const nlohmann::json& cone = spot != light.end() && spot->is_object() ? *spot : none;
    s.inner_cone_rad = number_or(cone, "innerConeAngle", 0.0f, what);
    s.outer_cone_rad = number_or(cone, "outerConeAngle", 0.785398f, what);
    if (!(s.inner_cone_rad >= 0.0f && s.inner_cone_rad < s.outer_cone_rad && s.outer_cone_rad <= 1.5707964f))
      throw std::runtime_error(what + ": cone angles " + std::to_string(s.inner_cone_rad) + " and " + std::to_string(s.outer_cone_rad) +
                               " rad, expected 0 ≤ inner < outer ≤ π/2 (KHR_lights_punctual)");
  }
  return s;
}

std::vector<SetLightSource> light_sources(const std::string& file, const nlohmann::json& doc) {
  std::vector<SetLightSource> sources;
  const auto nodes = doc.find("nodes");
  const auto extensions = doc.find("extensions");
  if (nodes == doc.end() || !nodes->is_array() || extensions == doc.end() || !extensions->is_object()) return sources;
  const auto khr = extensions->find("KHR_lights_punctual");
  if (khr == extensions->end() || !khr->is_object() || !khr->contains("lights") || !(*khr)["lights"].is_array()) return sources;
  const nlohmann::json& lights = (*khr)["lights"];
  for (size_t n = 0; n < nodes->size(); ++n) {
    const nlohmann::json& node = (*nodes)[n];
    if (!node.is_object() || !node.contains("extensions") || !node["extensions"].is_object()) continue;
    const nlohmann::json& ext = node["extensions"];
    if (!ext.contains("KHR_lights_punctual") || !ext["KHR_lights_punctual"].is_object()) continue;
    const nlohmann::json& ref = ext["KHR_lights_punctual"];
    const std::string name = node_name(node, n);
    if (!ref.contains("light") || !ref["light"].is_number_unsigned() || ref["light"].get<size_t>() >= lights.size())
      throw std::runtime_error(file + ": node '" + name + "' names a KHR_lights_punctual light that is not there");
    const size_t l = ref["light"].get<size_t>();
    SetLightSource s = light_source(lights[l], file + ": light " + std::to_string(l) + " of node '" + name + "'");
    s.node_name = name;
    sources.push_back(std::move(s));
  }
  return sources;
}

}  // namespace

SetFileExtras read_set_file_extras(const std::string& path) {
  const std::string file = "set file '" + path + "'";
  const nlohmann::json doc = read_json(file, path);
  return {camera_fovs(file, doc), light_sources(file, doc)};
}

}  // namespace mesen::show
