# The renderer's tests. render_unit_tests: the CPU-only parts (sub-allocation offsets, device
# choice, deletion queue, projection, light uniforms, light culling, mip chain, level of detail), fast, label unit. render_gpu_tests: rendering on lavapipe
# under the Khronos validation layer, compared with golden images (README: regenerating
# goldens), label render. They are not `unit`, so ./dev's ASan run (-L unit) leaves them out: they
# pass under ASan (build-debug, ~8 s), but LeakSanitizer then reports ~800 bytes of lavapipe's own
# indirect leaks from allocations whose stacks lie in the unloaded driver ("<unknown module>"),
# which no suppression can name.
mesen_test(render_unit_tests unit
  block_space_test.cpp
  device_choice_test.cpp
  deletion_queue_test.cpp
  view_test.cpp
  shadow_fit_test.cpp
  light_uniforms_test.cpp
  mip_chain_test.cpp
  light_cull_test.cpp
  view_culling_test.cpp
  detail_level_test.cpp
)
target_link_libraries(render_unit_tests PRIVATE mesen_render)
# shadow_fit.hpp is the library's own (not public): the test reaches into src/render for it.
target_include_directories(render_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render)

# The golden-image check (golden_image.hpp), shared with tests/show's goldens of the talk show.
add_library(mesen_render_golden STATIC golden_image.cpp)
target_include_directories(mesen_render_golden PUBLIC .)
target_link_libraries(mesen_render_golden PUBLIC mesen_render GTest::gtest PRIVATE mesen_warnings)
target_compile_definitions(mesen_render_golden PRIVATE
  "MESEN_RENDER_GOLDEN_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/golden\""
  "MESEN_RENDER_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/output\"")

mesen_test(render_gpu_tests render
  test_scenes.cpp
  device_test.cpp
  render_pixels_test.cpp
  render_golden_test.cpp
  test_avatar.cpp
  avatar_pixels_test.cpp
  avatar_golden_test.cpp
  host_avatar_test.cpp
  default_avatars_golden_test.cpp
  stereo_test.cpp
  shadow_test.cpp
  punctual_light_test.cpp
  external_target_test.cpp
  external_device_test.cpp
  frame_faults_test.cpp
  frame_readback_test.cpp
  dissolve_test.cpp
)
# The test avatar is written with tests/avatar's GltfBuilder and read by the real loader.
target_link_libraries(render_gpu_tests PRIVATE mesen_render mesen_render_golden mesen_avatar mesen_avatar_test_files)
target_include_directories(render_gpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/avatar)
target_compile_definitions(render_gpu_tests PRIVATE
  "MESEN_ASSETS_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")
# `VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};` is the Vulkan idiom.
target_compile_options(render_gpu_tests PRIVATE -Wno-missing-field-initializers)
