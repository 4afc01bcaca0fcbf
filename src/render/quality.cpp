// The two quality levels' settings (quality.hpp).
#include "mesen/render/quality.hpp"

namespace mesen::render {

QualitySettings quality_settings(Quality quality) {
  if (quality == Quality::fast) return {VK_SAMPLE_COUNT_1_BIT, 1024, 0, 2.0f};
  return {VK_SAMPLE_COUNT_4_BIT, 2048, 1, 0.0f};
}

const char* quality_name(Quality quality) { return quality == Quality::fast ? "fast" : "full"; }

std::optional<Quality> parse_quality(const std::string& text) {
  if (text == "full") return Quality::full;
  if (text == "fast") return Quality::fast;
  return std::nullopt;
}

Quality choose_quality(std::optional<Quality> asked, bool software_device) {
  if (asked) return *asked;
  return software_device ? Quality::fast : Quality::full;
}

}  // namespace mesen::render
