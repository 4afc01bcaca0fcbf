# The show layer's set and seating (CPU only, label unit) and the talk show drawn on lavapipe
# under the Khronos validation layer (label render).
mesen_test(show_unit_tests unit
  studio_set_test.cpp
  seating_test.cpp
  camera_presets_test.cpp
  face_from_show_test.cpp
  conversation_test.cpp
  tracked_pose_test.cpp
  body_solver_test.cpp
  turn_bridge_test.cpp
)
target_link_libraries(show_unit_tests PRIVATE mesen_show mesen_broadcast)
target_compile_definitions(show_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

mesen_test(show_render_tests render show_render_test.cpp)
target_link_libraries(show_render_tests PRIVATE mesen_showrender)

# The app's show helpers on the CPU: the set's lights as the renderer's, the show at a moment.
mesen_test(showrender_unit_tests unit set_lighting_test.cpp show_moment_test.cpp)
target_link_libraries(showrender_unit_tests PRIVATE mesen_showrender mesen_speech)

# The talk show against golden images (tests/render/golden/show_*.png), label render.
mesen_test(show_golden_tests render show_golden_test.cpp)
target_link_libraries(show_golden_tests PRIVATE mesen_showrender mesen_render_golden)

# Quality fast against full at 1280×720: PSNR ≥ 30 dB from every camera (label render).
mesen_test(quality_psnr_tests render quality_psnr_test.cpp)
target_link_libraries(quality_psnr_tests PRIVATE mesen_showrender)

# The set's kept shadow map against one drawn afresh (label render).
mesen_test(static_shadow_tests render static_shadow_test.cpp)
target_link_libraries(static_shadow_tests PRIVATE mesen_showrender)

# The avatars' coarser levels: drawn at fast where small, never at full (label render).
mesen_test(coarse_level_tests render coarse_level_test.cpp)
target_link_libraries(coarse_level_tests PRIVATE mesen_showrender)

# One prepared world drawn from three cameras against three frames of one (label render).
mesen_test(many_views_tests render many_views_test.cpp)
target_link_libraries(many_views_tests PRIVATE mesen_showrender)
