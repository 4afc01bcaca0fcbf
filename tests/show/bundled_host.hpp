// The bundled host avatar (assets/avatars/host.vrm), loaded once for the show tests.
#pragma once

#include <string>

#include "mesen/avatar/load.hpp"

namespace mesen::show::test {

inline const avatar::AvatarModel& bundled_host() {
  static const avatar::AvatarModel model = avatar::load_avatar(std::string(MESEN_ASSETS_DIR) + "/avatars/host.vrm");
  return model;
}

}  // namespace mesen::show::test
