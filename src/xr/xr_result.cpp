// Result names from the registry's own list (openxr_reflection.h), so every code the headers
// know is named.
#include "mesen/xr/xr_result.hpp"

#include <openxr/openxr_reflection.h>

namespace mesen::xr {

std::string result_name(XrResult result) {
  switch (result) {
#define MESEN_XR_RESULT_CASE(name, value) \
  case name:                              \
    return #name;
    XR_LIST_ENUM_XrResult(MESEN_XR_RESULT_CASE)
#undef MESEN_XR_RESULT_CASE
    default: break;
  }
  return "XrResult(" + std::to_string(static_cast<int>(result)) + ")";
}

std::string describe(std::string_view call, XrResult result) { return std::string(call) + ": " + result_name(result); }

}  // namespace mesen::xr
