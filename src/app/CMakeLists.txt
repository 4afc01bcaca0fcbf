# The gaze simulator's engine (a library, so the tests drive it too) and the mesen executable.
add_library(mesen_gazesim
  gazesim/layout.cpp
  gazesim/statistics.cpp
  gazesim/simulation.cpp
)
target_include_directories(mesen_gazesim PUBLIC .)
target_link_libraries(mesen_gazesim PUBLIC mesen_gaze mesen_speech PRIVATE fmt::fmt mesen_warnings)
target_sources(mesen_gazesim PRIVATE
  gazesim/report.cpp
  gazesim/trace_csv.cpp
  gazesim/plot.cpp
  gazesim/figures.cpp
)
target_link_libraries(mesen_gazesim PRIVATE PkgConfig::CAIRO)

# The talk show as a picture (set, seated avatars, cameras) for render, render-bench and tests.
add_library(mesen_showrender
  showrender/show_scene.cpp
  showrender/render_args.cpp
  showrender/set_lighting.cpp
  showrender/show_moment.cpp
  showrender/data_dir.cpp
)
target_include_directories(mesen_showrender PUBLIC .)
target_link_libraries(mesen_showrender PUBLIC mesen_broadcast mesen_show mesen_render PRIVATE fmt::fmt mesen_warnings)
# Its assets are found from the running program (showrender/data_dir.hpp): in the build folder,
# share/mesen/assets links to the source tree's; installed, they are copied to PREFIX/share/mesen.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/mesen)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${CMAKE_BINARY_DIR}/share/mesen/assets SYMBOLIC)

# What every command shares: numeric validators, exit codes, the top-level dispatch.
add_library(mesen_cli
  cli/validators.cpp
  cli/top_level.cpp
  cli/outputs.cpp
  cli/progress.cpp
  cli/interrupt_cleanup.cpp
)
target_include_directories(mesen_cli PUBLIC .)
target_link_libraries(mesen_cli PUBLIC CLI11::CLI11 PRIVATE fmt::fmt mesen_warnings)

# The live show both ends play: the conversation fed as the show's time goes, and another seat
# made from the studio's state (the participant's others, the studio's program).
add_library(mesen_showlive
  showlive/conversation_feed.cpp
  showlive/own_mic.cpp
  showlive/model_identity.cpp
  showlive/remote_seat.cpp
  showlive/tracking_playout.cpp
)
target_include_directories(mesen_showlive PUBLIC .)
target_link_libraries(mesen_showlive PUBLIC mesen_show mesen_net mesen_speech PRIVATE fmt::fmt mesen_warnings)

# The performer's client: OpenXR session, body, the other seats, the stereo view.
add_library(mesen_participant
  participant/conversation_seats.cpp
  participant/studio_seats.cpp
  participant/calibration_step.cpp
  participant/frame_stats.cpp
  participant/xr_poses.cpp
  participant/participant_run.cpp
)
target_include_directories(mesen_participant PUBLIC .)
target_link_libraries(mesen_participant PUBLIC mesen_xr mesen_net mesen_showlive mesen_showrender mesen_cli PRIVATE fmt::fmt mesen_warnings)

# The show's authority: the session with the participants, the audio, the gaze, the seats' states.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)  # the show file
# The show file and the addresses the studio and the participant are given (TOML, names, host
# and port): apart, so their tests need none of the show.
add_library(mesen_show_file
  studio/address.cpp
  studio/show_file.cpp
)
target_include_directories(mesen_show_file PUBLIC .)
target_link_libraries(mesen_show_file PUBLIC mesen_net mesen_speech mesen_gaze mesen_show mesen_director mesen_cli
                      PRIVATE PkgConfig::TOMLPLUSPLUS fmt::fmt mesen_warnings)

add_library(mesen_studio
  studio/studio_run.cpp
  studio/seat_state_of.cpp
  studio/program.cpp
  studio/program_console.cpp
  studio/program_recording.cpp
  studio/seat_audio.cpp
)

# mesen demo: the studio and the participants as processes of their own, on one machine.
add_library(mesen_demo
  demo/child_process.cpp
  demo/demo_conversation.cpp
  demo/demo_run.cpp
)
target_include_directories(mesen_demo PUBLIC .)
target_link_libraries(mesen_demo PUBLIC mesen_showrender mesen_cli PRIVATE mesen_speech fmt::fmt mesen_warnings)
target_include_directories(mesen_studio PUBLIC .)
target_link_libraries(mesen_studio PUBLIC mesen_show_file mesen_showlive mesen_net mesen_showrender mesen_broadcast mesen_cli
                      PRIVATE mesen_recording mesen_ui mesen_gazesim fmt::fmt mesen_warnings)
target_compile_options(mesen_participant PRIVATE -Wno-missing-field-initializers)

add_executable(mesen
  main.cpp
  commands/participant.cpp
  commands/studio.cpp
  commands/record_bench.cpp
  commands/demo.cpp
  commands/gaze_split.cpp
  commands/gaze_sim.cpp
  commands/vad.cpp
  commands/audio_devices.cpp
  commands/make_conversation.cpp
  commands/sim_runtime.cpp
  commands/avatar_info.cpp
  commands/render.cpp
  commands/render_bench.cpp
)
target_link_libraries(mesen PRIVATE mesen_cli mesen_demo mesen_studio mesen_participant mesen_gazesim mesen_avatar mesen_showrender mesen_recording CLI11::CLI11 fmt::fmt mesen_warnings)
set_target_properties(mesen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# sim-runtime prints the manifest path (found beside the program, showrender/data_dir.hpp); the
# runtime is built with mesen, never linked into it.
# sim-runtime --help prints the bundled example scenario, read here so the two never disagree.
set(MESEN_SIMXR_EXAMPLE_PATH assets/simxr/seat_a.toml)
file(READ ${PROJECT_SOURCE_DIR}/${MESEN_SIMXR_EXAMPLE_PATH} MESEN_SIMXR_EXAMPLE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${MESEN_SIMXR_EXAMPLE_PATH})
configure_file(commands/sim_runtime_example.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sim_runtime_example.hpp @ONLY)
target_include_directories(mesen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(mesen mesen_simxr)

# The bundled conversation, made by the mesen just built when it is missing
# (cmake/bundled_conversation.cmake says why it is not committed).
add_custom_target(bundled_conversation ALL
  COMMAND ${CMAKE_COMMAND} -DMESEN=$<TARGET_FILE:mesen> -DDIR=${PROJECT_SOURCE_DIR}/assets/conversation
          -P ${PROJECT_SOURCE_DIR}/cmake/bundled_conversation.cmake
  COMMENT "Checking assets/conversation/two_mics.flac"
  VERBATIM)
add_dependencies(bundled_conversation mesen)

# cmake --install: PREFIX/bin/mesen, the simulated runtime in PREFIX/lib/mesen with a manifest
# that names it relative to itself, and the assets (with the bundled conversation made at build).
install(TARGETS mesen RUNTIME DESTINATION bin)
install(TARGETS mesen_simxr LIBRARY DESTINATION lib/mesen)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/install/mesen_simxr.json CONTENT [[{
    "file_format_version": "1.0.0",
    "runtime": {
        "name": "mesen simxr",
        "library_path": "../../../lib/mesen/$<TARGET_FILE_NAME:mesen_simxr>"
    }
}
]])
install(FILES ${CMAKE_BINARY_DIR}/install/mesen_simxr.json DESTINATION share/mesen/simxr)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION share/mesen/assets)
