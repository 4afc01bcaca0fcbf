// Golden comparison, failure images and regeneration (golden_image.hpp).
#include "golden_image.hpp"

#include "mesen/render/png_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace mesen::render::test {

std::string output_dir() {
  std::filesystem::create_directories(MESEN_RENDER_OUTPUT_DIR);
  return MESEN_RENDER_OUTPUT_DIR;
}

ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected) {
  ImageDifference d;
  d.pixel_count = size_t(actual.width_px) * actual.height_px;
  d.diff.width_px = actual.width_px;
  d.diff.height_px = actual.height_px;
  d.diff.rgba.resize(actual.rgba.size());
  for (size_t p = 0; p < d.pixel_count; ++p) {
    int pixel_max = 0;
    for (size_t c = 0; c < 4; ++c)
      pixel_max = std::max(pixel_max, std::abs(int(actual.rgba[p * 4 + c]) - int(expected.rgba[p * 4 + c])));
    d.max_channel_delta = std::max(d.max_channel_delta, pixel_max);
    const bool over = pixel_max > golden_channel_tolerance;
    if (over) ++d.pixels_over_tolerance;
    for (size_t c = 0; c < 3; ++c) {
      const int delta = std::abs(int(actual.rgba[p * 4 + c]) - int(expected.rgba[p * 4 + c]));
      d.diff.rgba[p * 4 + c] = uint8_t(std::min(255, delta * 4));
    }
    if (over) d.diff.rgba[p * 4 + 0] = 255;
    d.diff.rgba[p * 4 + 3] = 255;
  }
  return d;
}

::testing::AssertionResult matches_golden(const std::string& name, const RgbaImage& actual) {
  const std::string golden_path = std::string(MESEN_RENDER_GOLDEN_DIR) + "/" + name + ".png";
  const char* update = std::getenv("MESEN_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write_png(golden_path, actual);
    std::printf("MESEN_UPDATE_GOLDEN=1: wrote %s (look at it before committing)\n", golden_path.c_str());
    return ::testing::AssertionSuccess();
  }
  if (!std::filesystem::exists(golden_path))
    return ::testing::AssertionFailure() << "no golden image " << golden_path
                                         << " (make it with MESEN_UPDATE_GOLDEN=1, then look at it)";
  const RgbaImage expected = read_png(golden_path);
  const std::string base = output_dir() + "/" + name;
  if (expected.width_px != actual.width_px || expected.height_px != actual.height_px) {
    write_png(base + ".actual.png", actual);
    return ::testing::AssertionFailure() << name << ": rendered " << actual.width_px << "x" << actual.height_px
                                         << " but the golden image is " << expected.width_px << "x"
                                         << expected.height_px << "; actual image: " << base << ".actual.png";
  }
  const ImageDifference d = compare_images(actual, expected);
  const double fraction = double(d.pixels_over_tolerance) / double(d.pixel_count);
  if (fraction <= golden_max_fraction_over) return ::testing::AssertionSuccess();
  write_png(base + ".actual.png", actual);
  write_png(base + ".expected.png", expected);
  write_png(base + ".diff.png", d.diff);
  return ::testing::AssertionFailure() << name << ": " << d.pixels_over_tolerance << " of " << d.pixel_count
                                       << " pixels (" << fraction * 100.0 << "%) differ by more than "
                                       << golden_channel_tolerance << "/255 (max " << d.max_channel_delta
                                       << "); allowed " << golden_max_fraction_over * 100.0 << "%. See " << base
                                       << ".{actual,expected,diff}.png";
}

}  // namespace mesen::render::test
