// First-fit over a free list kept sorted by offset; release merges with both neighbours so the
// list never holds two touching ranges.
#include "mesen/render/block_space.hpp"

#include <stdexcept>
#include <string>

namespace mesen::render {

BlockSpace::BlockSpace(uint64_t size_bytes) : size_bytes_(size_bytes), free_bytes_(size_bytes) {
  if (size_bytes > 0) free_.emplace(0, size_bytes);
}

std::optional<uint64_t> BlockSpace::allocate(uint64_t size_bytes, uint64_t alignment) {
  if (alignment == 0 || (alignment & (alignment - 1)) != 0)
    throw std::invalid_argument("BlockSpace::allocate: alignment " + std::to_string(alignment) +
                                " is not a power of two");
  if (size_bytes == 0) size_bytes = 1;  // Vulkan sizes are never 0; keep offsets distinct anyway
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    const uint64_t range_begin = it->first;
    const uint64_t range_end = it->first + it->second;
    const uint64_t offset = align_up(range_begin, alignment);
    if (offset < range_begin || offset + size_bytes > range_end || offset + size_bytes < offset) continue;
    free_.erase(it);
    if (offset > range_begin) free_.emplace(range_begin, offset - range_begin);  // alignment gap
    if (offset + size_bytes < range_end) free_.emplace(offset + size_bytes, range_end - offset - size_bytes);
    free_bytes_ -= size_bytes;
    return offset;
  }
  return std::nullopt;
}

void BlockSpace::release(uint64_t offset, uint64_t size_bytes) {
  if (size_bytes == 0) size_bytes = 1;
  if (offset + size_bytes > size_bytes_)
    throw std::invalid_argument("BlockSpace::release: range " + std::to_string(offset) + "+" +
                                std::to_string(size_bytes) + " lies outside the block");
  uint64_t begin = offset;
  uint64_t end = offset + size_bytes;
  auto next = free_.lower_bound(offset);
  if (next != free_.end() && next->first < end)
    throw std::invalid_argument("BlockSpace::release: range at " + std::to_string(offset) + " is already free");
  if (next != free_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second > begin)
      throw std::invalid_argument("BlockSpace::release: range at " + std::to_string(offset) + " is already free");
    if (prev->first + prev->second == begin) {
      begin = prev->first;
      free_.erase(prev);
    }
  }
  if (next != free_.end() && next->first == end) {
    end += next->second;
    free_.erase(next);
  }
  free_.emplace(begin, end - begin);
  free_bytes_ += size_bytes;
}

}  // namespace mesen::render
