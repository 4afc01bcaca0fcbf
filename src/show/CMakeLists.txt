# mesen_show: the conversation world. For now the studio set (seat anchors, camera nodes, its
# lights) read through src/avatar's loader, putting seated avatars at their seats, and the
# conversation: mics → speaker detection → speech states → gaze → the avatars' faces. Links only
# mesen_avatar, mesen_gaze and mesen_speech below it (DESIGN.md: show/ knows nothing of Vulkan).
find_package(nlohmann_json REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)  # the performers' calibration files

add_library(mesen_show
  studio_set.cpp
  set_file_json.cpp
  seating.cpp
  gaze_seats.cpp
  conversation_driver.cpp
  turn_bridge.cpp
  face_from_show.cpp
  tracked_pose.cpp
  body_solver.cpp
  calibration.cpp
  idle_motion.cpp
)
target_include_directories(mesen_show PUBLIC include)
target_link_libraries(mesen_show PUBLIC mesen_avatar mesen_gaze mesen_speech glm::glm PRIVATE nlohmann_json::nlohmann_json fmt::fmt PkgConfig::TOMLPLUSPLUS mesen_warnings)
