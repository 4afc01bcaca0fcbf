# mesen_gaze: the gaze model (GAZE_MODEL.md). GLM and the seeded random source only: no I/O, no clock.
add_library(mesen_gaze
  types.cpp
  head_eye_split.cpp
  episodes.cpp
  preset.cpp
  speech_states.cpp
  target_choice.cpp
  motion.cpp
  blink_process.cpp
  gaze_controller.cpp
)
target_include_directories(mesen_gaze PUBLIC include)
target_link_libraries(mesen_gaze PUBLIC glm::glm mesen_random PRIVATE mesen_warnings)
