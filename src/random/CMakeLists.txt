# mesen_random: the seeded random source every layer's simulations share (below gaze and speech,
# so that neither includes the other for it). No dependencies.
add_library(mesen_random rng.cpp)
target_include_directories(mesen_random PUBLIC include)
target_link_libraries(mesen_random PRIVATE mesen_warnings)
