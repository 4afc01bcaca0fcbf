# mesen_speech: who speaks when. For now: voice-activity timelines (RTTM, generated
# conversations); audio capture, VAD and lip sync come with issue 3.
add_library(mesen_speech
  voice_activity.cpp
  rttm.cpp
  conversation_generator.cpp
)
target_include_directories(mesen_speech PUBLIC include)
target_link_libraries(mesen_speech PUBLIC mesen_gaze PRIVATE fmt::fmt mesen_warnings)
