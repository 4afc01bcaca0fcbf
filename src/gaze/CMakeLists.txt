# mesen_gaze: the gaze model (GAZE_MODEL.md). GLM only: no I/O, no clock, no other layer.
add_library(mesen_gaze
  types.cpp
  head_eye_split.cpp
  random.cpp
  episodes.cpp
  preset.cpp
  speech_states.cpp
  target_choice.cpp
  motion.cpp
  blink_process.cpp
  gaze_controller.cpp
)
target_include_directories(mesen_gaze PUBLIC include)
target_link_libraries(mesen_gaze PUBLIC glm::glm PRIVATE mesen_warnings)
