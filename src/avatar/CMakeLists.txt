# mesen_avatar: glTF 2.0 / VRM 0.x / VRM 1.0 avatars on the CPU: loading (tinygltf) and checking,
# the humanoid map, expressions, lookAt, AvatarPose → skinning matrices and morph weights, IK.
# GLM and tinygltf only (with tinygltf's own dependencies: stb decodes the images, nlohmann-json
# checks the JSON's types): no Vulkan, no clock,
# no I/O beyond the avatar file and the files it names beside it.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(mesen_avatar
  gltf_file.cpp
  file_kind.cpp
  json_depth.cpp
  gltf_schema.cpp
  accessors.cpp
  nodes.cpp
  meshes.cpp
  materials.cpp
  images.cpp
  skins.cpp
  vrm_json.cpp
  vrm1.cpp
  vrm0.cpp
  humanoid_bones.cpp
  humanoid_names.cpp
  load.cpp
  expressions.cpp
  pose.cpp
  two_bone_ik.cpp
  first_person.cpp
  influences.cpp
  tangents.cpp
  simplify.cpp
  summary.cpp
)
target_include_directories(mesen_avatar PUBLIC include)
target_link_libraries(mesen_avatar PUBLIC glm::glm PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json mesen_warnings)
