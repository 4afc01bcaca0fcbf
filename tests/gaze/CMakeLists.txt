# The gaze layer's tests (GAZE_MODEL.md): fast unit tests, and long simulations of virtual time
# that check Table 1's R and L (§6).
mesen_test(gaze_unit_tests unit
  head_eye_split_test.cpp
  episodes_test.cpp
  speech_states_test.cpp
  target_choice_test.cpp
  motion_test.cpp
  gaze_controller_test.cpp
  gaze_dynamics_test.cpp
  gaze_blinks_test.cpp
)
target_link_libraries(gaze_unit_tests PRIVATE mesen_gaze)

mesen_test(gaze_stats_tests stats
  gaze_stats_test.cpp
)
target_link_libraries(gaze_stats_tests PRIVATE mesen_gaze)
