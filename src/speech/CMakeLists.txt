# mesen_speech: who speaks when, from voice-activity timelines (RTTM, generated conversations)
# and from audio (files, capture): VAD, crosstalk gate, speech states, lip sync.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(WEBRTC_APM REQUIRED IMPORTED_TARGET webrtc-audio-processing)

add_library(mesen_speech
  voice_activity.cpp
  rttm.cpp
  conversation_generator.cpp
  audio_file.cpp
  frame_power.cpp
  noise_floor.cpp
  crosstalk_gate.cpp
  vad.cpp
  lip_sync.cpp
  speaker_detector.cpp
  vad_evaluation.cpp
  baseline_vads.cpp
)
target_include_directories(mesen_speech PUBLIC include)
target_link_libraries(mesen_speech PUBLIC mesen_gaze
                      PRIVATE fmt::fmt PkgConfig::SNDFILE PkgConfig::SAMPLERATE PkgConfig::WEBRTC_APM mesen_warnings)
