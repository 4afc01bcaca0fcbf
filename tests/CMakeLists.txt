# Tests, one executable per layer; ctest labels: unit (fast, no devices), stats (long
# simulations of virtual time), cli (the mesen executable as a user runs it).
# `unit_tests` builds the unit tests alone: the sanitizer run (./dev test's debug preset) needs no
# more.
add_custom_target(unit_tests)
function(mesen_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock mesen_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  if(label STREQUAL "unit")
    add_dependencies(unit_tests ${name})
  endif()
endfunction()

add_subdirectory(random)
add_subdirectory(gaze)
add_subdirectory(speech)
add_subdirectory(avatar)
add_subdirectory(app)
add_subdirectory(simxr)
add_subdirectory(render)
add_subdirectory(show)
add_subdirectory(tools)
add_subdirectory(net)
add_subdirectory(broadcast)
add_subdirectory(ui)
