# libFuzzer targets (clang only; configured with -DMESEN_FUZZ=ON, see README.md).
add_executable(avatar_loader_fuzz avatar_loader_fuzz.cpp)
target_link_libraries(avatar_loader_fuzz PRIVATE mesen_avatar mesen_warnings)
target_link_options(avatar_loader_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(net_decoder_fuzz net_decoder_fuzz.cpp)
target_link_libraries(net_decoder_fuzz PRIVATE mesen_net mesen_warnings)
target_link_options(net_decoder_fuzz PRIVATE -fsanitize=fuzzer)
