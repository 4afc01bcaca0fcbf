// The text arguments of `mesen render`: "aa=0.8,blink=1" and "1280x720". Each error names the
// option, the text and what is wrong.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mesen::app {

inline constexpr uint32_t max_picture_side_px = 8192;

// "name=weight,…", weights 0…1; a name given twice is an error.
std::vector<std::pair<std::string, float>> parse_expression_list(const std::string& text);

struct PictureSize {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
};
// "WxH", each 1…max_picture_side_px.
PictureSize parse_picture_size(const std::string& text, const std::string& option = "--size");

}  // namespace mesen::app
