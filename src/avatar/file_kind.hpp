// What a file given as an avatar really is, when it is plainly not glTF: a picture, an archive,
// audio, plain text. The loader says so ("is a PNG image, not a glTF or VRM file") instead of
// passing the bytes to the JSON parser, whose message would quote binary garbage.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace mesen::avatar::detail {

// "a PNG image", "a ZIP archive", "plain text", …; nullopt for a GLB or what may be glTF JSON.
std::optional<std::string> non_gltf_kind(std::span<const std::uint8_t> bytes);

}  // namespace mesen::avatar::detail
