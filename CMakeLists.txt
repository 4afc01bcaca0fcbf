# mesen: a VR talk show. One CMake library per layer of DESIGN.md; each links only the layers
# below it, so the build graph is the architecture.
cmake_minimum_required(VERSION 3.25)
project(mesen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(MESEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESEN_BUILD_TESTS "Build the tests" ON)
option(MESEN_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MESEN_FUZZ "Build the libFuzzer targets (clang only; a build folder of its own)" OFF)

# Warnings for our own code only (third-party headers come in as SYSTEM).
add_library(mesen_warnings INTERFACE)
target_compile_options(mesen_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
if(MESEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing: everything instrumented for coverage and ASan/UBSan; fuzz/ links libFuzzer's main.
if(MESEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESEN_FUZZ needs clang: cmake -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DMESEN_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_subdirectory(src/random)
add_subdirectory(src/gaze)
add_subdirectory(src/speech)
add_subdirectory(src/avatar)
add_subdirectory(src/render)
add_subdirectory(src/show)
add_subdirectory(src/broadcast)
add_subdirectory(src/simxr)
add_subdirectory(src/xr)
add_subdirectory(src/net)
add_subdirectory(src/app)
add_subdirectory(tools/asset_generator)

if(MESEN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(MESEN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(MESEN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
