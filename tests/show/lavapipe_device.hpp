// The device the show's render tests draw on: lavapipe (where the goldens are made) under the
// Khronos validation layer, whose messages each test requires to be none.
#pragma once

#include <memory>

#include "mesen/render/device.hpp"

namespace mesen::show::test {

inline std::unique_ptr<render::Device> lavapipe_device(const char* app_name) {
  render::DeviceOptions options;
  options.app_name = app_name;
  options.preference = render::DevicePreference::software_only;
  options.validation = true;
  return std::make_unique<render::Device>(options);
}

}  // namespace mesen::show::test
