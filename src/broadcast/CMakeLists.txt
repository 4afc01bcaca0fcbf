# mesen_broadcast: camera rigs, director, recorder. For now the camera presets: the set's glTF
# camera nodes as named broadcast shots and the render::View each gives. Links mesen_show and
# mesen_render, the layers below it.
add_library(mesen_broadcast
  camera_presets.cpp
)
target_include_directories(mesen_broadcast PUBLIC include)
target_link_libraries(mesen_broadcast PUBLIC mesen_show mesen_render PRIVATE mesen_warnings)
