# The bundled two-mic conversation (assets/conversation/two_mics.flac, 7.4 MB) is made at build
# time instead of committed: `mesen make-conversation` with the command its README gives writes
# the same bytes on bookworm's espeak-ng every time, and two_mics.flac.sha256 says which. The
# file is made when it is missing or is not those bytes; a generator that no longer makes them
# fails the build, because the committed labels (two_mics.rttm) and the tests' figures belong to
# exactly this audio. Run with -DMESEN=<the mesen executable> -DDIR=<assets/conversation>.
set(audio "${DIR}/two_mics.flac")
file(READ "${DIR}/two_mics.flac.sha256" expected)
string(STRIP "${expected}" expected)
if(EXISTS "${audio}")
  file(SHA256 "${audio}" actual)
  if(actual STREQUAL expected)
    return()
  endif()
endif()
message(STATUS "Making ${audio} (mesen make-conversation, about 15 s)")
execute_process(
  COMMAND "${MESEN}" make-conversation --out-audio "${audio}.part.flac" --out-labels "${audio}.part.rttm"
          --minutes 2 --seed 1 --crosstalk-db -12 --snr-db 20
  RESULT_VARIABLE result OUTPUT_QUIET)
file(REMOVE "${audio}.part.rttm")
if(NOT result EQUAL 0)
  file(REMOVE "${audio}.part.flac")
  message(FATAL_ERROR "mesen make-conversation failed (${result}): ${audio} could not be made")
endif()
file(SHA256 "${audio}.part.flac" actual)
if(NOT actual STREQUAL expected)
  file(REMOVE "${audio}.part.flac")
  message(FATAL_ERROR "mesen make-conversation no longer makes the bundled conversation (sha256 ${actual}, "
                      "expected ${expected}): its labels and the tests' figures are for the old audio")
endif()
file(RENAME "${audio}.part.flac" "${audio}")
