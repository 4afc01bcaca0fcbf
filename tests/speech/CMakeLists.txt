mesen_test(speech_unit_tests unit
  rttm_test.cpp
  conversation_generator_test.cpp
  voice_activity_test.cpp
  detector_test.cpp
  lip_sync_test.cpp
  vad_evaluation_test.cpp
)
target_link_libraries(speech_unit_tests PRIVATE mesen_speech)
