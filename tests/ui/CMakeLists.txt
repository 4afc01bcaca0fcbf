# The operator console under Xvfb on lavapipe (label e2e): screenshots and key presses through X.
find_program(XVFB Xvfb REQUIRED)
mesen_test(console_e2e_tests e2e console_test.cpp)
target_link_libraries(console_e2e_tests PRIVATE mesen_render mesen_mp4_probe X11 Xtst)
target_compile_definitions(console_e2e_tests PRIVATE "MESEN_EXE=\"$<TARGET_FILE:mesen>\"" "XVFB=\"${XVFB}\"")
add_dependencies(console_e2e_tests mesen)
