// load_avatar: the steps in order (steps.hpp), then the VRM extension or, for plain glTF, the
// humanoid by bone names. Whatever goes wrong inside becomes an AvatarError naming the file.
#include <filesystem>
#include <fstream>
#include <set>

#include "steps.hpp"

namespace mesen::avatar {
namespace {

void check_required_extensions(detail::LoadContext& ctx, const tinygltf::Model& in) {
  // Extensions that change how data must be read; the rest (VRMC_*, KHR_texture_transform, …)
  // may be ignored without misreading anything.
  static const std::set<std::string> kUnderstood = {"KHR_materials_unlit", "KHR_mesh_quantization",
                                                    "KHR_texture_transform", "KHR_materials_emissive_strength"};
  for (const std::string& ext : in.extensionsRequired)
    if (!kUnderstood.count(ext)) ctx.fail("it requires glTF extension " + ext + ", which mesen does not read");
}

AvatarModel convert(std::span<const std::uint8_t> bytes, const std::string& source, const std::string& base_dir,
                    const LoadOptions& options) {
  detail::LoadContext ctx{source, options, {}, 0};
  nlohmann::json json;
  const tinygltf::Model in = detail::parse_gltf(ctx, bytes, base_dir, json);
  check_required_extensions(ctx, in);
  AvatarModel out;
  out.source = source;
  detail::convert_nodes(ctx, in, out);
  detail::convert_textures(ctx, in, out);
  detail::convert_materials(ctx, in, json, out);
  detail::convert_meshes(ctx, in, out);
  detail::convert_skins(ctx, in, out);
  const auto ext = json.find("extensions");  // an object, if there (gltf_schema.cpp)
  if (ext != json.end() && ext->contains("VRMC_vrm")) {
    detail::convert_vrm1(ctx, (*ext)["VRMC_vrm"], out);
  } else if (ext != json.end() && ext->contains("VRM")) {
    detail::convert_vrm0(ctx, (*ext)["VRM"], out);
  } else {
    out.format = AvatarFormat::gltf;
    out.meta.name = in.asset.generator;
    detail::map_humanoid_by_names(ctx, out);
  }
  out.warnings = std::move(ctx.warnings);
  return out;
}

// Built with += rather than a chain of + (GCC 12 warns falsely about the chain: -Wrestrict).
AvatarError file_error(const std::string& source, const std::string& problem) {
  std::string message = "avatar file '";
  message += source;
  message += "': ";
  message += problem;
  return AvatarError(message);
}

template <class F>
AvatarModel guarded(const std::string& source, F&& f) {
  try {
    return f();
  } catch (const AvatarError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw file_error(source, "out of memory reading it (absurd counts?)");
  } catch (const std::exception& e) {  // from tinygltf or the standard library: still name the file
    throw file_error(source, e.what());
  }
}

}  // namespace

AvatarModel load_avatar(const std::string& path, const LoadOptions& options) {
  return guarded(path, [&] {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw file_error(path, "is a folder");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw file_error(path, "cannot open it (missing or unreadable)");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw file_error(path, "cannot read its size");
    if (size > options.max_decoded_bytes) throw file_error(path, "too large");
    std::vector<std::uint8_t> bytes(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
      throw file_error(path, "cannot read it");
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    const std::string base_dir = parent.empty() ? std::string(1, '.') : parent.string();
    return convert(bytes, path, base_dir, options);
  });
}

AvatarModel load_avatar_from_memory(std::span<const std::uint8_t> bytes, const std::string& source,
                                    const LoadOptions& options) {
  return guarded(source, [&] { return convert(bytes, source, "", options); });
}

}  // namespace mesen::avatar
