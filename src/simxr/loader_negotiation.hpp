// The loader/runtime negotiation interface of the OpenXR loader spec ("Runtime Interface
// Negotiation"); Debian's libopenxr-dev ships no loader_interfaces.h, so it is declared here.
#pragma once

#include <cstddef>
#include <cstdint>

#include <openxr/openxr.h>

namespace mesen::simxr {

// XrLoaderInterfaceStructs (loader spec), the structType of the negotiation structs.
enum class LoaderInterfaceStruct : int32_t {
  uninitialized = 0,
  loader_info = 1,
  api_layer_request = 2,
  runtime_request = 3,
  api_layer_create_info = 4,
  api_layer_next_info = 5,
};

inline constexpr uint32_t loader_info_struct_version = 1;     // XR_LOADER_INFO_STRUCT_VERSION
inline constexpr uint32_t runtime_info_struct_version = 1;    // XR_RUNTIME_INFO_STRUCT_VERSION
inline constexpr uint32_t current_loader_runtime_version = 1; // XR_CURRENT_LOADER_RUNTIME_VERSION

// XrNegotiateLoaderInfo: what the loader offers.
struct NegotiateLoaderInfo {
  LoaderInterfaceStruct structType;
  uint32_t structVersion;
  size_t structSize;
  uint32_t minInterfaceVersion;
  uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};

// XrNegotiateRuntimeRequest: what the runtime answers.
struct NegotiateRuntimeRequest {
  LoaderInterfaceStruct structType;
  uint32_t structVersion;
  size_t structSize;
  uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;
};

}  // namespace mesen::simxr
