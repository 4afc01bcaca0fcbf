// The types of the core glTF 2.0 JSON properties (glTF 2.0 §5, the JSON schema), checked
// before conversion: tinygltf skips a property of the wrong type silently (a mesh whose
// "primitives" is an object loads with none), which would turn a damaged file into a wrong
// avatar. Unknown properties, extras and the extensions' insides are left alone (the VRM
// extensions are checked where they are read, vrm_json.hpp).
#include <map>

#include <nlohmann/json.hpp>

#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

using json = nlohmann::json;

enum class Kind { string, number, uint, boolean, strings, uints, numbers, object_of, array_of, uint_map };

struct Field {
  const char* key;
  Kind kind;
  const char* schema = nullptr;  // for object_of / array_of
};

using Schema = std::vector<Field>;

const std::map<std::string, Schema, std::less<>>& schemas() {
  static const std::map<std::string, Schema, std::less<>> s = {
      {"root",
       {{"asset", Kind::object_of, "asset"}, {"scene", Kind::uint}, {"extensionsUsed", Kind::strings}, {"extensionsRequired", Kind::strings},
        {"accessors", Kind::array_of, "accessor"}, {"bufferViews", Kind::array_of, "bufferView"},
        {"buffers", Kind::array_of, "buffer"}, {"images", Kind::array_of, "image"},
        {"materials", Kind::array_of, "material"}, {"meshes", Kind::array_of, "mesh"},
        {"nodes", Kind::array_of, "node"}, {"samplers", Kind::array_of, "sampler"},
        {"scenes", Kind::array_of, "scene"}, {"skins", Kind::array_of, "skin"},
        {"textures", Kind::array_of, "texture"}, {"animations", Kind::array_of, "named"},
        {"cameras", Kind::array_of, "named"}}},
      {"asset", {{"version", Kind::string}, {"minVersion", Kind::string}, {"generator", Kind::string}, {"copyright", Kind::string}}},
      {"named", {{"name", Kind::string}}},
      {"accessor",
       {{"name", Kind::string}, {"bufferView", Kind::uint}, {"byteOffset", Kind::uint}, {"componentType", Kind::uint},
        {"normalized", Kind::boolean}, {"count", Kind::uint}, {"type", Kind::string}, {"max", Kind::numbers},
        {"min", Kind::numbers}, {"sparse", Kind::object_of, "sparse"}}},
      {"sparse", {{"count", Kind::uint}, {"indices", Kind::object_of, "sparseIndices"}, {"values", Kind::object_of, "sparseValues"}}},
      {"sparseIndices", {{"bufferView", Kind::uint}, {"byteOffset", Kind::uint}, {"componentType", Kind::uint}}},
      {"sparseValues", {{"bufferView", Kind::uint}, {"byteOffset", Kind::uint}}},
      {"bufferView",
       {{"name", Kind::string}, {"buffer", Kind::uint}, {"byteOffset", Kind::uint}, {"byteLength", Kind::uint},
        {"byteStride", Kind::uint}, {"target", Kind::uint}}},
      {"buffer", {{"name", Kind::string}, {"uri", Kind::string}, {"byteLength", Kind::uint}}},
      {"image", {{"name", Kind::string}, {"uri", Kind::string}, {"mimeType", Kind::string}, {"bufferView", Kind::uint}}},
      {"textureInfo", {{"index", Kind::uint}, {"texCoord", Kind::uint}, {"scale", Kind::number}, {"strength", Kind::number}}},
      {"pbr",
       {{"baseColorFactor", Kind::numbers}, {"baseColorTexture", Kind::object_of, "textureInfo"},
        {"metallicFactor", Kind::number}, {"roughnessFactor", Kind::number},
        {"metallicRoughnessTexture", Kind::object_of, "textureInfo"}}},
      {"material",
       {{"name", Kind::string}, {"pbrMetallicRoughness", Kind::object_of, "pbr"},
        {"normalTexture", Kind::object_of, "textureInfo"}, {"occlusionTexture", Kind::object_of, "textureInfo"},
        {"emissiveTexture", Kind::object_of, "textureInfo"}, {"emissiveFactor", Kind::numbers},
        {"alphaMode", Kind::string}, {"alphaCutoff", Kind::number}, {"doubleSided", Kind::boolean}}},
      {"mesh", {{"name", Kind::string}, {"primitives", Kind::array_of, "primitive"}, {"weights", Kind::numbers}}},
      {"primitive",
       {{"attributes", Kind::uint_map}, {"indices", Kind::uint}, {"material", Kind::uint}, {"mode", Kind::uint},
        {"targets", Kind::array_of, "target"}}},
      {"target", {}},  // checked as a map of uints below
      {"node",
       {{"name", Kind::string}, {"camera", Kind::uint}, {"children", Kind::uints}, {"skin", Kind::uint},
        {"matrix", Kind::numbers}, {"mesh", Kind::uint}, {"rotation", Kind::numbers}, {"scale", Kind::numbers},
        {"translation", Kind::numbers}, {"weights", Kind::numbers}}},
      {"sampler",
       {{"name", Kind::string}, {"magFilter", Kind::uint}, {"minFilter", Kind::uint}, {"wrapS", Kind::uint}, {"wrapT", Kind::uint}}},
      {"scene", {{"name", Kind::string}, {"nodes", Kind::uints}}},
      {"skin", {{"name", Kind::string}, {"inverseBindMatrices", Kind::uint}, {"skeleton", Kind::uint}, {"joints", Kind::uints}}},
      {"texture", {{"name", Kind::string}, {"sampler", Kind::uint}, {"source", Kind::uint}}},
  };
  return s;
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return v.is_number_unsigned() || v.get<double>() >= 0 ? "a number" : "a negative number";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    default: return "null";
  }
}

bool is_uint(const json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
}

void check_object(LoadContext& ctx, const json& v, const std::string& schema, const std::string& path);

void check_uint_map(LoadContext& ctx, const json& v, const std::string& path) {
  if (!v.is_object()) ctx.fail("glTF JSON: " + path + " is " + type_name(v) + ", expected an object");
  for (const auto& [key, value] : v.items())
    if (!is_uint(value)) ctx.fail("glTF JSON: " + path + "." + key + " is " + type_name(value) + ", expected an index");
}

void check_field(LoadContext& ctx, const json& v, const Field& f, const std::string& path) {
  auto wrong = [&](const char* expected) {
    ctx.fail("glTF JSON: " + path + " is " + type_name(v) + ", expected " + expected);
  };
  switch (f.kind) {
    case Kind::string: if (!v.is_string()) wrong("a string"); break;
    case Kind::number: if (!v.is_number()) wrong("a number"); break;
    case Kind::uint: if (!is_uint(v)) wrong("an index (a whole number ≥ 0)"); break;
    case Kind::boolean: if (!v.is_boolean()) wrong("a boolean"); break;
    case Kind::strings:
      if (!v.is_array()) wrong("an array of strings");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!v[i].is_string()) ctx.fail("glTF JSON: " + path + "[" + std::to_string(i) + "] is " + type_name(v[i]) + ", expected a string");
      break;
    case Kind::uints:
      if (!v.is_array()) wrong("an array of indices");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!is_uint(v[i])) ctx.fail("glTF JSON: " + path + "[" + std::to_string(i) + "] is " + type_name(v[i]) + ", expected an index");
      break;
    case Kind::numbers:
      if (!v.is_array()) wrong("an array of numbers");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!v[i].is_number()) ctx.fail("glTF JSON: " + path + "[" + std::to_string(i) + "] is " + type_name(v[i]) + ", expected a number");
      break;
    case Kind::object_of: check_object(ctx, v, f.schema, path); break;
    case Kind::array_of:
      if (!v.is_array()) wrong("an array");
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string item = path + "[" + std::to_string(i) + "]";
        if (std::string_view(f.schema) == "target") check_uint_map(ctx, v[i], item);
        else check_object(ctx, v[i], f.schema, item);
      }
      break;
    case Kind::uint_map: check_uint_map(ctx, v, path); break;
  }
}

void check_object(LoadContext& ctx, const json& v, const std::string& schema, const std::string& path) {
  if (!v.is_object()) ctx.fail("glTF JSON: " + path + " is " + type_name(v) + ", expected an object");
  for (const Field& f : schemas().at(schema)) {
    const auto it = v.find(f.key);
    if (it != v.end()) check_field(ctx, *it, f, path.empty() ? f.key : path + "." + f.key);
  }
  if (const auto ext = v.find("extensions"); ext != v.end()) {
    const std::string ext_path = path.empty() ? "extensions" : path + ".extensions";
    if (!ext->is_object()) ctx.fail("glTF JSON: " + ext_path + " is " + type_name(*ext) + ", expected an object");
    for (const auto& [name, value] : ext->items())
      if (!value.is_object())
        ctx.fail("glTF JSON: " + ext_path + "." + name + " is " + type_name(value) + ", expected an object");
  }
}

}  // namespace

json check_gltf_json_types(LoadContext& ctx, std::span<const std::uint8_t> json_text) {
  json doc = json::parse(json_text.begin(), json_text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) ctx.fail("its JSON cannot be parsed");
  check_object(ctx, doc, "root", "");
  return doc;
}

}  // namespace mesen::avatar::detail
