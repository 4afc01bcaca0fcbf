// tinygltf reads the file's JSON and buffers. We give it the bytes (so the loader decides what
// is read), file callbacks that only reach files below the avatar's folder, and an image
// callback that keeps images encoded: tinygltf hands a bufferView image's pointer over without
// checking the view against its buffer, so images.cpp reads those bytes itself, checked.
#include <cstring>
#include <filesystem>
#include <fstream>

#include "file_kind.hpp"
#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

struct FileAccess {
  std::filesystem::path base_dir;  // empty: no external files at all
  std::size_t max_bytes = 0;
  std::string refused;  // the first file refused, for a clearer message than "not found"
};

// `path` is tinygltf's join of base_dir and a URI; allowed only when it stays below base_dir.
bool allowed(const FileAccess& access, const std::string& path) {
  if (access.base_dir.empty()) return false;
  const std::filesystem::path normal = std::filesystem::absolute(path).lexically_normal();
  const std::filesystem::path rel = normal.lexically_relative(access.base_dir);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

bool file_exists(const std::string& path, void* user) {
  auto& access = *static_cast<FileAccess*>(user);
  std::error_code ec;
  const bool exists = std::filesystem::is_regular_file(path, ec);
  if (!allowed(access, path)) {
    // tinygltf also looks in the working folder; only a file that is there but refused is news.
    if (exists && access.refused.empty()) access.refused = path;
    return false;
  }
  return exists;
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VARS

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto& access = *static_cast<FileAccess*>(user);
  if (!allowed(access, path)) {
    if (err) *err += "refused to read '" + path + "': outside the avatar's folder\n";
    return false;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > access.max_bytes) {
    if (err) *err += "cannot read '" + path + "'" + (ec ? "" : ": too large") + "\n";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(size);
  if (!in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) {
    if (err) *err += "cannot read '" + path + "'\n";
    return false;
  }
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the avatar loader writes no files\n";
  return false;
}

bool keep_image_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  image->as_is = true;
  if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// tinygltf's messages are lines; one line reads better in ours.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  return text;
}

bool is_glb(std::span<const std::uint8_t> bytes) { return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0; }

// The JSON chunk of a GLB as far as the bytes go (tinygltf checks the lengths properly later).
std::span<const std::uint8_t> glb_json_chunk(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 20) return {};
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return bytes.subspan(20, std::min<std::size_t>(length, bytes.size() - 20));
}

}  // namespace

tinygltf::Model parse_gltf(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::string& base_dir,
                           nlohmann::json& json) {
  if (bytes.empty()) ctx.fail("the file is empty");
  if (const auto kind = non_gltf_kind(bytes)) ctx.fail("is " + *kind + ", not a glTF or VRM file (.vrm, .glb or .gltf)");
  if (bytes.size() > 0xffffffffu) ctx.fail("the file is over 4 GiB (glTF's limit)");
  const bool glb = is_glb(bytes);
  const int depth = json_nesting_depth(glb ? glb_json_chunk(bytes) : bytes);
  if (depth > ctx.options.max_json_depth)
    ctx.fail("its JSON nests " + std::to_string(depth) + " levels deep (more than " +
             std::to_string(ctx.options.max_json_depth) + "; not a real avatar)");

  FileAccess access;
  if (!base_dir.empty()) access.base_dir = std::filesystem::absolute(base_dir).lexically_normal();
  access.max_bytes = ctx.options.max_decoded_bytes;
  tinygltf::FsCallbacks fs{&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, &access};

  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks(fs);
  gltf.SetImageLoader(&keep_image_encoded, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool ok = glb ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base_dir)
                      : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                 size, base_dir);
  if (!warn.empty()) ctx.warn("tinygltf: " + one_line(warn));
  if (!ok) {
    std::string problem = err.empty() ? "tinygltf could not read it" : one_line(err);
    if (!access.refused.empty())
      problem += base_dir.empty() ? " (it names an external file, which data in memory cannot have)"
                                  : " ('" + access.refused + "' is outside the avatar's folder)";
    else if (problem.find("File not found") != std::string::npos)
      problem += base_dir.empty() ? " (data in memory cannot name external files)"
                                  : " (the files a .gltf names must be beside it)";
    else if (glb) problem += " (truncated or damaged GLB?)";
    ctx.fail(problem);
  }
  if (!err.empty()) ctx.warn("tinygltf: " + one_line(err));
  json = check_gltf_json_types(ctx, glb ? glb_json_chunk(bytes) : bytes);
  return model;
}

}  // namespace mesen::avatar::detail
