// Data into device-local buffers and images: written in place where the memory is host visible
// (lavapipe, integrated GPUs with unified memory), else copied from a staging buffer.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/resources.hpp"

#include <cstddef>
#include <span>
#include <string>

namespace mesen::render {

// A device-local buffer holding `bytes` (at least 4 bytes long, so an empty stream still binds).
Buffer upload_buffer(Device& device, std::span<const std::byte> bytes, VkBufferUsageFlags usage,
                     const std::string& what);

// A sampled 2D image of width × height RGBA8 pixels (rows top to bottom) in `format`
// (R8G8B8A8_SRGB for colours, R8G8B8A8_UNORM for data), left in SHADER_READ_ONLY_OPTIMAL; with
// `mipmapped`, every mip level down to 1×1 (mip_chain.hpp: filtered in linear light for SRGB).
Image upload_rgba8_image(Device& device, uint32_t width_px, uint32_t height_px, const uint8_t* rgba, VkFormat format,
                         const std::string& what, bool mipmapped = false);

}  // namespace mesen::render
