# mesen_xr: the OpenXR client (DESIGN.md xr/): instance and system, the Vulkan binding the
# renderer's Device is built on, the session and its lifecycle, the stereo swapchain, actions and
# trackers. Links the stock Khronos loader (libopenxr-loader1) and mesen_render below it.
pkg_check_modules(OPENXR_LOADER REQUIRED IMPORTED_TARGET openxr)
find_package(Vulkan REQUIRED)

add_library(mesen_xr
  xr_result.cpp
  runtime.cpp
  vulkan_binding.cpp
  session.cpp
  swapchain.cpp
  controls.cpp
)
target_include_directories(mesen_xr PUBLIC include)
target_link_libraries(mesen_xr PUBLIC mesen_render PkgConfig::OPENXR_LOADER Vulkan::Vulkan PRIVATE mesen_warnings)
target_compile_definitions(mesen_xr PUBLIC XR_USE_GRAPHICS_API_VULKAN)
# OpenXR's and Vulkan's structs are made as `XrFoo x{XR_TYPE_FOO}`: the rest zeroed, as the specs intend.
target_compile_options(mesen_xr PRIVATE -Wno-missing-field-initializers)
