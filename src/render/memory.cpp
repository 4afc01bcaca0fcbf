// Blocks per memory type with a BlockSpace each; a request larger than a block gets a block of
// its own size.
#include "mesen/render/memory.hpp"

#include "mesen/render/vk_check.hpp"

#include <algorithm>
#include <stdexcept>

namespace mesen::render {

Allocation::~Allocation() { reset(); }

Allocation::Allocation(Allocation&& other) noexcept { *this = std::move(other); }

Allocation& Allocation::operator=(Allocation&& other) noexcept {
  if (this != &other) {
    reset();
    owner_ = std::exchange(other.owner_, nullptr);
    type_index_ = other.type_index_;
    block_index_ = other.block_index_;
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    offset_ = other.offset_;
    size_ = other.size_;
    mapped_ = std::exchange(other.mapped_, nullptr);
    coherent_ = other.coherent_;
  }
  return *this;
}

void Allocation::reset() {
  if (owner_ != nullptr) owner_->release(type_index_, block_index_, offset_, size_);
  owner_ = nullptr;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

MemoryAllocator::MemoryAllocator(VkDevice device, VkPhysicalDevice physical_device, VkDeviceSize block_bytes)
    : device_(device), block_bytes_(block_bytes) {
  vkGetPhysicalDeviceMemoryProperties(physical_device, &memory_properties_);
  VkPhysicalDeviceProperties properties{};
  vkGetPhysicalDeviceProperties(physical_device, &properties);
  granularity_ = std::max<VkDeviceSize>(1, properties.limits.bufferImageGranularity);
  blocks_.resize(memory_properties_.memoryTypeCount);
}

MemoryAllocator::~MemoryAllocator() = default;

int MemoryAllocator::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) != 0 && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags)
      return static_cast<int>(i);
  return -1;
}

size_t MemoryAllocator::block_count() const {
  size_t n = 0;
  for (const auto& type_blocks : blocks_) n += type_blocks.size();
  return n;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                                     VkMemoryPropertyFlags preferred, const std::string& what) {
  int type = find_memory_type(requirements.memoryTypeBits, required | preferred);
  if (type < 0) type = find_memory_type(requirements.memoryTypeBits, required);
  if (type < 0)
    throw std::runtime_error(what + ": the device has no memory type with property flags 0x" +
                             std::to_string(required) + " that this resource may use");
  const auto type_index = static_cast<uint32_t>(type);
  const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[type_index].propertyFlags;
  const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
  auto& type_blocks = blocks_[type_index];

  std::optional<uint64_t> offset;
  size_t block_index = 0;
  for (; block_index < type_blocks.size(); ++block_index)
    if ((offset = type_blocks[block_index]->space.allocate(requirements.size, alignment))) break;
  if (!offset) {
    const VkDeviceSize bytes = std::max(block_bytes_, align_up(requirements.size, alignment));
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = bytes;
    info.memoryTypeIndex = type_index;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    vk_check(vkAllocateMemory(device_, &info, nullptr, &memory), ("vkAllocateMemory (" + what + ")").c_str());
    auto block = std::make_unique<Block>(Block{UniqueDeviceMemory(device_, memory), BlockSpace(bytes), nullptr});
    if ((flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0)
      vk_check(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &block->mapped), ("vkMapMemory (" + what + ")").c_str());
    offset = block->space.allocate(requirements.size, alignment);
    type_blocks.push_back(std::move(block));
    block_index = type_blocks.size() - 1;
  }

  Allocation a;
  Block& block = *type_blocks[block_index];
  a.owner_ = this;
  a.type_index_ = type_index;
  a.block_index_ = block_index;
  a.memory_ = block.memory.get();
  a.offset_ = *offset;
  a.size_ = requirements.size;
  a.mapped_ = block.mapped != nullptr ? static_cast<char*>(block.mapped) + *offset : nullptr;
  a.coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  return a;
}

void MemoryAllocator::release(uint32_t type_index, size_t block_index, VkDeviceSize offset, VkDeviceSize size) {
  // Empty blocks stay for the next request: scenes come and go at similar sizes.
  blocks_[type_index][block_index]->space.release(offset, size);
}

}  // namespace mesen::render
