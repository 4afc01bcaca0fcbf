# The broadcast layer on the CPU: the director on scripted speech timelines, its cut list (CSV,
# EDL back and forth), the camera rigs (the 180° rule, the framing).
mesen_test(broadcast_unit_tests unit director_test.cpp cut_list_test.cpp camera_rigs_test.cpp)
target_link_libraries(broadcast_unit_tests PRIVATE mesen_broadcast)
target_compile_definitions(broadcast_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# Reading MP4 files back (the recorder's tests here, the demo's recording in tests/app).
add_library(mesen_mp4_probe STATIC mp4_probe.cpp)
target_include_directories(mesen_mp4_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mesen_mp4_probe PUBLIC PkgConfig::FFMPEG PRIVATE mesen_warnings)

# The recorder: files written and read back through FFmpeg (label unit: small, CPU only).
mesen_test(recording_unit_tests unit mp4_recorder_test.cpp)
target_link_libraries(recording_unit_tests PRIVATE mesen_recording mesen_mp4_probe)
