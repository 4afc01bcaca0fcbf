// JsonObject: the VRM extensions' fields, read with their types checked.
#include "vrm_json.hpp"

#include <cmath>

namespace mesen::avatar::detail {

const char* json_type_name(const Json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

std::optional<int> as_integer(const Json& v) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u <= 2147483647u) return static_cast<int>(u);
    return std::nullopt;
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i >= -2147483647 && i <= 2147483647) return static_cast<int>(i);
    return std::nullopt;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 2147483647.0) return static_cast<int>(d);
  }
  return std::nullopt;
}

JsonObject::JsonObject(LoadContext& ctx, const Json& value, std::string path)
    : ctx_(&ctx), value_(&value), path_(std::move(path)) {
  if (!value.is_object()) ctx.fail(path_ + " is " + json_type_name(value) + ", expected an object");
}

std::vector<std::string> JsonObject::keys() const {
  std::vector<std::string> out;
  for (const auto& item : value_->items()) out.push_back(item.key());
  return out;
}

void JsonObject::fail_field(const std::string& key, const std::string& problem) const {
  ctx_->fail(path_ + "." + key + " " + problem);
}

std::optional<JsonObject> JsonObject::object(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return JsonObject(*ctx_, get(key), path_ + "." + key);
}

std::vector<const Json*> JsonObject::array(const std::string& key) const {
  std::vector<const Json*> out;
  if (!has(key)) return out;
  const Json& v = get(key);
  if (!v.is_array()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected an array");
  for (const Json& item : v) out.push_back(&item);
  return out;
}

double JsonObject::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_number()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail_field(key, "is not finite");
  return d;
}

int JsonObject::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  const auto i = as_integer(v);
  if (!i) fail_field(key, std::string("is ") + (v.is_number() ? "not a whole number of int range" : json_type_name(v)) + ", expected an integer");
  return *i;
}

bool JsonObject::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_boolean()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a boolean");
  return v.get<bool>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_string()) fail_field(key, std::string("is ") + json_type_name(v) + ", expected a string");
  return v.get<std::string>();
}

namespace {
template <int N>
glm::vec<N, float> read_vec(const JsonObject& o, const std::vector<const Json*>& items, const std::string& key) {
  // Fewer than N numbers is wrong; more is tolerated (some exporters write RGBA for RGB).
  if (items.size() < static_cast<std::size_t>(N))
    o.fail_field(key, "has " + std::to_string(items.size()) + " numbers, expected " + std::to_string(N));
  glm::vec<N, float> out;
  for (int i = 0; i < N; ++i) {
    const Json& v = *items[static_cast<std::size_t>(i)];
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      o.fail_field(key, "[" + std::to_string(i) + "] is " + json_type_name(v) + ", expected a finite number");
    out[i] = static_cast<float>(v.get<double>());
  }
  return out;
}
}  // namespace

glm::vec2 JsonObject::vec2(const std::string& key, glm::vec2 fallback) const {
  if (!has(key)) return fallback;
  return read_vec<2>(*this, array(key), key);
}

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
  read_texture_transform(*o, ref);
  return ref;
}

void read_texture_transform(const JsonObject& texture_info, TextureRef& ref) {
  const auto extensions = texture_info.object("extensions");
  if (!extensions) return;
  const auto t = extensions->object("KHR_texture_transform");
  if (!t) return;
  ref.offset = t->vec2("offset", ref.offset);
  ref.rotation_rad = t->real("rotation", 0.0f);
  ref.uv_scale = t->vec2("scale", ref.uv_scale);
  ref.uv_set = t->integer("texCoord", ref.uv_set);
}

}  // namespace mesen::avatar::detail
