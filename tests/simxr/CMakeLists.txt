# The simulated runtime driven through the real Khronos loader, as any OpenXR app drives it.
pkg_check_modules(OPENXR_LOADER REQUIRED IMPORTED_TARGET openxr)
mesen_test(simxr_unit_tests unit
  loader_client.cpp
  instance_test.cpp
  session_test.cpp
  frame_loop_test.cpp
  pipelined_frames_test.cpp
  spaces_test.cpp
  recenter_test.cpp
  negotiation_test.cpp
  scenario_runtime_test.cpp
  actions_test.cpp
  core_profiles_test.cpp
  input_state_test.cpp
  input_scenario_test.cpp
  conformance_automation_test.cpp
  vive_tracker_test.cpp
  eye_gaze_test.cpp
  vulkan_client.cpp
  vulkan_session_test.cpp
  swapchain_test.cpp
  frame_capture_test.cpp
  depth_layer_test.cpp
  visibility_mask_test.cpp
)
target_link_libraries(simxr_unit_tests PRIVATE PkgConfig::OPENXR_LOADER)
# The input tests compare poses with the scenario's own answers.
target_link_libraries(simxr_unit_tests PRIVATE mesen_simxr_scenario)
target_compile_definitions(simxr_unit_tests PRIVATE "MESEN_SIMXR_MANIFEST=\"${MESEN_SIMXR_MANIFEST}\"" XR_USE_TIMESPEC)
add_dependencies(simxr_unit_tests mesen_simxr)
# The Vulkan test app (vulkan_client.cpp) is a Vulkan app like any other.
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
target_link_libraries(simxr_unit_tests PRIVATE Vulkan::Vulkan PNG::PNG)
target_compile_definitions(simxr_unit_tests PRIVATE XR_USE_GRAPHICS_API_VULKAN)
# negotiation_test.cpp calls the runtime's export directly, with the runtime's own declarations.
target_compile_definitions(simxr_unit_tests PRIVATE "MESEN_SIMXR_LIBRARY=\"$<TARGET_FILE:mesen_simxr>\"")
target_include_directories(simxr_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/simxr)
target_link_libraries(simxr_unit_tests PRIVATE ${CMAKE_DL_LIBS})

# The runtime exports one function, xrNegotiateLoaderRuntimeInterface, and nothing else.
add_test(NAME simxr.exports_only_negotiation
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:mesen_simxr> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
set_tests_properties(simxr.exports_only_negotiation PROPERTIES LABELS unit)
# `XrFrameState frame{XR_TYPE_FRAME_STATE};` (type set, the rest zero) is the OpenXR idiom.
target_compile_options(simxr_unit_tests PRIVATE -Wno-missing-field-initializers)

# `mesen sim-runtime --print-manifest` prints the manifest's absolute path, and nothing else.
set(RUN_CLI ${CMAKE_CURRENT_SOURCE_DIR}/../app/run_cli.cmake)
add_test(NAME cli.sim_runtime_print_manifest
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesen>|sim-runtime|--print-manifest" -DEXPECT=OK
                 "-DMATCH=^${MESEN_SIMXR_MANIFEST}\n$" -P ${RUN_CLI})
add_test(NAME cli.sim_runtime_needs_an_action
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesen>|sim-runtime" -DEXPECT=FAILS
                 "-DMATCH=--print-manifest" -P ${RUN_CLI})
add_test(NAME cli.sim_runtime_help
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesen>|sim-runtime|--help" -DEXPECT=OK
                 "-DMATCH=XR_RUNTIME_JSON=" -P ${RUN_CLI})
set_tests_properties(cli.sim_runtime_print_manifest cli.sim_runtime_needs_an_action cli.sim_runtime_help
                     PROPERTIES LABELS cli)

# The scenario library alone (scenario file, motions, traces, events): pure, no loader.
mesen_test(simxr_scenario_tests unit
  scenario_toml_test.cpp
  scenario_events_test.cpp
  motion_test.cpp
)
target_link_libraries(simxr_scenario_tests PRIVATE mesen_simxr_scenario)
target_include_directories(simxr_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/simxr)
target_compile_definitions(simxr_scenario_tests PRIVATE "MESEN_SIMXR_ASSETS=\"${PROJECT_SOURCE_DIR}/assets/simxr\"")

# Real OpenXR clients against the runtime: Khronos hello_xr on the Vulkan device there is
# (lavapipe on CI). Not under the sanitizers: hello_xr is not built with them.
add_executable(simxr_client_tests hello_xr_test.cpp)
target_link_libraries(simxr_client_tests PRIVATE GTest::gtest_main PNG::PNG mesen_warnings)
target_compile_definitions(simxr_client_tests PRIVATE "MESEN_SIMXR_MANIFEST=\"${MESEN_SIMXR_MANIFEST}\""
                                                     "MESEN_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_dependencies(simxr_client_tests mesen_simxr)
gtest_discover_tests(simxr_client_tests PROPERTIES LABELS client TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# `mesen sim-runtime --help` explains the variables and the scenario format, with the bundled example.
add_test(NAME cli.sim_runtime_help_scenario
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mesen>|sim-runtime|--help" -DEXPECT=OK
                 "-DMATCH=MESEN_SIMXR_SCENARIO=.*MESEN_SIMXR_EXIT_AFTER_FRAMES=.*MESEN_SIMXR_CAPTURE_DIR=.*t_s,device,px,py,pz,qx,qy,qz,qw.*Example \\(assets/simxr/seat_a.toml\\).*\\[\\[trackers\\]\\]"
                 -P ${RUN_CLI})
set_tests_properties(cli.sim_runtime_help_scenario PROPERTIES LABELS cli)
