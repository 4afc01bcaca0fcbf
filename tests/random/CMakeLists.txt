# The seeded random source's tests: repeatable streams and the samplers' moments.
mesen_test(random_unit_tests unit rng_test.cpp)
target_link_libraries(random_unit_tests PRIVATE mesen_random)
