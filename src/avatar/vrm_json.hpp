// Typed reads from the VRM extensions' JSON (tinygltf Values): a field of the wrong type is an
// error that names its path ("VRMC_vrm.humanoid.humanBones.hips.node is a string, expected an
// integer"), so a damaged file never turns into a wrong avatar silently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "load_context.hpp"
#include "mesen/avatar/model.hpp"

namespace mesen::avatar::detail {

class JsonObject {
 public:
  JsonObject(LoadContext& ctx, const tinygltf::Value& value, std::string path);  // fails unless an object

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;
  std::optional<JsonObject> object(const std::string& key) const;  // nullopt when absent
  // The elements of an array field (empty when absent); fails when not an array.
  std::vector<const tinygltf::Value*> array(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  float real(const std::string& key, float fallback) const { return static_cast<float>(number(key, fallback)); }
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback = "") const;
  glm::vec3 vec3(const std::string& key, glm::vec3 fallback) const;  // [x, y, z]
  glm::vec4 vec4(const std::string& key, glm::vec4 fallback) const;
  glm::vec3 xyz(const std::string& key, glm::vec3 fallback) const;   // {"x":…, "y":…, "z":…} (VRM 0.x)
  // An index into a list of `count`: -1 when absent; fails when out of range.
  int index(const std::string& key, std::size_t count, const char* of_what) const;
  // A glTF textureInfo ({index, texCoord, scale}) as a TextureRef.
  TextureRef texture(const std::string& key, std::size_t texture_count) const;

  [[noreturn]] void fail_field(const std::string& key, const std::string& problem) const;
  LoadContext& ctx() const { return *ctx_; }

 private:
  const tinygltf::Value& get(const std::string& key) const { return value_->Get(key); }
  LoadContext* ctx_;
  const tinygltf::Value* value_;
  std::string path_;
};

const char* json_type_name(const tinygltf::Value& v);
// A number that is an integer (JSON 3 or 3.0); nullopt otherwise.
std::optional<int> as_integer(const tinygltf::Value& v);

}  // namespace mesen::avatar::detail
