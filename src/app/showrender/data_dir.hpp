// Where mesen's own files are (the bundled assets, the simulated runtime's manifest), found from
// the running program, so an installed mesen and one in its build folder both find theirs and no
// source-tree path is compiled in: the nearest share/mesen in a folder above the program's:
// PREFIX/share/mesen for an installed PREFIX/bin/mesen, BUILD/share/mesen for BUILD/mesen and the
// tests under BUILD/tests (CMake links its assets to the source tree's).
#pragma once

#include <filesystem>

namespace mesen::app {

std::filesystem::path data_dir();
std::filesystem::path asset_dir();            // data_dir() / "assets"
std::filesystem::path simxr_manifest_path();  // data_dir() / "simxr/mesen_simxr.json"

}  // namespace mesen::app
