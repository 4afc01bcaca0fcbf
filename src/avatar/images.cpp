// Textures, samplers and images. Images keep their encoded bytes (a renderer may upload them
// compressed later) and, when asked, RGBA8 decoded by stb_image. A broken image is a warning:
// the avatar still loads and that texture draws white.
#include <climits>

#include <stb_image.h>

#include "accessors.hpp"
#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

void decode(LoadContext& ctx, Image& image, const std::string& what) {
  if (image.encoded.empty()) return;
  if (image.encoded.size() > INT_MAX) {
    ctx.warn(what + " is too large to decode");
    return;
  }
  const auto size = static_cast<int>(image.encoded.size());
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(image.encoded.data(), size, &w, &h, &channels)) {
    ctx.warn(what + " cannot be decoded (" + (stbi_failure_reason() ? stbi_failure_reason() : "unknown format") +
             "); it draws white");
    return;
  }
  const int max_side = ctx.options.max_image_side_px;
  if (w <= 0 || h <= 0 || w > max_side || h > max_side) {
    ctx.warn(what + " is " + std::to_string(w) + "x" + std::to_string(h) + " pixels (more than " +
             std::to_string(max_side) + " a side); it draws white");
    return;
  }
  ctx.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, what);
  stbi_uc* pixels = stbi_load_from_memory(image.encoded.data(), size, &w, &h, &channels, 4);
  if (pixels == nullptr) {
    ctx.warn(what + " cannot be decoded (" + (stbi_failure_reason() ? stbi_failure_reason() : "damaged") +
             "); it draws white");
    return;
  }
  image.width = w;
  image.height = h;
  image.rgba8.assign(pixels, pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(pixels);
}

}  // namespace

void convert_textures(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out) {
  out.images.resize(in.images.size());
  for (std::size_t i = 0; i < in.images.size(); ++i) {
    const tinygltf::Image& src = in.images[i];
    Image& image = out.images[i];
    const std::string what = "image " + std::to_string(i) + (src.name.empty() ? "" : " '" + src.name + "'");
    image.name = src.name;
    image.mime_type = src.mimeType;
    if (src.bufferView >= 0) image.encoded = buffer_view_bytes(ctx, in, src.bufferView, what);
    else image.encoded = src.image;  // from its URI, kept by gltf_file.cpp's image callback
    if (image.encoded.empty()) {
      ctx.warn(what + (src.uri.empty() ? " has no data" : " ('" + src.uri + "') could not be read") + "; it draws white");
      continue;
    }
    if (ctx.options.decode_images) decode(ctx, image, what);
  }

  out.textures.resize(in.textures.size());
  for (std::size_t i = 0; i < in.textures.size(); ++i) {
    const tinygltf::Texture& src = in.textures[i];
    Texture& tex = out.textures[i];
    const std::string what = "texture " + std::to_string(i);
    if (src.source < -1 || src.source >= static_cast<int>(in.images.size()))
      ctx.fail(what + " names image " + std::to_string(src.source) + ", which does not exist");
    tex.image = src.source;
    if (src.sampler >= 0) {
      if (static_cast<std::size_t>(src.sampler) >= in.samplers.size())
        ctx.fail(what + " names sampler " + std::to_string(src.sampler) + ", which does not exist");
      const tinygltf::Sampler& s = in.samplers[static_cast<std::size_t>(src.sampler)];
      tex.mag_filter = s.magFilter;
      tex.min_filter = s.minFilter;
      tex.wrap_s = s.wrapS;
      tex.wrap_t = s.wrapT;
    }
  }
}

}  // namespace mesen::avatar::detail
