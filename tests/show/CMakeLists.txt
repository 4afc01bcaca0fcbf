# The show layer's set and seating (CPU only, label unit) and the talk show drawn on lavapipe
# under the Khronos validation layer (label render).
mesen_test(show_unit_tests unit
  studio_set_test.cpp
  seating_test.cpp
  camera_presets_test.cpp
)
target_link_libraries(show_unit_tests PRIVATE mesen_show mesen_broadcast)
target_compile_definitions(show_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

mesen_test(show_render_tests render show_render_test.cpp)
target_link_libraries(show_render_tests PRIVATE mesen_showrender)

# The set's lights as the renderer's lights (CPU only).
mesen_test(show_lighting_tests unit set_lighting_test.cpp)
target_link_libraries(show_lighting_tests PRIVATE mesen_showrender)

# The talk show against golden images (tests/render/golden/show_*.png), label render.
mesen_test(show_golden_tests render show_golden_test.cpp)
target_link_libraries(show_golden_tests PRIVATE mesen_showrender mesen_render_golden)
