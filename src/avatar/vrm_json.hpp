// Typed reads from the VRM extensions' JSON: a field of the wrong type is an error that names
// its path ("VRMC_vrm.humanoid.humanBones.hips.node is a string, expected an integer"), so a
// damaged file never turns into a wrong avatar silently. Reads nlohmann::json, not tinygltf's
// Values, which drop nulls and empty containers and wrap integers past 2^31.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "load_context.hpp"
#include "mesen/avatar/model.hpp"

namespace mesen::avatar::detail {

using Json = nlohmann::json;

class JsonObject {
 public:
  JsonObject(LoadContext& ctx, const Json& value, std::string path);  // fails unless an object

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return value_->contains(key); }
  std::vector<std::string> keys() const;
  std::optional<JsonObject> object(const std::string& key) const;  // nullopt when absent
  // The elements of an array field (empty when absent); fails when not an array.
  std::vector<const Json*> array(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  float real(const std::string& key, float fallback) const { return static_cast<float>(number(key, fallback)); }
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback = "") const;
  glm::vec2 vec2(const std::string& key, glm::vec2 fallback) const;  // [x, y]
  glm::vec3 vec3(const std::string& key, glm::vec3 fallback) const;  // [x, y, z]
  glm::vec4 vec4(const std::string& key, glm::vec4 fallback) const;
  glm::vec3 xyz(const std::string& key, glm::vec3 fallback) const;   // {"x":…, "y":…, "z":…} (VRM 0.x)
  // An index into a list of `count`: -1 when absent; fails when out of range.
  int index(const std::string& key, std::size_t count, const char* of_what) const;
  // A glTF textureInfo ({index, texCoord, scale, extensions.KHR_texture_transform}) as a TextureRef.
  TextureRef texture(const std::string& key, std::size_t texture_count) const;

  [[noreturn]] void fail_field(const std::string& key, const std::string& problem) const;

 private:
  const Json& get(const std::string& key) const { return (*value_)[key]; }
  LoadContext* ctx_;
  const Json* value_;
  std::string path_;
};

// A textureInfo's KHR_texture_transform (offset, rotation, scale, texCoord), if it has one.
void read_texture_transform(const JsonObject& texture_info, TextureRef& ref);

const char* json_type_name(const Json& v);
// A number that is an integer (JSON 3 or 3.0) that fits an int; nullopt otherwise.
std::optional<int> as_integer(const Json& v);

}  // namespace mesen::avatar::detail
