# The asset generator: the default avatars (VRM 1.0) and the studio set (glTF) made from code.
# A library so the tests can regenerate and compare; mesen_make_assets writes the files.
#   build/tools/asset_generator/mesen_make_assets --assets assets --previews docs/images
find_package(TinyGLTF REQUIRED)

add_library(mesen_asset_generator STATIC
  characters.cpp
  skeleton.cpp
  body.cpp
  body_shape.cpp
  surface_nets.cpp
  skin_weights.cpp
  face.cpp
  gltf_writer.cpp
  vrm_extension.cpp
  avatar.cpp
  set_geometry.cpp
  studio.cpp
  studio_file.cpp
  raster.cpp
  preview.cpp
)
target_include_directories(mesen_asset_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mesen_asset_generator PUBLIC glm::glm TinyGLTF::TinyGLTF PRIVATE PkgConfig::CAIRO mesen_warnings)

add_executable(mesen_make_assets main.cpp)
target_link_libraries(mesen_make_assets PRIVATE mesen_asset_generator mesen_warnings)
