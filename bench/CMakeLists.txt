# Benchmarks print figures; they assert nothing and are not tests (run build/bench/gaze_bench).
add_executable(gaze_bench gaze_bench.cpp)
target_link_libraries(gaze_bench PRIVATE mesen_gaze benchmark::benchmark mesen_warnings)

add_executable(speech_bench speech_bench.cpp)
target_link_libraries(speech_bench PRIVATE mesen_speech benchmark::benchmark mesen_warnings)

add_executable(net_bench net_bench.cpp)
target_link_libraries(net_bench PRIVATE mesen_net benchmark::benchmark mesen_warnings)
