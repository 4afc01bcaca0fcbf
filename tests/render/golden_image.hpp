// Golden-image comparison (DESIGN.md, Testing): a rendered image matches its golden PNG when at
// most 0.1% of its pixels differ by more than 5/255 in any channel. On a mismatch the actual,
// expected and diff images are written to the test's output folder and the failure says where.
// MESEN_UPDATE_GOLDEN=1 writes the actual image as the new golden instead (look at the diff
// before committing it).
#pragma once

#include "mesen/render/rgba_image.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mesen::render::test {

struct ImageDifference {
  int max_channel_delta = 0;       // 0..255
  size_t pixels_over_tolerance = 0;
  size_t pixel_count = 0;
  RgbaImage diff;  // per pixel: |Δ| ×4 in RGB (clamped), alpha 255; red where over tolerance
};

inline constexpr int golden_channel_tolerance = 5;
inline constexpr double golden_max_fraction_over = 0.001;

ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected);
// The check: golden `name`.png in tests/render/golden/.
::testing::AssertionResult matches_golden(const std::string& name, const RgbaImage& actual);
// Where a test writes what it made: build/tests/render/output/, created on first use.
std::string output_dir();

}  // namespace mesen::render::test
