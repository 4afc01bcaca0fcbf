// A test client of the simulated runtime through the real loader: points XR_RUNTIME_JSON at the
// manifest the build generated, and owns the instance and session handles a test creates.
#pragma once

#include <time.h>  // before openxr_platform.h (XR_USE_TIMESPEC)
#include <vulkan/vulkan.h>  // before openxr_platform.h (XR_USE_GRAPHICS_API_VULKAN)

#include <gtest/gtest.h>
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <string>
#include <vector>

namespace mesen::simxr::test {

// Sets XR_RUNTIME_JSON to the generated manifest; call before the first loader call.
void use_sim_runtime();

// An instance with the given extensions (and API layers, enabled by name) and the HMD system;
// destroys the instance when done.
struct Client {
  explicit Client(const std::vector<const char*>& extensions = {XR_MND_HEADLESS_EXTENSION_NAME},
                  const std::vector<const char*>& api_layers = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  XrResult create_result = XR_ERROR_RUNTIME_FAILURE;  // of xrCreateInstance
  XrInstance instance = XR_NULL_HANDLE;
  XrSystemId system = XR_NULL_SYSTEM_ID;
};

// A headless session of a client; destroyed when done.
struct Session {
  explicit Session(const Client& client);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  XrResult create_result = XR_ERROR_RUNTIME_FAILURE;  // of xrCreateSession
  XrSession session = XR_NULL_HANDLE;
};

// A client's headless session begun on the stereo view configuration: READY, no frame yet. What
// most session tests start from.
struct BegunSession {
  explicit BegunSession(const std::vector<const char*>& extensions = {XR_MND_HEADLESS_EXTENSION_NAME},
                        const std::vector<const char*>& api_layers = {});

  // Which of xrCreateInstance, xrCreateSession and xrBeginSession failed, and with what, if one did.
  ::testing::AssertionResult ok() const;
  XrInstance instance() const { return client.instance; }
  XrSession handle() const { return session.session; }

  Client client;
  Session session;
  XrResult begin_result = XR_ERROR_RUNTIME_FAILURE;  // of xrBeginSession
};

// The session states of every queued event, in order, until XR_EVENT_UNAVAILABLE.
std::vector<XrSessionState> poll_states(XrInstance instance);

// One xrWaitFrame/xrBeginFrame/xrEndFrame with no layers; returns the first failure, else the
// xrEndFrame result, with the predicted display time in predicted_out.
XrResult run_frame(XrSession session, XrFrameState* frame_state_out = nullptr);

XrResult begin_stereo(XrSession session);

// A reference space of the session, at ref_from_space in its reference; it goes with the session.
XrSpace reference_space(XrSession session, XrReferenceSpaceType type,
                        const XrPosef& ref_from_space = {{0, 0, 0, 1}, {0, 0, 0}});

// xrLocateViews of the stereo pair in base at time: views holds as many as it returned.
XrResult locate_views(XrSession session, XrSpace base, XrTime time, std::vector<XrView>& views,
                      XrViewState* state_out = nullptr);

std::string result_name(XrInstance instance, XrResult result);

}  // namespace mesen::simxr::test
