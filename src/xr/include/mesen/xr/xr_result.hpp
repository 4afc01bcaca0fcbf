// OpenXR results by name, and the one way every XR call of the client is checked: a failing call
// reads "xrBeginSession: XR_ERROR_SESSION_NOT_READY" wherever it is reported.
#pragma once

#include <openxr/openxr.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace mesen::xr {

// "XR_ERROR_SESSION_LOST"; "XrResult(-1234)" for a value the headers do not name.
std::string result_name(XrResult result);
// "xrBeginSession: XR_ERROR_SESSION_NOT_READY".
std::string describe(std::string_view call, XrResult result);

class XrCallError : public std::runtime_error {
 public:
  XrCallError(std::string_view call, XrResult result) : std::runtime_error(describe(call, result)), result_(result) {}
  XrResult result() const { return result_; }

 private:
  XrResult result_;
};

// For setup: throws XrCallError when the call failed (XR_FAILED), else returns the result (a
// success code such as XR_SESSION_LOSS_PENDING is not a failure).
inline XrResult check(XrResult result, std::string_view call) {
  if (XR_FAILED(result)) throw XrCallError(call, result);
  return result;
}

}  // namespace mesen::xr
