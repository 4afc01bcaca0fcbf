// Loading an avatar: glTF 2.0 (.gltf, .glb) and VRM 0.x / 1.0 (.vrm), read by tinygltf, then
// checked against everything the renderer and the pose code will index, and normalised to VRM
// 1.0 conventions (model.hpp). A bad file gives an AvatarError naming the file and the problem.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

// "avatar file 'host.vrm': accessor 12 reads past the end of buffer 0 (truncated file?)"
class AvatarError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadOptions {
  bool decode_images = true;  // false: keep images encoded only (faster, for avatar-info)
  // Files that would need more than this much memory once decoded are refused, before
  // allocating it (accessors can be read many times by many primitives).
  std::size_t max_decoded_bytes = std::size_t{2} << 30;
  int max_image_side_px = 16384;
  int max_json_depth = 128;  // deeper JSON is refused before parsing (tinygltf recurses)
  // For a plain glTF file: bones by this map instead of by common rig names.
  std::optional<HumanoidMapping> humanoid_mapping;
};

// Reads `path` and the files it names beside it (a .gltf's .bin and images; only below its
// folder). Throws AvatarError.
AvatarModel load_avatar(const std::string& path, const LoadOptions& options = {});

// The same from bytes in memory (GLB or glTF JSON); external files are refused. `source` names
// the data in messages.
AvatarModel load_avatar_from_memory(std::span<const std::uint8_t> bytes, const std::string& source,
                                    const LoadOptions& options = {});

}  // namespace mesen::avatar
