// XR_EXT_eye_gaze_interaction's system property: eye gaze is there when the scenario says so
// (off by default). The gaze pose itself comes through /user/eyes_ext/input/gaze_ext/pose.
#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {

void fill_input_system_properties(const XrInstance_T& instance, XrSystemProperties& props) {
  for (auto* next = static_cast<XrBaseOutStructure*>(props.next); next != nullptr; next = next->next) {
    if (next->type != XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT) continue;
    if (!extension_on(instance, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME)) continue;
    reinterpret_cast<XrSystemEyeGazeInteractionPropertiesEXT*>(next)->supportsEyeGazeInteraction =
        instance.scenario.eye_gaze ? XR_TRUE : XR_FALSE;
  }
}

}  // namespace mesen::simxr
