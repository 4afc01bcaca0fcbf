// The free space of one memory block: first-fit sub-allocation with alignment from a free list
// that merges neighbours on release. Pure offset arithmetic (no Vulkan calls), so it is tested
// without a GPU; MemoryAllocator puts one over each VkDeviceMemory block.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

namespace mesen::render {

class BlockSpace {
 public:
  explicit BlockSpace(uint64_t size_bytes);

  // Offset of a free range of size_bytes starting at a multiple of alignment (a power of two),
  // or nothing when no free range is large enough.
  std::optional<uint64_t> allocate(uint64_t size_bytes, uint64_t alignment);
  // Returns a range allocate() handed out; the caller passes the same offset and size.
  void release(uint64_t offset, uint64_t size_bytes);

  uint64_t size_bytes() const { return size_bytes_; }
  uint64_t free_bytes() const { return free_bytes_; }
  size_t free_range_count() const { return free_.size(); }
  bool empty() const { return free_bytes_ == size_bytes_; }

 private:
  uint64_t size_bytes_;
  uint64_t free_bytes_;
  std::map<uint64_t, uint64_t> free_;  // offset → size of each free range, none touching another
};

// x rounded up to a multiple of alignment (a power of two).
constexpr uint64_t align_up(uint64_t x, uint64_t alignment) { return (x + alignment - 1) & ~(alignment - 1); }

}  // namespace mesen::render
