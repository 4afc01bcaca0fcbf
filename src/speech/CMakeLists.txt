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
  file_source.cpp
  frame_power.cpp
  noise_floor.cpp
  crosstalk_gate.cpp
  vad.cpp
  lip_sync.cpp
  mic_analyser.cpp
  speaker_detector.cpp
  vad_evaluation.cpp
  baseline_vads.cpp
)
target_include_directories(mesen_speech PUBLIC include)
target_link_libraries(mesen_speech PUBLIC mesen_random
                      PRIVATE fmt::fmt PkgConfig::SNDFILE PkgConfig::SAMPLERATE PkgConfig::WEBRTC_APM mesen_warnings)

# Live capture (PortAudio; ALSA and JACK only to quiet their stderr chatter while PortAudio probes).
pkg_check_modules(PORTAUDIO REQUIRED IMPORTED_TARGET portaudio-2.0)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
pkg_check_modules(JACK REQUIRED IMPORTED_TARGET jack)
target_sources(mesen_speech PRIVATE
  capture_ring.cpp
  capture_framer.cpp
  capture_devices.cpp
  capture_portaudio.cpp
  capture.cpp
)
target_link_libraries(mesen_speech PRIVATE PkgConfig::PORTAUDIO PkgConfig::ALSA PkgConfig::JACK)

# Test speech (libespeak-ng) and the labelled two-mic conversations made from it.
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
target_sources(mesen_speech PRIVATE
  synth.cpp
  conversation_lines.cpp
  conversation_audio.cpp
)
target_link_libraries(mesen_speech PRIVATE PkgConfig::ESPEAK)  # its header's rate limits
# The helper that speaks one utterance per process (synth.hpp), in lib/mesen where synthesize()
# looks for it: build/lib/mesen here, PREFIX/lib/mesen installed.
add_executable(mesen_espeak espeak_helper_main.cpp)
target_link_libraries(mesen_espeak PRIVATE PkgConfig::ESPEAK fmt::fmt mesen_warnings)
set_target_properties(mesen_espeak PROPERTIES OUTPUT_NAME mesen-espeak RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/mesen)
add_dependencies(mesen_speech mesen_espeak)
install(TARGETS mesen_espeak RUNTIME DESTINATION lib/mesen)
