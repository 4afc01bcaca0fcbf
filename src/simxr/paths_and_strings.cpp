// Names: XrPath atoms (spec §6.1 "Path Atom Type", well-formed path strings), enum values as
// text (xrResultToString, xrStructureTypeToString) and XrTime ↔ CLOCK_MONOTONIC timespec.
#include <openxr/openxr_reflection.h>

#include <string>

#include "api.hpp"

namespace mesen::simxr {
namespace {

// Spec §6.1.1 "Well-Formed Path Strings": '/'-separated non-empty components of [a-z0-9-_.],
// starting with '/', no trailing '/', components not made only of dots.
bool well_formed_path(const std::string& text) {
  if (text.size() < 2 || text.size() >= XR_MAX_PATH_LENGTH || text.front() != '/' || text.back() == '/') return false;
  size_t component_start = 1;
  for (size_t i = 1; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '/') {
      const std::string component = text.substr(component_start, i - component_start);
      if (component.empty() || component.find_first_not_of('.') == std::string::npos) return false;
      component_start = i + 1;
      continue;
    }
    const char c = text[i];
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    if (!allowed) return false;
  }
  return true;
}

const char* result_name(XrResult value) {
  switch (value) {
#define MESEN_SIMXR_RESULT_CASE(name, number) \
  case name:                                   \
    return #name;
    XR_LIST_ENUM_XrResult(MESEN_SIMXR_RESULT_CASE)
#undef MESEN_SIMXR_RESULT_CASE
    default:
      return nullptr;
  }
}

const char* structure_type_name(XrStructureType value) {
  switch (value) {
#define MESEN_SIMXR_TYPE_CASE(name, number) \
  case name:                                 \
    return #name;
    XR_LIST_ENUM_XrStructureType(MESEN_SIMXR_TYPE_CASE)
#undef MESEN_SIMXR_TYPE_CASE
    default:
      return nullptr;
  }
}

constexpr int64_t ns_per_s = 1'000'000'000;

}  // namespace

XrResult fill_string(uint32_t capacity, uint32_t* count_out, char* out, const std::string& text) {
  if (count_out == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const auto needed = static_cast<uint32_t>(text.size() + 1);
  *count_out = needed;
  if (capacity == 0) return XR_SUCCESS;
  if (out == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < needed) return XR_ERROR_SIZE_INSUFFICIENT;
  std::memcpy(out, text.c_str(), needed);
  return XR_SUCCESS;
}

XrResult string_to_path(XrInstance instance, const char* text, XrPath* path) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (text == nullptr || path == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const std::string name(text);
  if (!well_formed_path(name)) return XR_ERROR_PATH_FORMAT_INVALID;
  auto& paths = instance->paths;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (paths[i] == name) {
      *path = static_cast<XrPath>(i + 1);
      return XR_SUCCESS;
    }
  }
  paths.push_back(name);
  *path = static_cast<XrPath>(paths.size());
  return XR_SUCCESS;
}

XrResult path_to_string(XrInstance instance, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (path == XR_NULL_PATH || path > instance->paths.size()) return XR_ERROR_PATH_INVALID;
  return fill_string(capacity, count, buffer, instance->paths[path - 1]);
}

XrResult result_to_string(XrInstance instance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (buffer == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  std::string text;
  if (const char* name = result_name(value)) {
    text = name;
  } else {  // spec: unknown values print as XR_UNKNOWN_SUCCESS_<n> / XR_UNKNOWN_FAILURE_<n>
    text = (value >= 0 ? "XR_UNKNOWN_SUCCESS_" : "XR_UNKNOWN_FAILURE_") + std::to_string(static_cast<int32_t>(value));
  }
  copy_text(buffer, XR_MAX_RESULT_STRING_SIZE, text);
  return XR_SUCCESS;
}

XrResult structure_type_to_string(XrInstance instance, XrStructureType value, char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (buffer == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  std::string text;
  if (const char* name = structure_type_name(value)) {
    text = name;
  } else {
    text = "XR_UNKNOWN_STRUCTURE_TYPE_" + std::to_string(static_cast<int32_t>(value));
  }
  copy_text(buffer, XR_MAX_STRUCTURE_NAME_SIZE, text);
  return XR_SUCCESS;
}

// XrTime is nanoseconds of CLOCK_MONOTONIC here, so the conversion is exact both ways.
XrResult convert_timespec_time_to_time(XrInstance instance, const struct timespec* timespec_time, XrTime* time) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (!instance->convert_timespec) return XR_ERROR_FUNCTION_UNSUPPORTED;
  if (timespec_time == nullptr || time == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (timespec_time->tv_sec < 0 || timespec_time->tv_nsec < 0 || timespec_time->tv_nsec >= ns_per_s)
    return XR_ERROR_TIME_INVALID;
  *time = static_cast<XrTime>(timespec_time->tv_sec) * ns_per_s + timespec_time->tv_nsec;
  return *time > 0 ? XR_SUCCESS : XR_ERROR_TIME_INVALID;
}

XrResult convert_time_to_timespec_time(XrInstance instance, XrTime time, struct timespec* timespec_time) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (!instance->convert_timespec) return XR_ERROR_FUNCTION_UNSUPPORTED;
  if (timespec_time == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (time <= 0) return XR_ERROR_TIME_INVALID;
  timespec_time->tv_sec = static_cast<time_t>(time / ns_per_s);
  timespec_time->tv_nsec = static_cast<long>(time % ns_per_s);
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
