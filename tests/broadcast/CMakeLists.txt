# The broadcast layer on the CPU: the director on scripted speech timelines, its cut list (CSV,
# EDL back and forth), the camera rigs (the 180° rule, the framing).
mesen_test(broadcast_unit_tests unit director_test.cpp cut_list_test.cpp camera_rigs_test.cpp)
target_link_libraries(broadcast_unit_tests PRIVATE mesen_broadcast)
target_compile_definitions(broadcast_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
