# The session protocol's codec and handshake, no I/O (label unit).
mesen_test(net_unit_tests unit codec_test.cpp timing_test.cpp session_test.cpp loopback_test.cpp impairment_test.cpp)
target_link_libraries(net_unit_tests PRIVATE mesen_net)
