// The bundled set and avatars, loaded once for the whole test program: the files are large and
// the same for every case of the show's render tests.
#pragma once

#include "showrender/show_scene.hpp"

namespace mesen::show::test {

inline const app::ShowModels& bundled_show_models() {
  static const app::ShowModels models = app::load_show_models(app::bundled_set_path(), app::bundled_avatar_paths());
  return models;
}

}  // namespace mesen::show::test
