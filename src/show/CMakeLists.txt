# mesen_show: the conversation world. For now the studio set (seat anchors, camera nodes, its
# lights) read through src/avatar's loader, and putting seated avatars at their seats. Links only
# mesen_avatar below it (DESIGN.md: show/ knows nothing of Vulkan).
find_package(nlohmann_json REQUIRED)

add_library(mesen_show
  studio_set.cpp
  set_file_json.cpp
  seating.cpp
)
target_include_directories(mesen_show PUBLIC include)
target_link_libraries(mesen_show PUBLIC mesen_avatar glm::glm PRIVATE nlohmann_json::nlohmann_json mesen_warnings)
