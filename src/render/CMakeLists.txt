# mesen_render: Vulkan 1.3 (dynamic rendering, synchronization2): device, memory, offscreen
# targets, pipelines, drawing a Scene (boxes and avatars) from one or more views, readback to
# PNG. Links mesen_avatar (a layer below: AvatarPose is what it draws) and no layer above it;
# shares nothing with simxr (which has a Vulkan device of its own, the app's).
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED DOC "glslang-tools: compiles shaders/ to SPIR-V")

# shaders/*.{vert,frag,comp} → SPIR-V words in a C header each (glslangValidator --vn), included by
# shader_code.cpp: the shaders are part of the binary and never read at run time. Shaders
# #include avatar_interface.glsl, views.glsl, light.glsl and material_features.glsl
# (GL_GOOGLE_include_directive), so every shader depends on them.
set(MESEN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(MESEN_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${MESEN_SHADER_OUT})
set(MESEN_SHADER_HEADERS)
foreach(shader mesh.vert lit.frag avatar.vert mtoon.frag pbr.frag caster.frag skin.comp dissolve.vert dissolve.frag)
  string(REPLACE "." "_" symbol ${shader})
  set(header ${MESEN_SHADER_OUT}/${shader}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 --quiet --vn ${symbol} -o ${header} ${MESEN_SHADER_DIR}/${shader}
    DEPENDS ${MESEN_SHADER_DIR}/${shader} ${MESEN_SHADER_DIR}/avatar_interface.glsl ${MESEN_SHADER_DIR}/views.glsl ${MESEN_SHADER_DIR}/light.glsl ${MESEN_SHADER_DIR}/material_features.glsl
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND MESEN_SHADER_HEADERS ${header})
endforeach()

add_library(mesen_render
  vk_check.cpp
  barriers.cpp
  descriptor_writes.cpp
  graphics_pipeline.cpp
  pipeline_layouts.cpp
  block_space.cpp
  memory.cpp
  device_choice.cpp
  device.cpp
  deletion_queue.cpp
  resources.cpp
  offscreen_target.cpp
  png_file.cpp
  view.cpp
  shapes.cpp
  shader_code.cpp
  mesh_pipeline.cpp
  upload.cpp
  avatar_pipeline.cpp
  gpu_avatar.cpp
  gpu_avatar_materials.cpp
  avatar_frame.cpp
  view_slots.cpp
  shadow_fit.cpp
  light_uniforms.cpp
  mip_chain.cpp
  shadow_map.cpp
  render_passes.cpp
  renderer.cpp
  light_cull.cpp
  detail_level.cpp
  quality.cpp
  pass_timer.cpp
  frame_readback.cpp
  dissolve_pass.cpp
  ${MESEN_SHADER_HEADERS}
)
target_include_directories(mesen_render PUBLIC include PRIVATE ${MESEN_SHADER_OUT})
target_link_libraries(mesen_render PUBLIC Vulkan::Vulkan glm::glm mesen_avatar PRIVATE PNG::PNG mesen_warnings)
# `VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};` (type set, the rest zero) is
# the Vulkan idiom.
target_compile_options(mesen_render PRIVATE -Wno-missing-field-initializers)
