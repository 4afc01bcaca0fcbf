// JsonObject: the VRM extensions' fields, read with their types checked.
#include "vrm_json.hpp"

#include <cmath>

namespace mesen::avatar::detail {

const char* json_type_name(const tinygltf::Value& v) {
  if (v.IsBool()) return "a boolean";
  if (v.IsNumber()) return "a number";
  if (v.IsString()) return "a string";
  if (v.IsArray()) return "an array";
  if (v.IsObject()) return "an object";
  return "null";
}

std::optional<int> as_integer(const tinygltf::Value& v) {
  if (v.IsInt()) return v.Get<int>();
  if (v.IsReal()) {
    const double d = v.Get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 2147483647.0) return static_cast<int>(d);
  }
  return std::nullopt;
}

JsonObject::JsonObject(LoadContext& ctx, const tinygltf::Value& value, std::string path)
    : ctx_(&ctx), value_(&value), path_(std::move(path)) {
  if (!value.IsObject()) ctx.fail(path_ + " is " + json_type_name(value) + ", expected an object");
}

bool JsonObject::has(const std::string& key) const { return value_->Has(key); }

std::vector<std::string> JsonObject::keys() const { return value_->Keys(); }

void JsonObject::fail_field(const std::string& key, const std::string& problem) const {
  ctx_->fail(path_ + "." + key + " " + problem);
}

std::optional<JsonObject> JsonObject::object(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return JsonObject(*ctx_, get(key), path_ + "." + key);
}

std::vector<const tinygltf::Value*> JsonObject::array(const std::string& key) const {
  std::vector<const tinygltf::Value*> out;
  if (!has(key)) return out;
  const tinygltf::Value& v = get(key);
  if (!v.IsArray()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected an array");
  for (std::size_t i = 0; i < v.ArrayLen(); ++i) out.push_back(&v.Get(static_cast<int>(i)));
  return out;
}

double JsonObject::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const tinygltf::Value& v = get(key);
  if (!v.IsNumber()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a number");
  const double d = v.GetNumberAsDouble();
  if (!std::isfinite(d)) fail_field(key, "is not finite");
  return d;
}

int JsonObject::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const tinygltf::Value& v = get(key);
  const auto i = as_integer(v);
  if (!i) fail_field(key, std::string("is ") + (v.IsNumber() ? "not a whole number" : json_type_name(v)) + ", expected an integer");
  return *i;
}

bool JsonObject::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const tinygltf::Value& v = get(key);
  if (!v.IsBool()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a boolean");
  return v.Get<bool>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const tinygltf::Value& v = get(key);
  if (!v.IsString()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a string");
  return v.Get<std::string>();
}

namespace {
template <int N>
glm::vec<N, float> read_vec(const JsonObject& o, const std::vector<const tinygltf::Value*>& items, const std::string& key) {
  // Fewer than N numbers is wrong; more is tolerated (some exporters write RGBA for RGB).
  if (items.size() < static_cast<std::size_t>(N))
    o.fail_field(key, "has " + std::to_string(items.size()) + " numbers, expected " + std::to_string(N));
  glm::vec<N, float> out;
  for (int i = 0; i < N; ++i) {
    const tinygltf::Value& v = *items[static_cast<std::size_t>(i)];
    if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()))
      o.fail_field(key, "[" + std::to_string(i) + "] is " + json_type_name(v) + ", expected a finite number");
    out[i] = static_cast<float>(v.GetNumberAsDouble());
  }
  return out;
}
}  // namespace

glm::vec3 JsonObject::vec3(const std::string& key, glm::vec3 fallback) const {
  if (!has(key)) return fallback;
  return read_vec<3>(*this, array(key), key);
}

glm::vec4 JsonObject::vec4(const std::string& key, glm::vec4 fallback) const {
  if (!has(key)) return fallback;
  return read_vec<4>(*this, array(key), key);
}

glm::vec3 JsonObject::xyz(const std::string& key, glm::vec3 fallback) const {
  const auto o = object(key);
  if (!o) return fallback;
  return {o->real("x", fallback.x), o->real("y", fallback.y), o->real("z", fallback.z)};
}

int JsonObject::index(const std::string& key, std::size_t count, const char* of_what) const {
  const int i = integer(key, -1);
  if (has(key) && (i < 0 || static_cast<std::size_t>(i) >= count))
    fail_field(key, "is " + std::to_string(i) + ", but there are " + std::to_string(count) + " " + of_what);
  return i;
}

TextureRef JsonObject::texture(const std::string& key, std::size_t texture_count) const {
  TextureRef ref;
  const auto o = object(key);
  if (!o) return ref;
  ref.texture = o->index("index", texture_count, "textures");
  ref.uv_set = o->integer("texCoord", 0);
  ref.scale = o->real("scale", 1.0f);
  return ref;
}

}  // namespace mesen::avatar::detail
