# The gaze simulator's engine (a library, so the tests drive it too) and the mesen executable.
add_library(mesen_gazesim
  gazesim/layout.cpp
  gazesim/statistics.cpp
  gazesim/simulation.cpp
)
target_include_directories(mesen_gazesim PUBLIC .)
target_link_libraries(mesen_gazesim PUBLIC mesen_gaze mesen_speech PRIVATE fmt::fmt mesen_warnings)
