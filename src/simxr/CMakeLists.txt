# The simulated OpenXR runtime: a shared library the stock Khronos loader opens through the
# manifest generated next to it (XR_RUNTIME_JSON=build/src/simxr/mesen_simxr.json). It shares no
# code with the app: only xrNegotiateLoaderRuntimeInterface is exported.
pkg_check_modules(OPENXR REQUIRED IMPORTED_TARGET openxr)
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)

# toml++ reads the scenario file.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)

# What the simulated person does (scenario file, motions, timed events): no OpenXR entry points,
# so the unit tests link it directly. Position independent, for the shared library.
add_library(mesen_simxr_scenario STATIC
  scenario.cpp
  scenario_toml.cpp
  motion.cpp
  pose_trace.cpp
)
target_include_directories(mesen_simxr_scenario PUBLIC ${OPENXR_INCLUDE_DIRS})
target_link_libraries(mesen_simxr_scenario PRIVATE PkgConfig::TOMLPLUSPLUS mesen_warnings)
set_target_properties(mesen_simxr_scenario PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                      VISIBILITY_INLINES_HIDDEN ON)

add_library(mesen_simxr SHARED
  negotiate.cpp
  instance.cpp
  paths_and_strings.cpp
  events.cpp
  session.cpp
  frame_loop.cpp
  spaces.cpp
  frame_clock.cpp
  input_common.cpp
  interaction_profiles.cpp
  actions.cpp
  bindings.cpp
  action_state.cpp
  action_spaces.cpp
  haptics.cpp
  input_sources.cpp
  vive_trackers.cpp
  eye_gaze.cpp
  conformance_automation.cpp
  vulkan_device.cpp
  vulkan_enable.cpp
  swapchain_formats.cpp
  swapchain.cpp
  frame_layers.cpp
  frame_capture.cpp
  visibility_mask.cpp
  png_file.cpp
)
# Headers only: the runtime must not link the loader it is loaded by.
target_include_directories(mesen_simxr PRIVATE ${OPENXR_INCLUDE_DIRS})
target_compile_definitions(mesen_simxr PRIVATE XR_NO_PROTOTYPES XR_USE_TIMESPEC XR_USE_GRAPHICS_API_VULKAN)
# The Vulkan loader for XR_KHR_vulkan_enable (whose apps hand over no vkGetInstanceProcAddr);
# libpng for frame capture.
target_link_libraries(mesen_simxr PRIVATE Vulkan::Vulkan PNG::PNG)
# `VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};` (type set, the rest zero) is
# the Vulkan and OpenXR idiom.
target_compile_options(mesen_simxr PRIVATE -Wno-missing-field-initializers)
target_link_libraries(mesen_simxr PRIVATE mesen_simxr_scenario mesen_warnings)
set_target_properties(mesen_simxr PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_link_options(mesen_simxr PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# Runtime manifest (loader spec "Runtime Manifest File Format"), absolute library_path.
# In the build folder's share/mesen, where mesen finds it (an installed mesen has its own).
set(MESEN_SIMXR_MANIFEST ${CMAKE_BINARY_DIR}/share/mesen/simxr/mesen_simxr.json CACHE INTERNAL "simxr runtime manifest")
file(GENERATE OUTPUT ${MESEN_SIMXR_MANIFEST} CONTENT [[{
    "file_format_version": "1.0.0",
    "runtime": {
        "name": "mesen simxr",
        "library_path": "$<TARGET_FILE:mesen_simxr>"
    }
}
]])
