// Nesting depth of JSON text, measured before tinygltf sees it: tinygltf turns extras and
// extensions into Values recursively, so "[[[[…" a million deep would overflow the stack.
#include <algorithm>

#include "steps.hpp"

namespace mesen::avatar::detail {

int json_nesting_depth(std::span<const std::uint8_t> text) {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  bool escaped = false;
  for (const std::uint8_t c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}') depth = std::max(0, depth - 1);
  }
  return deepest;
}

}  // namespace mesen::avatar::detail
