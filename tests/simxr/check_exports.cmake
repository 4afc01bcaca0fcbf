# Checks that LIBRARY's dynamic symbol table defines exactly one function (nm types T/W/i),
# xrNegotiateLoaderRuntimeInterface: everything else of the runtime stays hidden.
execute_process(COMMAND nm -D --defined-only ${LIBRARY} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm -D ${LIBRARY} failed (${rc}): ${err}")
endif()
string(REGEX MATCHALL "[^\n]* [TWi] [^\n]*" functions "${out}")
list(TRANSFORM functions REPLACE "^.* [TWi] " "")
if(NOT functions STREQUAL "xrNegotiateLoaderRuntimeInterface")
  message(FATAL_ERROR "expected only xrNegotiateLoaderRuntimeInterface exported, got: ${functions}\n${out}")
endif()
message(STATUS "ok: ${functions}")
