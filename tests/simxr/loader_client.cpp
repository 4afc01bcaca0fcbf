// The loader client's handles and loops (see loader_client.hpp).
#include "loader_client.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

// Debian's loader 1.0.20 never frees its LoaderInstance: xrDestroyInstance releases the
// unique_ptr that owns it instead of resetting it (~1.3 KB per instance, all allocated by the
// loader itself). LeakSanitizer reads this hook in the debug preset. It also hides leaks whose
// stacks pass through the loader, which every runtime call's stack does: the runtime's own
// objects are not leak-checked here (its registry owns them; xrDestroyInstance frees the rest).
// The core validation layer (a test enables it by name) is the loader's too, and not ours to check.
//
// Mesa's lavapipe (bookworm's 22.3.6-1+deb12u2) leaks 128 bytes of its own at instance teardown.
// The Vulkan loader unloads the driver before LeakSanitizer looks, so the leak's stack lies in
// "<unknown module>", which no suppression can name; the driver is kept loaded (RTLD_NODELETE,
// below) so its frames keep their module's name, and it is suppressed by that name. Our own
// Vulkan objects are still checked: their stacks do not pass through the driver.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libopenxr_loader.so\nleak:libXrApiLayer_core_validation.so\nleak:libvulkan_lvp.so\n";
}

namespace {
[[maybe_unused]] const bool kLavapipeStaysLoaded = [] {
  dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NODELETE);  // absent (another driver): nothing to keep
  return true;
}();
}  // namespace

namespace mesen::simxr::test {

void use_sim_runtime() {
  if (setenv("XR_RUNTIME_JSON", MESEN_SIMXR_MANIFEST, 1) != 0) throw std::runtime_error("setenv XR_RUNTIME_JSON failed");
}

Client::Client(const std::vector<const char*>& extensions, const std::vector<const char*>& api_layers) {
  use_sim_runtime();
  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strcpy(info.applicationInfo.applicationName, "simxr_unit_tests");
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.enabledExtensionNames = extensions.data();
  info.enabledApiLayerCount = static_cast<uint32_t>(api_layers.size());
  info.enabledApiLayerNames = api_layers.data();
  create_result = xrCreateInstance(&info, &instance);
  if (XR_FAILED(create_result)) return;
  XrSystemGetInfo get{XR_TYPE_SYSTEM_GET_INFO};
  get.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  if (XR_FAILED(xrGetSystem(instance, &get, &system))) system = XR_NULL_SYSTEM_ID;
}

Client::~Client() {
  if (instance != XR_NULL_HANDLE) (void)xrDestroyInstance(instance);  // nothing to do if it fails
}

Session::Session(const Client& client) {
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.systemId = client.system;
  create_result = xrCreateSession(client.instance, &info, &session);
}

Session::~Session() {
  if (session != XR_NULL_HANDLE) (void)xrDestroySession(session);  // nothing to do if it fails
}

BegunSession::BegunSession(const std::vector<const char*>& extensions, const std::vector<const char*>& api_layers)
    : client(extensions, api_layers), session(client) {
  if (session.create_result == XR_SUCCESS) begin_result = begin_stereo(session.session);
}

::testing::AssertionResult BegunSession::ok() const {
  if (client.create_result != XR_SUCCESS)
    return ::testing::AssertionFailure() << "xrCreateInstance returned " << client.create_result;
  if (session.create_result != XR_SUCCESS)
    return ::testing::AssertionFailure() << "xrCreateSession returned "
                                         << result_name(client.instance, session.create_result);
  if (begin_result != XR_SUCCESS)
    return ::testing::AssertionFailure() << "xrBeginSession returned " << result_name(client.instance, begin_result);
  return ::testing::AssertionSuccess();
}

std::vector<XrSessionState> poll_states(XrInstance instance) {
  std::vector<XrSessionState> states;
  for (;;) {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    const XrResult r = xrPollEvent(instance, &event);
    if (r == XR_EVENT_UNAVAILABLE) return states;
    if (r != XR_SUCCESS) throw std::runtime_error("xrPollEvent failed: " + std::to_string(r));
    if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED)
      states.push_back(reinterpret_cast<const XrEventDataSessionStateChanged&>(event).state);
  }
}

XrResult run_frame(XrSession session, XrFrameState* frame_state_out) {
  XrFrameState frame_state{XR_TYPE_FRAME_STATE};
  if (const XrResult r = xrWaitFrame(session, nullptr, &frame_state); XR_FAILED(r)) return r;
  if (frame_state_out != nullptr) *frame_state_out = frame_state;
  if (const XrResult r = xrBeginFrame(session, nullptr); XR_FAILED(r)) return r;
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = frame_state.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return xrEndFrame(session, &end);
}

XrResult begin_stereo(XrSession session) {
  XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
  begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  return xrBeginSession(session, &begin);
}

XrSpace reference_space(XrSession session, XrReferenceSpaceType type, const XrPosef& ref_from_space) {
  XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  info.referenceSpaceType = type;
  info.poseInReferenceSpace = ref_from_space;
  XrSpace space = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateReferenceSpace(session, &info, &space), XR_SUCCESS) << type;
  return space;
}

XrResult locate_views(XrSession session, XrSpace base, XrTime time, std::vector<XrView>& views,
                      XrViewState* state_out) {
  XrViewLocateInfo info{XR_TYPE_VIEW_LOCATE_INFO};
  info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  info.displayTime = time;
  info.space = base;
  XrViewState state{XR_TYPE_VIEW_STATE};
  uint32_t count = 0;
  views.assign(2, {XR_TYPE_VIEW});
  const XrResult r = xrLocateViews(session, &info, &state, 2, &count, views.data());
  views.resize(count);
  if (state_out != nullptr) *state_out = state;
  return r;
}

std::string result_name(XrInstance instance, XrResult result) {
  char text[XR_MAX_RESULT_STRING_SIZE] = {};
  if (XR_FAILED(xrResultToString(instance, result, text))) return "(xrResultToString failed)";
  return text;
}

}  // namespace mesen::simxr::test
