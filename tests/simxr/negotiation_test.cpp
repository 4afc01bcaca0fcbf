// The runtime's one export, called as the loader calls it (loader spec "Runtime Interface
// Negotiation"): the structs must be checked exactly, and a good request gets version 1.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include "loader_negotiation.hpp"

namespace mesen::simxr::test {
namespace {

using Negotiate = XrResult (*)(const NegotiateLoaderInfo*, NegotiateRuntimeRequest*);

// The runtime library, opened the way the loader opens it, closed when done.
struct RuntimeLibrary {
  RuntimeLibrary() : handle(dlopen(MESEN_SIMXR_LIBRARY, RTLD_NOW | RTLD_LOCAL)) {}
  ~RuntimeLibrary() {
    if (handle != nullptr) {
      EXPECT_EQ(dlclose(handle), 0);
    }
  }
  Negotiate negotiate() const {
    return handle == nullptr ? nullptr
                             : reinterpret_cast<Negotiate>(dlsym(handle, "xrNegotiateLoaderRuntimeInterface"));
  }
  void* handle;
};

NegotiateLoaderInfo loader_info() {
  return {LoaderInterfaceStruct::loader_info, 1, sizeof(NegotiateLoaderInfo), 1, 1, XR_MAKE_VERSION(1, 0, 0),
          XR_MAKE_VERSION(1, 0, 20)};
}

NegotiateRuntimeRequest runtime_request() {
  return {LoaderInterfaceStruct::runtime_request, 1, sizeof(NegotiateRuntimeRequest), 0, 0, nullptr};
}

TEST(SimxrNegotiation, AnswersInterfaceVersion1AndApi1_0) {
  RuntimeLibrary library;
  ASSERT_NE(library.handle, nullptr) << dlerror();
  const Negotiate negotiate = library.negotiate();
  ASSERT_NE(negotiate, nullptr);
  const NegotiateLoaderInfo info = loader_info();
  NegotiateRuntimeRequest request = runtime_request();
  ASSERT_EQ(negotiate(&info, &request), XR_SUCCESS);
  EXPECT_EQ(request.runtimeInterfaceVersion, 1u);
  EXPECT_EQ(XR_VERSION_MAJOR(request.runtimeApiVersion), 1);
  EXPECT_EQ(XR_VERSION_MINOR(request.runtimeApiVersion), 0);
  EXPECT_NE(request.getInstanceProcAddr, nullptr);
}

TEST(SimxrNegotiation, MalformedStructsAreInitializationFailed) {
  RuntimeLibrary library;
  ASSERT_NE(library.handle, nullptr) << dlerror();
  const Negotiate negotiate = library.negotiate();
  ASSERT_NE(negotiate, nullptr);
  NegotiateLoaderInfo info = loader_info();
  NegotiateRuntimeRequest request = runtime_request();

  info.structType = LoaderInterfaceStruct::runtime_request;
  EXPECT_EQ(negotiate(&info, &request), XR_ERROR_INITIALIZATION_FAILED);
  info = loader_info();
  info.structSize -= 1;
  EXPECT_EQ(negotiate(&info, &request), XR_ERROR_INITIALIZATION_FAILED);
  info = loader_info();
  request.structVersion = 2;
  EXPECT_EQ(negotiate(&info, &request), XR_ERROR_INITIALIZATION_FAILED);
  request = runtime_request();
  info.minInterfaceVersion = 2;  // a loader that only speaks a newer interface
  info.maxInterfaceVersion = 3;
  EXPECT_EQ(negotiate(&info, &request), XR_ERROR_INITIALIZATION_FAILED);
  info = loader_info();
  info.minApiVersion = XR_MAKE_VERSION(1, 1, 0);  // a loader for OpenXR 1.1 only
  info.maxApiVersion = XR_MAKE_VERSION(1, 1, 0);
  EXPECT_EQ(negotiate(&info, &request), XR_ERROR_INITIALIZATION_FAILED);
  EXPECT_EQ(negotiate(nullptr, &request), XR_ERROR_INITIALIZATION_FAILED);
}

}  // namespace
}  // namespace mesen::simxr::test
