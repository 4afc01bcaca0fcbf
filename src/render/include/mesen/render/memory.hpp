// Device memory in big blocks per memory type, sub-allocated for buffers and images (bookworm has
// no VMA, and drivers limit the number of vkAllocateMemory calls: maxMemoryAllocationCount can be
// as low as 4096). Host-visible blocks stay mapped for their lifetime.
#pragma once

#include "mesen/render/block_space.hpp"
#include "mesen/render/handles.hpp"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

namespace mesen::render {

class MemoryAllocator;

// A range of one block; goes back to its allocator when destroyed. Move-only.
class Allocation {
 public:
  Allocation() = default;
  ~Allocation();
  Allocation(Allocation&& other) noexcept;
  Allocation& operator=(Allocation&& other) noexcept;
  Allocation(const Allocation&) = delete;
  Allocation& operator=(const Allocation&) = delete;

  VkDeviceMemory memory() const { return memory_; }
  VkDeviceSize offset() const { return offset_; }
  VkDeviceSize size() const { return size_; }
  // This range's bytes in host memory, or nullptr when the memory type is not host visible.
  void* mapped() const { return mapped_; }
  bool host_coherent() const { return coherent_; }

 private:
  friend class MemoryAllocator;
  void reset();

  MemoryAllocator* owner_ = nullptr;
  uint32_t type_index_ = 0;
  size_t block_index_ = 0;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize offset_ = 0;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = false;
};

class MemoryAllocator {
 public:
  static constexpr VkDeviceSize default_block_bytes = 64ull << 20;

  MemoryAllocator(VkDevice device, VkPhysicalDevice physical_device, VkDeviceSize block_bytes = default_block_bytes);
  // Every Allocation must be gone by now (declare the allocator before what uses it).
  ~MemoryAllocator();
  MemoryAllocator(const MemoryAllocator&) = delete;
  MemoryAllocator& operator=(const MemoryAllocator&) = delete;

  // Memory for `requirements` in a type with all of `required` (and all of `preferred` where
  // one has them). `what` names the resource in errors ("depth target 640×480").
  Allocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                      VkMemoryPropertyFlags preferred, const std::string& what);

  size_t block_count() const;
  // Index of the first memory type allowed by type_bits that has all of flags, or -1.
  int find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

 private:
  friend class Allocation;
  struct Block {
    UniqueDeviceMemory memory;
    BlockSpace space;
    void* mapped = nullptr;
  };
  void release(uint32_t type_index, size_t block_index, VkDeviceSize offset, VkDeviceSize size);

  VkDevice device_;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  VkDeviceSize block_bytes_;
  // Buffers and optimal-tiling images may share a block only this far apart (spec 12.7,
  // bufferImageGranularity); every range is aligned to it, which costs little with big ranges.
  VkDeviceSize granularity_ = 1;
  std::vector<std::vector<std::unique_ptr<Block>>> blocks_;  // [memory type][block]
};

}  // namespace mesen::render
