# Tests of the tools: the generated default avatars and studio set, read back with tinygltf, and
# their hands and expressions posed with the project's own avatar code.
mesen_test(asset_generator_tests unit generated_assets_test.cpp fingers_and_emotions_test.cpp)
target_link_libraries(asset_generator_tests PRIVATE mesen_asset_generator mesen_avatar)  # brings tinygltf
target_compile_definitions(asset_generator_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
