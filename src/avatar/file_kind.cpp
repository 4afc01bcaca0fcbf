#include "file_kind.hpp"

#include <cstring>
#include <string_view>

namespace mesen::avatar::detail {
namespace {

bool starts_with(std::span<const std::uint8_t> bytes, std::string_view magic, size_t at = 0) {
  return bytes.size() >= at + magic.size() && std::memcmp(bytes.data() + at, magic.data(), magic.size()) == 0;
}

}  // namespace

std::optional<std::string> non_gltf_kind(std::span<const std::uint8_t> bytes) {
  if (starts_with(bytes, "glTF")) return std::nullopt;
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n")) return "a PNG image";
  if (starts_with(bytes, "\xff\xd8\xff")) return "a JPEG image";
  if (starts_with(bytes, "GIF8")) return "a GIF image";
  if (starts_with(bytes, "RIFF") && starts_with(bytes, "WEBP", 8)) return "a WebP image";
  if (starts_with(bytes, "RIFF") && starts_with(bytes, "WAVE", 8)) return "a WAV recording";
  if (starts_with(bytes, "fLaC")) return "a FLAC recording";
  if (starts_with(bytes, "PK\x03\x04") || starts_with(bytes, "PK\x05\x06")) return "a ZIP archive";
  if (starts_with(bytes, "%PDF")) return "a PDF document";
  if (starts_with(bytes, "\x7f" "ELF")) return "a program (ELF)";
  if (starts_with(bytes, "\x1f\x8b")) return "a gzip archive";
  // glTF JSON opens with '{' (after a UTF-8 byte-order mark and white space, perhaps).
  size_t i = starts_with(bytes, "\xef\xbb\xbf") ? 3 : 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
  if (i == bytes.size() || bytes[i] == '{') return std::nullopt;  // empty, or maybe glTF: the parser says
  for (size_t k = i; k < bytes.size() && k < i + 512; ++k)
    if (bytes[k] < 0x09 || (bytes[k] > 0x0d && bytes[k] < 0x20)) return "a binary file of an unknown kind";
  return "plain text";
}

}  // namespace mesen::avatar::detail
