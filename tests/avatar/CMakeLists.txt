# The avatar layer's tests: loading (made-up files and Debian's assimp-testmodels, good and
# broken), many seeded mutations of valid files, pose evaluation, expressions, lookAt, IK.
add_library(mesen_avatar_test_files STATIC gltf_builder.cpp test_files.cpp)
target_link_libraries(mesen_avatar_test_files PUBLIC fmt::fmt PRIVATE mesen_warnings)

mesen_test(avatar_unit_tests unit
  loader_test.cpp
  vrm_test.cpp
  bad_files_test.cpp
  assimp_models_test.cpp
  mutation_test.cpp
  humanoid_names_test.cpp
  pose_test.cpp
  two_bone_ik_test.cpp
  tangents_test.cpp
  first_person_test.cpp
  simplify_test.cpp
)
target_link_libraries(avatar_unit_tests PRIVATE mesen_avatar mesen_avatar_test_files)
target_compile_definitions(avatar_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# Debian's assimp-testmodels (valid samples and the broken glTF2 files); tests skip without it.
target_compile_definitions(avatar_unit_tests PRIVATE MESEN_ASSIMP_GLTF2_DIR="/usr/share/assimp/models/glTF2")

# evaluate_pose allocates nothing once its storage has grown: a program of its own, because it
# counts allocations by replacing the global operator new.
mesen_test(avatar_allocation_tests unit pose_allocation_test.cpp)
target_link_libraries(avatar_allocation_tests PRIVATE mesen_avatar)
target_compile_definitions(avatar_allocation_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# The test avatars as files, for the CLI tests (tests/app).
add_executable(write_test_avatars write_test_avatars.cpp)
target_link_libraries(write_test_avatars PRIVATE mesen_avatar_test_files mesen_warnings)
set(MESEN_TEST_AVATARS ${CMAKE_CURRENT_BINARY_DIR}/test_vrm1.vrm ${CMAKE_CURRENT_BINARY_DIR}/test_vrm0.vrm
                       ${CMAKE_CURRENT_BINARY_DIR}/test_plain.glb)
add_custom_command(OUTPUT ${MESEN_TEST_AVATARS}
                   COMMAND write_test_avatars ${CMAKE_CURRENT_BINARY_DIR}
                   DEPENDS write_test_avatars COMMENT "Writing the test avatars")
add_custom_target(test_avatars ALL DEPENDS ${MESEN_TEST_AVATARS})
set(MESEN_TEST_AVATAR_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
