mesen_test(speech_unit_tests unit
  rttm_test.cpp
  conversation_generator_test.cpp
  voice_activity_test.cpp
  detector_test.cpp
  lip_sync_test.cpp
  vad_evaluation_test.cpp
  audio_file_test.cpp
)
target_link_libraries(speech_unit_tests PRIVATE mesen_speech)
target_compile_definitions(speech_unit_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# Capture: the ring, framing and device matching, and the real PortAudio path on ALSA devices
# that play files (virtual_alsa.hpp): no hardware, no sound server.
mesen_test(speech_capture_tests unit
  capture_ring_test.cpp
  capture_framer_test.cpp
  capture_devices_test.cpp
  capture_alsa_test.cpp
  virtual_alsa.cpp
)
target_link_libraries(speech_capture_tests PRIVATE mesen_speech fmt::fmt)

# Detection targets on generated conversations with held-out voices (prints every figure).
mesen_test(speech_stats_tests stats
  vad_targets_test.cpp
)
target_link_libraries(speech_stats_tests PRIVATE mesen_speech)

# Test speech (espeak-ng) and the labelled two-mic conversations made from it.
mesen_test(conversation_audio_tests unit
  synth_test.cpp
  conversation_audio_test.cpp
  bundled_sample_test.cpp
)
target_link_libraries(conversation_audio_tests PRIVATE mesen_speech)
target_compile_definitions(conversation_audio_tests PRIVATE MESEN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
