// Material textures, samplers and descriptor sets (gpu_avatar_materials.hpp). Every texture
// image has its full mip chain (made on the CPU, mip_chain.hpp); a sampler uses it as glTF's
// minification filter says, trilinear when the file says nothing.
#include "gpu_avatar_materials.hpp"

#include "mesen/render/vk_check.hpp"
#include "upload.hpp"

#include <array>
#include <map>
#include <optional>

namespace mesen::render {

VkFilter filter_from_gltf(int code) {
  switch (code) {
    case 9728:  // NEAREST
    case 9984:  // NEAREST_MIPMAP_NEAREST
    case 9986:  // NEAREST_MIPMAP_LINEAR
      return VK_FILTER_NEAREST;
    default:  // LINEAR and its mip-mapped forms, or unset
      return VK_FILTER_LINEAR;
  }
}

std::optional<VkSamplerMipmapMode> mipmap_mode_from_gltf(int code) {
  switch (code) {
    case 9728:  // NEAREST
    case 9729:  // LINEAR
      return std::nullopt;
    case 9984:  // NEAREST_MIPMAP_NEAREST
    case 9985:  // LINEAR_MIPMAP_NEAREST
      return VK_SAMPLER_MIPMAP_MODE_NEAREST;
    default:  // NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR, or unset (the renderer's choice)
      return VK_SAMPLER_MIPMAP_MODE_LINEAR;
  }
}

VkSamplerAddressMode address_mode_from_gltf(int code) {
  switch (code) {
    case 33071:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case 33648:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:  // 10497 REPEAT, glTF's default
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}

namespace {

UniqueSampler make_sampler(Device& device, const avatar::Texture* texture, const std::string& what) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = texture ? filter_from_gltf(texture->mag_filter) : VK_FILTER_LINEAR;
  info.minFilter = texture ? filter_from_gltf(texture->min_filter) : VK_FILTER_LINEAR;
  const std::optional<VkSamplerMipmapMode> mip = mipmap_mode_from_gltf(texture ? texture->min_filter : -1);
  info.mipmapMode = mip.value_or(VK_SAMPLER_MIPMAP_MODE_NEAREST);
  info.addressModeU = texture ? address_mode_from_gltf(texture->wrap_s) : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.addressModeV = texture ? address_mode_from_gltf(texture->wrap_t) : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.maxLod = mip ? VK_LOD_CLAMP_NONE : 0.0f;  // no mip filter: level 0 only
  VkSampler sampler = VK_NULL_HANDLE;
  vk_check(vkCreateSampler(device.device(), &info, nullptr, &sampler), ("vkCreateSampler (" + what + ")").c_str());
  return UniqueSampler(device.device(), sampler);
}

// The texture slots of AvatarPipeline's material set, and whether each holds colour (sRGB).
struct Slot {
  avatar::TextureRef ref;
  bool srgb;
};
std::array<Slot, AvatarPipeline::material_texture_count> slots_of(const avatar::Material& m) {
  return {Slot{m.base_color_texture, true},
          Slot{m.mtoon ? m.mtoon->shade_multiply_texture : avatar::TextureRef{}, true},
          Slot{m.metallic_roughness_texture, false}, Slot{m.emissive_texture, true}, Slot{m.normal_texture, false}};
}

}  // namespace

void bind_materials(Device& device, const AvatarPipeline& pipeline, const avatar::AvatarModel& model, GpuAvatar& gpu,
                    const std::string& name) {
  const uint8_t white[4] = {255, 255, 255, 255};
  gpu.white = upload_rgba8_image(device, 1, 1, white, VK_FORMAT_R8G8B8A8_UNORM, name + " white texture");
  for (size_t t = 0; t < model.textures.size(); ++t)
    gpu.samplers.push_back(make_sampler(device, &model.textures[t], name + " texture " + std::to_string(t)));
  gpu.samplers.push_back(make_sampler(device, nullptr, name + " default sampler"));
  const VkSampler default_sampler = gpu.samplers.back().get();

  // Each (image, sRGB or not) the materials use becomes one Vulkan image.
  std::map<std::pair<int, bool>, size_t> image_of;
  std::vector<std::array<GpuTexture, AvatarPipeline::material_texture_count>> bound(model.materials.size() + 1);
  gpu.images.reserve(model.images.size() * 2);  // pointers into it are kept below
  for (size_t m = 0; m < model.materials.size(); ++m) {
    const auto slots = slots_of(model.materials[m]);
    for (size_t s = 0; s < slots.size(); ++s) {
      GpuTexture& out = bound[m][s];
      out = {&gpu.white, default_sampler};
      const int t = slots[s].ref.texture;
      if (t < 0) continue;
      const int i = model.textures[static_cast<size_t>(t)].image;
      if (i < 0 || model.images[static_cast<size_t>(i)].rgba8.empty()) continue;  // not decoded: white
      const auto key = std::make_pair(i, slots[s].srgb);
      auto it = image_of.find(key);
      if (it == image_of.end()) {
        const avatar::Image& image = model.images[static_cast<size_t>(i)];
        gpu.images.push_back(upload_rgba8_image(
            device, static_cast<uint32_t>(image.width), static_cast<uint32_t>(image.height), image.rgba8.data(),
            slots[s].srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
            name + " image " + std::to_string(i), /*mipmapped=*/true));
        it = image_of.emplace(key, gpu.images.size() - 1).first;
      }
      out = {&gpu.images[it->second], gpu.samplers[static_cast<size_t>(t)].get()};
    }
  }
  bound.back().fill({&gpu.white, default_sampler});  // glTF's default material: no textures

  // The slots in MaterialFeature's order (slots_of: base, shade multiply, metallic-roughness,
  // emissive, normal), each set where a real image is bound.
  gpu.material_features.assign(bound.size(), 0u);
  for (size_t m = 0; m < model.materials.size(); ++m) {
    uint32_t& features = gpu.material_features[m];
    for (size_t s = 0; s < AvatarPipeline::material_texture_count; ++s)
      if (bound[m][s].image != &gpu.white) features |= 1u << s;
    const avatar::Material& material = model.materials[m];
    if (material.alpha_mode == avatar::AlphaMode::mask) features |= MaterialFeature::alpha_masked;
    if (material.unlit) features |= MaterialFeature::unlit;
  }

  // Sets: one per material (and the default), the avatar's, and one per drawn primitive.
  std::vector<GpuPrimitive*> drawn;
  for (std::vector<GpuPrimitive>& prims : gpu.meshes)
    for (GpuPrimitive& prim : prims)
      if (prim.index_count > 0) drawn.push_back(&prim);
  const auto set_count = static_cast<uint32_t>(bound.size() + 1 + drawn.size());
  const VkDescriptorPoolSize sizes[2] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, static_cast<uint32_t>(1 + drawn.size())},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, static_cast<uint32_t>(bound.size()) * AvatarPipeline::material_texture_count}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = set_count;
  pool_info.poolSizeCount = 2;
  pool_info.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorPool(device.device(), &pool_info, nullptr, &pool),
           ("vkCreateDescriptorPool (" + name + ")").c_str());
  gpu.pool = UniqueDescriptorPool(device.device(), pool);

  std::vector<VkDescriptorSetLayout> layouts(bound.size(), pipeline.material_set_layout());
  layouts.push_back(pipeline.avatar_set_layout());
  layouts.insert(layouts.end(), drawn.size(), pipeline.primitive_set_layout());
  std::vector<VkDescriptorSet> sets(layouts.size());
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = set_count;
  alloc.pSetLayouts = layouts.data();
  vk_check(vkAllocateDescriptorSets(device.device(), &alloc, sets.data()),
           ("vkAllocateDescriptorSets (" + name + ")").c_str());
  gpu.material_sets.assign(sets.begin(), sets.begin() + std::ptrdiff_t(bound.size()));
  gpu.avatar_set = sets[bound.size()];
  for (size_t i = 0; i < drawn.size(); ++i) drawn[i]->streams_set = sets[bound.size() + 1 + i];

  std::vector<VkDescriptorImageInfo> images;
  images.reserve(bound.size() * AvatarPipeline::material_texture_count);
  std::vector<VkWriteDescriptorSet> writes;
  for (size_t m = 0; m < bound.size(); ++m)
    for (uint32_t s = 0; s < AvatarPipeline::material_texture_count; ++s) {
      images.push_back({bound[m][s].sampler, bound[m][s].image->view.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
      VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = gpu.material_sets[m];
      w.dstBinding = s;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.pImageInfo = &images.back();
      writes.push_back(w);
    }
  std::vector<VkDescriptorBufferInfo> buffers;
  buffers.reserve(1 + drawn.size());  // pointers into it are kept below
  buffers.push_back({gpu.morph_deltas.get(), 0, VK_WHOLE_SIZE});
  for (const GpuPrimitive* prim : drawn) buffers.push_back({prim->buffer.get(), 0, VK_WHOLE_SIZE});
  for (size_t b = 0; b < buffers.size(); ++b) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = b == 0 ? gpu.avatar_set : drawn[b - 1]->streams_set;
    w.dstBinding = 0;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &buffers[b];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(device.device(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace mesen::render
