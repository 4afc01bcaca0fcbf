#include "showrender/data_dir.hpp"

#include <system_error>

namespace mesen::app {

std::filesystem::path data_dir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    // The nearest share/mesen above the program: PREFIX/bin/mesen finds PREFIX/share/mesen,
    // build/mesen (and a test in build/tests/…) build/share/mesen.
    for (std::filesystem::path at = exe.parent_path(); !ec && !at.empty(); at = at.parent_path()) {
      if (std::filesystem::exists(at / "share" / "mesen" / "assets", ec)) return at / "share" / "mesen";
      if (at == at.root_path()) break;
    }
    return exe.parent_path() / "share" / "mesen";  // missing: what the errors will name
  }();
  return dir;
}

std::filesystem::path asset_dir() { return data_dir() / "assets"; }

std::filesystem::path simxr_manifest_path() { return data_dir() / "simxr" / "mesen_simxr.json"; }

}  // namespace mesen::app
